"""Plans from goal files: the Python side of tdcr_planner.h (tdcr_plan_run).
Calibration is in calibrate.py."""
import ctypes
import math
import numbers
from collections import namedtuple

import numpy as np

from . import _lib
from ._lib import lib
from .core import Robot, _raise, _status, _steps_from_c
from .errors import ArgumentError, LockplanError

Alternative = namedtuple("Alternative", "steps structure reached converged shape_ok cmi_ok "
                                        "worst disk_error measure free_length tip origin pair "
                                        "status")
Alternative.__doc__ = (
    "One evaluated lock-and-tension sequence of a plan (tdcr_plan_alt): its steps, "
    "its lock structure as text, whether it reached the goal, worst error/tolerance, "
    "worst disk distance (m), the goal's CMI measure (SI), backbone length outside "
    "locked portions (m), tip (m), origin ('search' or 'counterpart'), the index of "
    "its reversed-order partner (or None) and its replay status.")

Plan = namedtuple("Plan", "reached alternatives n_structure n_refined stopped n_solve time_s "
                          "robot")
Plan.__doc__ = ("A plan: alternatives[0] is the plan (the closest one when reached is "
                "False); n_solve model solves in time_s seconds; stopped when the time "
                "limit, solve cap or callback ended the search.")


def plan(goal_path, robot=None, seed=None, time_limit=None):
    """Search lock-and-tension sequences for a goal file (configs/goals/README.md).
    robot: a Robot (default: the one the goal names); seed and time_limit (s)
    override the goal's search settings, as `lockplan plan --seed --time-limit`
    (seed an integer 0..2^32-1, time_limit a finite number > 0; anything else
    raises ArgumentError). Raises LockplanError for bad input (FILE:LINE:COL) or when no candidate
    converged (TDCR_ENOPLAN)."""
    seed = _seed_arg(seed)
    time_limit = _time_limit_arg(time_limit)
    err = ctypes.create_string_buffer(_lib.ERR_SZ)
    # one parse: without a robot, the loader loads the one the goal names
    g = lib.tdcr_goal_load(_lib.path_arg(goal_path), None if robot is None else robot.ptr, err,
                           _lib.ERR_SZ)
    if not g:
        raise LockplanError(_lib.text(err.value), "TDCR_EPARSE")
    if robot is None:
        rp = lib.tdcr_goal_take_robot(g)
        if not rp:
            lib.tdcr_goal_destroy(g)
            raise LockplanError("%s: names no robot" % goal_path, "TDCR_EPARSE")
        robot = Robot(rp)
    out = ctypes.c_void_p()
    try:
        st = lib.tdcr_ffi_goal_set_search(g, seed is not None, seed or 0, time_limit, err,
                                          _lib.ERR_SZ)
        if st:
            _raise(st, _lib.text(err.value))
        st = lib.tdcr_plan_run(robot.ptr, g, None, ctypes.byref(out), err, _lib.ERR_SZ)
        if st:
            _raise(st, _lib.text(err.value))
        return _read_plan(out, robot)
    finally:
        lib.tdcr_plan_destroy(out)
        lib.tdcr_goal_destroy(g)


SEED_MAX = 2**32 - 1  # TDCR_FFI_SEED_MAX, as `lockplan plan --seed`


def _seed_arg(seed):
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise ArgumentError("seed: %r is not an integer (0..%d)" % (seed, SEED_MAX))
    if not 0 <= seed <= SEED_MAX:
        raise ArgumentError("seed: %d is outside 0..%d" % (seed, SEED_MAX))
    return int(seed)


def _time_limit_arg(t):
    """seconds > 0 and finite; 0.0 (for C: keep the goal's) when None"""
    if t is None:
        return 0.0
    if isinstance(t, bool) or not isinstance(t, numbers.Real):
        raise ArgumentError("time_limit: %r is not a number of seconds" % (t,))
    t = float(t)
    if not (math.isfinite(t) and t > 0.0):
        raise ArgumentError("time_limit: %r s is not a finite number > 0" % t)
    return t


def _read_plan(p, robot):
    iv = (ctypes.c_int * 5)()
    dv = np.zeros(2)
    lib.tdcr_ffi_plan_summary(p, iv, _lib.dbl(dv))
    alts = []
    buf = ctypes.create_string_buffer(512)
    for i in range(iv[1]):
        ai = (ctypes.c_int * 8)()
        ad = np.zeros(7)
        steps = lib.tdcr_ffi_plan_alt(p, i, ai, _lib.dbl(ad))
        lib.tdcr_ffi_plan_alt_structure(p, i, buf, 512)
        alts.append(Alternative(
            steps=_steps_from_c(steps, ai[0], robot.n_tendon), structure=_lib.text(buf.value),
            reached=bool(ai[4]), converged=bool(ai[1]), shape_ok=bool(ai[2]),
            cmi_ok=bool(ai[3]), worst=float(ad[0]), disk_error=float(ad[1]),
            measure=float(ad[2]), free_length=float(ad[3]), tip=ad[4:7].copy(),
            origin="counterpart" if ai[5] else "search", pair=ai[6] if ai[6] >= 0 else None,
            status=_status(ai[7])))
    return Plan(bool(iv[0]), alts, iv[2], iv[3], bool(iv[4]), int(dv[0]), float(dv[1]), robot)
