"""Tests of the lockplan Python package (planner/bindings/python/lockplan), run by
ctest (python_lockplan) with PYTHONPATH on the build tree's copy.

What is checked, and against what:
- Case 3 of the paper (configs/sequences/case3.yaml): every disk centre and
  frame equals the CLI's `lockplan solve --format json` (17 digits) to
  1e-12 m / 1e-12: the same library, so only the JSON round trip differs.
- Physics the package must not lose on the way: frames are rotations
  (R R^T = I, det 1), disk 0 sits at the origin, consecutive disks are one
  subsegment length apart to within the arc/chord difference (chord <= arc);
  the CMIs are the products of numpy's singular values of C; C, the CMI and
  the counterpart's shape difference equal the CLI's (`solve --compliance`,
  `evaluate`) to 1e-12 relative. (C is not symmetric here: tendon loads
  with friction are not conservative.)
- The error path: a bad robot file raises LockplanError with
  FILE:LINE:COL and the key path; a bad step raises with the step's index;
  a non-converging step is a result (converged False, NaN shape), not an
  exception.
- No leaks: thousands of load/solve/compliance/destroy cycles leave the
  process's resident memory where it was after a warm-up (a leak of one
  robot or data object per cycle would add megabytes).
"""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import lockplan

SRC = os.environ.get("TDCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("LOCKPLAN_CLI")
CFG = os.path.join(SRC, "configs")


def cfg(*parts):
    return os.path.join(CFG, *parts)


@pytest.fixture(scope="module")
def case3():
    robot = lockplan.Robot.load(cfg("robots", "paper-b.yaml"))
    seq = lockplan.Sequence.load(cfg("sequences", "case3.yaml"), robot)
    return robot, seq


def run_cli(*args):
    if not CLI:
        pytest.skip("LOCKPLAN_CLI not set (run through ctest)")
    return subprocess.run([CLI, *args], capture_output=True, text=True, check=False)


def test_version_is_the_projects():
    with open(os.path.join(SRC, "CMakeLists.txt")) as f:
        line = next(l for l in f if l.startswith("project(lockplan VERSION"))
    assert lockplan.__version__ == line.split()[2]


def test_robot_fields(case3):
    robot, seq = case3
    assert (robot.n_disk, robot.n_tendon) == (16, 3)
    assert list(robot.lock_disks) == [0, 4, 12]
    assert seq.n_step == 3 and seq.steps[2].locks == [0, 4, 12]


def test_case3_shape_equals_cli(case3, tmp_path):
    robot, seq = case3
    sol = lockplan.Model(robot).solve(seq)
    assert sol.all_converged and sol.failed_step is None
    assert sol.positions.shape == (3, robot.n_disk + 1, 3)
    assert sol.rotations.shape == (3, robot.n_disk + 1, 3, 3)
    out = tmp_path / "case3.json"
    r = run_cli("solve", cfg("sequences", "case3.yaml"), "--format", "json", "-o", str(out))
    assert r.returncode == 0, r.stderr
    steps = json.loads(out.read_text())["steps"]
    for k, st in enumerate(steps):
        assert st["converged"]
        pos = np.array([d["position"] for d in st["disks"]])
        rot = np.array([d["rotation"] for d in st["disks"]])
        assert np.max(np.abs(pos - sol.positions[k])) <= 1e-12
        assert np.max(np.abs(rot - sol.rotations[k])) <= 1e-12


def test_case3_physics(case3):
    robot, seq = case3
    sol = lockplan.Model(robot).solve(seq)
    for k in range(seq.n_step):
        R = sol.rotations[k]
        assert np.allclose(R @ np.swapaxes(R, 1, 2), np.eye(3), atol=1e-12)
        assert np.allclose(np.linalg.det(R), 1.0, atol=1e-12)
        p = sol.positions[k]
        assert np.allclose(p[0], 0.0, atol=1e-15)
        chord = np.linalg.norm(np.diff(p, axis=0), axis=1)
        seg = robot.length / robot.n_disk
        # a chord is at most its arc, and a constant-curvature arc of this
        # robot's bends (< 1 rad per subsegment) is within 5 % of its chord
        assert np.all(chord <= seg * (1 + 1e-12)) and np.all(chord >= 0.95 * seg)


def test_compliance_and_cmi(case3, tmp_path):
    robot, seq = case3
    m = lockplan.Model(robot)
    assert m.solve(seq).all_converged
    C = m.compliance()
    assert C.shape == (6, 6)
    c = lockplan.cmi(C)
    sv = np.linalg.svd(C, compute_uv=False)
    assert c.cmi6_si == pytest.approx(np.prod(sv), rel=1e-9)
    assert c.cmi3_si == pytest.approx(np.prod(np.linalg.svd(C[:3, :3], compute_uv=False)),
                                      rel=1e-9)
    assert c.cmi3_mm == pytest.approx(1e9 * c.cmi3_si, rel=1e-12)
    out = tmp_path / "c.json"
    r = run_cli("solve", cfg("sequences", "case3.yaml"), "--compliance", "--format", "json",
                "-o", str(out))
    assert r.returncode == 0, r.stderr
    comp = json.loads(out.read_text())["steps"][-1]["compliance"]
    assert np.max(np.abs(np.array(comp["matrix"]) - C)) <= 1e-12 * np.max(np.abs(C))
    assert comp["cmi3"] == pytest.approx(c.cmi3_si, rel=1e-12)


def test_steps_built_in_python_match_the_file(case3):
    robot, seq = case3
    steps = [lockplan.Step(s.locks, s.tensions, s.gravity) for s in seq.steps]
    a = lockplan.Model(robot).solve(steps)
    b = lockplan.Model(robot).solve(seq)
    assert np.array_equal(a.positions, b.positions)


def test_solve_step_continues_from_the_last_equilibrium(case3):
    robot, seq = case3
    m = lockplan.Model(robot)
    whole = m.solve(seq)
    m.reset()
    arr = lockplan.StepArray(robot, seq.steps)
    for k in range(seq.n_step):
        r = m.solve_step(arr, k)
        assert r.converged
        assert np.array_equal(r.positions, whole.positions[k])
    assert r.n_portion == 2
    assert np.array_equal(r.tip, whole.positions[-1][-1])


def test_counterpart_and_evaluate(tmp_path):
    robot = lockplan.Robot.load(cfg("robots", "paper-a.yaml"))
    seq = lockplan.Sequence.load(cfg("sequences", "case1.yaml"), robot)
    rev, reason = lockplan.counterpart(robot, seq)
    assert rev is not None, reason
    assert len(rev) == seq.n_step
    # the reversed order: the first counterpart step carries the last tensions
    assert np.array_equal(rev[0].tensions, seq.steps[-1].tensions)
    ev = lockplan.evaluate(robot, seq.steps)
    assert ev.reason is None and ev.reverse.all_converged
    assert ev.C_reverse.shape == (6, 6)
    out = tmp_path / "ev.json"
    r = run_cli("evaluate", cfg("sequences", "case1.yaml"), "--format", "json", "-o", str(out))
    assert r.returncode == 0, r.stderr
    cli = json.loads(out.read_text())
    assert cli["counterpart_found"]
    assert ev.max_disk_diff == pytest.approx(cli["max_disk_difference_m"], rel=1e-12)


def test_no_counterpart_is_a_reason(case3):
    robot, seq = case3
    rev, reason = lockplan.counterpart(robot, seq)
    assert rev is None and "no counterpart" in reason


def test_bad_robot_file_gives_file_line_col(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(cfg("robots", "paper-a.yaml")).read().replace("youngs_modulus:",
                                                               "youngs_modulus: abc #")
    bad.write_text(text)
    with pytest.raises(lockplan.LockplanError) as e:
        lockplan.Robot.load(bad)
    msg = str(e.value)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "youngs_modulus" in l)
    assert msg.startswith("%s:%d:" % (bad, line)), msg
    assert "youngs_modulus" in msg and e.value.status == "TDCR_EPARSE"


def test_missing_file_raises():
    with pytest.raises(lockplan.LockplanError):
        lockplan.Robot.load("/nonexistent/robot.yaml")


def test_bad_step_raises_with_its_index(case3):
    robot, _ = case3
    with pytest.raises(lockplan.LockplanError) as e:
        lockplan.Model(robot).solve([lockplan.Step([0], [1.0, 0.0])])  # 2 of 3 tensions
    assert "step 1" in str(e.value) and "3 tendons" in str(e.value)
    with pytest.raises(lockplan.LockplanError) as e:
        lockplan.Model(robot).solve([lockplan.Step([0], [1, 0, 0]), lockplan.Step([5], [1, 0, 0])])
    assert e.value.status == "TDCR_EINVAL"


def test_non_convergence_is_a_result():
    # tests/fixtures/noconv-robot.yaml: the second step of its
    # sequence has no equilibrium the solver reaches (7 N on tendons 1 and 3,
    # friction 0.3)
    robot = lockplan.Robot.load(os.path.join(SRC, "tests", "fixtures",
                                             "noconv-robot.yaml"))
    m = lockplan.Model(robot)
    r = m.solve_step(lockplan.Step([7], [7.2692, 0.0, 7.4041]))
    assert r.converged
    r = m.solve_step(lockplan.Step([7, 11, 12], [6.7964, 0.0, 6.7517],
                                   loads=[(16, [0.0074, -0.0295, 0.0250], [0, 0, 0])]))
    assert not r.converged
    assert np.all(np.isnan(r.positions)) and np.isfinite(r.residual)


def _rss_kb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def test_no_leaks_under_repeated_calls(case3):
    _, _ = case3
    path_r, path_s = cfg("robots", "paper-b.yaml"), cfg("sequences", "case3.yaml")

    def cycle():
        with lockplan.Robot.load(path_r) as r, lockplan.Model(r) as m, \
                lockplan.Sequence.load(path_s, r) as s:
            m.solve(s)
            m.compliance()
            with pytest.raises(lockplan.LockplanError):
                lockplan.Robot.from_string("robot: [", "x.yaml")

    for _ in range(200):
        cycle()
    before = _rss_kb()
    for _ in range(2000):
        cycle()
    grown = _rss_kb() - before
    # one leaked tdcr_data of this robot is > 20 kB: 2000 of them > 40 MB
    assert grown < 2048, "resident memory grew by %d kB" % grown


def test_plan_replays_to_its_reported_tip():
    p = lockplan.plan(cfg("goals", "c-shape.yaml"), seed=1, time_limit=5)
    best = p.alternatives[0]
    assert p.reached == best.reached and best.converged
    assert best.structure.startswith("{")
    # the plan's numbers come from a replay from the straight start; so do ours
    sol = lockplan.Model(p.robot).solve(best.steps)
    assert sol.all_converged
    assert np.max(np.abs(sol.positions[-1][-1] - best.tip)) <= 1e-9


def test_plan_bad_goal_gives_file_line_col(tmp_path):
    g = tmp_path / "g.yaml"
    g.write_text("robot: %s\ntarget:\n  disks: [{disk: 99, position: [0, 0, 0.2]}]\n"
                 % cfg("robots", "paper-a.yaml"))
    with pytest.raises(lockplan.LockplanError) as e:
        lockplan.plan(g)
    assert str(e.value).startswith(str(g) + ":3:"), str(e.value)


def test_example_script_runs():
    script = os.path.join(SRC, "examples", "python", "case3_notebook.py")
    r = subprocess.run([sys.executable, script], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert "plan reached" in r.stdout and "CMI3" in r.stdout


def test_loads_survive_the_round_trip_through_python():
    robot = lockplan.Robot.load(cfg("robots", "paper-a.yaml"))
    seq = lockplan.Sequence.load(cfg("sequences", "case1-tipload.yaml"), robot)
    assert any(s.loads for s in seq.steps)
    a = lockplan.Model(robot).solve(seq)
    b = lockplan.Model(robot).solve(seq.steps)  # rebuilt from Python Steps
    assert a.all_converged and np.array_equal(a.positions, b.positions)
    # and the load matters: without it the tip is elsewhere
    bare = [lockplan.Step(s.locks, s.tensions, s.gravity) for s in seq.steps]
    c = lockplan.Model(robot).solve(bare)
    assert np.linalg.norm(c.positions[-1][-1] - a.positions[-1][-1]) > 1e-4


def test_calibrate_equals_cli():
    """lockplan.calibrate runs exactly `lockplan calibrate` (the file's
    Nelder-Mead fit is deterministic): the same fitted E, rotation and
    per-disk errors to rounding, and E near the generator's 52 GPa (within
    the 2 % the issue allows for 0.3 mm noise)."""
    path = cfg("measurements", "synthetic-60.yaml")
    cal = lockplan.calibrate(path)
    out = run_cli("calibrate", path, "--format", "json")
    assert out.returncode == 0, out.stderr
    rep = json.loads(out.stdout)
    assert abs(cal.youngs_modulus - rep["youngs_modulus"]) <= 1e-9 * rep["youngs_modulus"]
    assert np.allclose(cal.base_rotation_deg, rep["base_rotation_deg"], rtol=0, atol=1e-9)
    assert abs(cal.youngs_modulus / 52e9 - 1) < 0.02
    assert cal.n_eval == rep["evaluations"] and cal.n_unconverged == 0
    assert len(cal.readings) == len(rep["readings"]) == 60
    for mine, theirs in zip(cal.readings, rep["readings"]):
        assert mine.label == theirs["label"] and mine.converged and theirs["converged"]
        assert mine.train == (theirs["set"] == "train")
        assert list(mine.disks) == [d["disk"] for d in theirs["disks"]]
        assert np.allclose(mine.error, [d["error_m"] for d in theirs["disks"]], rtol=0,
                           atol=1e-12)
    assert set(cal.parameters) == {p["name"] for p in rep["parameters"]}


def test_calibrate_lm_gives_standard_errors():
    cal = lockplan.calibrate(cfg("measurements", "synthetic-60.yaml"), algorithm="lm")
    e = cal.parameters["youngs_modulus"]
    assert e.std_error > 0 and abs(e.value - 52e9) < 5 * e.std_error


def test_calibrate_bad_file_gives_file_line_col(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: %s\nreadings:\n  - label: x\n    stepz: []\n"
                   % cfg("robots", "paper-a.yaml"))
    with pytest.raises(lockplan.LockplanError) as e:
        lockplan.calibrate(str(bad))
    assert str(bad) + ":4:" in str(e.value)
    with pytest.raises(ValueError):
        lockplan.calibrate(str(bad), algorithm="fminsearch")


def test_displacement_round_trip():
    """Case 3 on elastic tendons (paper-b-elastic): solved by tensions, its
    tendons' displacements (and friction directions) replayed as
    displacement Steps give the same disks (1e-9 m) and tensions (1e-6
    relative); the displacement sequence file solves the same through its
    C steps and through its Python Steps (docs/displacement.md)."""
    robot = lockplan.Robot.load(cfg("robots", "paper-b-elastic.yaml"))
    seq = lockplan.Sequence.load(cfg("sequences", "case3.yaml"), robot)
    a, b = lockplan.Model(robot), lockplan.Model(robot)
    replay = []
    for k, st in enumerate(seq.steps):
        ra = a.solve_step(seq, k)
        ta = a.tendons()
        assert ra.converged and ta.n_taut == 0
        step = lockplan.Step(st.locks, gravity=st.gravity, loads=st.loads,
                             displacements=ta.displacements,
                             friction_directions=ta.friction_directions)
        replay.append(step)
        rb = b.solve_step(step)
        tb = b.tendons()
        assert rb.converged and tb.n_taut == robot.n_tendon
        assert np.max(np.linalg.norm(ra.positions - rb.positions, axis=1)) <= 1e-9
        assert np.max(np.abs(tb.tensions / ta.tensions - 1.0)) <= 1e-6
        assert np.max(np.abs(tb.displacements - ta.displacements)) <= 1e-11
    assert "displacements" in repr(replay[0])
    dseq = lockplan.Sequence.load(cfg("sequences", "case3-displacement.yaml"))
    assert all(s.displacements is not None for s in dseq.steps)
    m = lockplan.Model(dseq.robot)
    s1, s2 = m.solve(dseq), m.solve(dseq.steps)
    assert s1.all_converged and s2.all_converged
    assert np.array_equal(s1.positions, s2.positions)
    with pytest.raises(lockplan.LockplanError):
        lockplan.Step([0])  # neither tensions nor displacements
