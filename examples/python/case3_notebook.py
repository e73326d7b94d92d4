"""case3_notebook.py: a notebook-style walk through the lockplan Python
package (run it cell by cell in Jupyter, or as a script):

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/case3_notebook.py

After `make install PREFIX=DIR`, use PYTHONPATH=DIR/lib/python3/dist-packages
(the configs are then in DIR/share/lockplan/configs).
"""
# %% Load the paper's second prototype and Case 3 (locks {0}, {0,4}, {0,4,12})
import os

import numpy as np

import lockplan

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIGS = os.environ.get("LOCKPLAN_CONFIGS", os.path.join(HERE, "..", "..", "configs"))
robot = lockplan.Robot.load(os.path.join(CONFIGS, "robots", "paper-b.yaml"))
seq = lockplan.Sequence.load(os.path.join(CONFIGS, "sequences", "case3.yaml"), robot)
print(robot)
for k, s in enumerate(seq.steps, 1):
    print("step %d: locks %s, tensions %s N" % (k, s.locks, np.round(s.tensions, 3)))

# %% Solve the sequence: positions (steps, disks, 3) in m, frames (steps, disks, 3, 3)
model = lockplan.Model(robot)
sol = model.solve(seq)
for k in range(seq.n_step):
    print("step %d: converged %s, residual %.1e N*m, tip %s mm" % (
        k + 1, sol.converged[k], sol.residual[k], np.round(1e3 * sol.positions[k, -1], 2)))

# %% Tip compliance and CMIs at the final equilibrium
C = model.compliance()
c = lockplan.cmi(C)
print("CMI6 = %.3e rad^3/N^6, CMI3 = %.3e m^3/N^3 (%.3e mm^3/N^3)" % (c.cmi6_si, c.cmi3_si,
                                                                     c.cmi3_mm))
print("principal translational compliances (m/N):", np.round(c.sv3, 5))

# %% Your own steps: the same robot, a single lock at the base and a sweep of tension 1
tips = []
for t in np.linspace(0.0, 3.0, 7):
    model.reset()
    r = model.solve_step(lockplan.Step([0], [t, 0.0, 0.0], gravity=[0, 0, -9.81]))
    tips.append(r.tip if r.converged else np.full(3, np.nan))
print("tip x (mm) against tension 1 (0..3 N):", np.round(1e3 * np.array(tips)[:, 0], 2))

# %% The reversed-order counterpart (paper VI-B) of Case 1 on the first prototype
robot_a = lockplan.Robot.load(os.path.join(CONFIGS, "robots", "paper-a.yaml"))
case1 = lockplan.Sequence.load(os.path.join(CONFIGS, "sequences", "case1.yaml"), robot_a)
ev = lockplan.evaluate(robot_a, case1)
print("counterpart:", [s.locks for s in lockplan.counterpart(robot_a, case1)[0]])
print("largest final disk distance, forward vs counterpart: %.2f mm" % (1e3 * ev.max_disk_diff))
print("CMI3 forward %.3e, counterpart %.3e m^3/N^3" % (ev.cmi_forward.cmi3_si,
                                                       ev.cmi_reverse.cmi3_si))

# %% Errors carry the library's message (FILE:LINE:COL for files)
try:
    lockplan.Robot.from_string("robot:\n  length: -1\n", "inline.yaml")
except lockplan.LockplanError as e:
    print("LockplanError:", e)

# %% Plan a C-shape from a goal file (a short search: 3 s)
p = lockplan.plan(os.path.join(CONFIGS, "goals", "c-shape.yaml"), time_limit=3)
best = p.alternatives[0]
print("plan reached: %s, %s, worst error/tolerance %.2f, %d solves in %.1f s" % (
    p.reached, best.structure, best.worst, p.n_solve, p.time_s))
