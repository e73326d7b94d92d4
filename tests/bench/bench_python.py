"""bench_python.py: the Python package's overhead per solve, on top of the C
solve (never run by ctest; timings only).

    PYTHONPATH=build/release/python /usr/bin/python3 tests/bench/bench_python.py

Workload: Case 3 (configs/sequences/case3.yaml, robot paper-b, 3 steps),
replayed from the straight start again and again. Three ways, each the
median of R rounds of N replays:
  c      tdcr_data_reset + tdcr_solve_step through bare ctypes calls with
         prebuilt arguments: the C solve plus the bare foreign-call cost;
  step   Model.reset + Model.solve_step(StepArray, k): a new numpy
         positions (n+1, 3) and rotations (n+1, 3, 3) per step, a
         StepResult (the per-step API);
  seq    Model.solve(sequence): one call per replay, (steps, n+1, 3) arrays.
Overhead per solve = python time - c time, plus the cost of one bare
ctypes call (measured on tdcr_ffi_robot_length), which the c row already
pays once per step and which C callers do not. A replay's solves take
hundreds of microseconds with a few percent of run-to-run noise, so the
overhead is measured where the solve is nearly free: the last step solved
again at its own equilibrium (the same wrapper work: arrays, the copy of
the shape, the result). The replay rows give it in context.
"""
import ctypes
import os
import statistics
import sys
import time

import lockplan
from lockplan._lib import lib

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
N, R = 300, 7


def median_time(fn, n=N, rounds=R):
    ts = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        ts.append((time.perf_counter() - t0) / n)
    return statistics.median(ts)


def main():
    robot = lockplan.Robot.load(os.path.join(SRC, "configs/robots/paper-b.yaml"))
    seq = lockplan.Sequence.load(os.path.join(SRC, "configs/sequences/case3.yaml"), robot)
    m = lockplan.Model(robot)
    arr = lockplan.StepArray(robot, seq.steps)
    ns = seq.n_step
    rp, dp = robot.ptr, m.ptr
    lib.tdcr_solve_step.restype = ctypes.c_int
    lib.tdcr_solve_step.argtypes = [ctypes.c_void_p] * 3
    cs = [lib.tdcr_ffi_step_at(arr.ptr, k) for k in range(ns)]

    def c_replay():
        lib.tdcr_data_reset(rp, dp)
        for k in range(ns):
            lib.tdcr_solve_step(rp, dp, cs[k])

    def step_replay():
        m.reset()
        for k in range(ns):
            m.solve_step(arr, k)

    def seq_replay():
        m.solve(seq)

    # the same wrapper work around a solve that costs almost nothing: the
    # last step again, at its own equilibrium (converged at the first
    # residual), so that the difference is not lost in the solve's noise
    last = ns - 1

    def c_again():
        lib.tdcr_solve_step(rp, dp, cs[last])

    def step_again():
        m.solve_step(arr, last)

    assert m.solve(seq).all_converged
    assert m.solve_step(arr, last).iterations <= 1
    fns = (c_replay, step_replay, seq_replay)
    for f in fns:  # warm up
        f()
    # rounds interleaved, so that a change of machine load hits all of them
    ts = [[], [], []]
    for _ in range(R):
        for i, f in enumerate(fns):
            ts[i].append(median_time(f, rounds=1))
    t_c, t_step, t_seq = (statistics.median(t) for t in ts)
    m.solve(seq)
    ta = [[], []]
    for _ in range(R):
        for i, f in enumerate((c_again, step_again)):
            ta[i].append(median_time(f, n=5000, rounds=1))
    a_c, a_step = (statistics.median(t) for t in ta)
    t_call = median_time(lambda: lib.tdcr_ffi_robot_length(rp), n=100000, rounds=5)
    print("lockplan %s, Case 3 (paper-b, %d steps), medians of %d interleaved rounds"
          % (lockplan.__version__, ns, R))
    print("%-44s %10s %12s" % ("", "per replay", "per solve"))
    print("%-44s %8.1f us %10.2f us" % ("replay: C (bare ctypes calls)", 1e6 * t_c, 1e6 * t_c / ns))
    print("%-44s %8.1f us %10.2f us" % ("replay: Model.solve_step(StepArray, k)", 1e6 * t_step,
                                         1e6 * t_step / ns))
    print("%-44s %8.1f us %10.2f us" % ("replay: Model.solve(sequence)", 1e6 * t_seq,
                                         1e6 * t_seq / ns))
    print("%-44s %24.2f us" % ("at equilibrium: C (bare ctypes call)", 1e6 * a_c))
    print("%-44s %24.2f us" % ("at equilibrium: Model.solve_step", 1e6 * a_step))
    print("one bare ctypes call: %.2f us" % (1e6 * t_call))
    print("Python overhead per solve (at equilibrium, + one bare call): %.2f us (target < 20 us)"
          % (1e6 * (a_step - a_c + t_call)))
    print("Python overhead per solve (replays, noisier): solve_step %.1f us, solve(sequence) "
          "%.1f us" % (1e6 * ((t_step - t_c) / ns + t_call), 1e6 * ((t_seq - t_c) / ns + t_call)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
