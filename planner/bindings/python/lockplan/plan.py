"""Plans from goal files: the Python side of tdcr_planner.h (tdcr_plan_run).
Calibration is in calibrate.py."""
import ctypes
from collections import namedtuple

import numpy as np

from . import _lib
from ._lib import lib
from .core import Robot, _raise, _status, _steps_from_c
from .errors import LockplanError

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
    override the goal's search settings, as `lockplan plan --seed --time-limit`.
    Raises LockplanError for bad input (FILE:LINE:COL) or when no candidate
    converged (TDCR_ENOPLAN)."""
    err = ctypes.create_string_buffer(_lib.ERR_SZ)
    if robot is None:
        head = lib.tdcr_goal_load(_lib.path_arg(goal_path), None, err, _lib.ERR_SZ)
        if not head:
            raise LockplanError(_lib.text(err.value), "TDCR_EPARSE")
        rpath = _lib.text(lib.tdcr_ffi_goal_robot_path(head))
        lib.tdcr_goal_destroy(head)
        if rpath is None:
            raise LockplanError("%s: names no robot" % goal_path, "TDCR_EPARSE")
        robot = Robot.load(rpath)
    g = lib.tdcr_goal_load(_lib.path_arg(goal_path), robot.ptr, err, _lib.ERR_SZ)
    if not g:
        raise LockplanError(_lib.text(err.value), "TDCR_EPARSE")
    out = ctypes.c_void_p()
    try:
        lib.tdcr_ffi_goal_set_search(g, -1 if seed is None else int(seed),
                                     0.0 if time_limit is None else float(time_limit))
        st = lib.tdcr_plan_run(robot.ptr, g, None, ctypes.byref(out), err, _lib.ERR_SZ)
        if st:
            _raise(st, _lib.text(err.value))
        return _read_plan(out, robot)
    finally:
        lib.tdcr_plan_destroy(out)
        lib.tdcr_goal_destroy(g)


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
