"""ctypes declarations of the lockplan shared libraries.

The libraries are found through _paths.LIBRARY_DIR (written by CMake: the
build tree, or the install prefix relative to this package), or the
environment variable LOCKPLAN_LIBRARY_DIR. Only libtdcr_ffi is opened by
path; its DT_NEEDED entries bring in libtdcr_planner, libtdcr_stiffness and
libtdcr_model, whose public tdcr_* functions are resolved through the same
handle. Every function gets argtypes/restype here, so a wrong call raises
ctypes.ArgumentError instead of corrupting memory.
"""
import ctypes
import math
import numbers
import os

import numpy as np

from . import _paths
from .errors import ArgumentError

_DIR = os.environ.get("LOCKPLAN_LIBRARY_DIR", _paths.LIBRARY_DIR)


def _open():
    path = os.path.join(_DIR, "libtdcr_ffi.so")
    if not os.path.exists(path):
        raise ImportError(
            "lockplan: %s not found (set LOCKPLAN_LIBRARY_DIR to the directory of "
            "the lockplan libraries)" % path)
    return ctypes.CDLL(path)


lib = _open()

c_int_p = ctypes.POINTER(ctypes.c_int)
c_double_p = ctypes.POINTER(ctypes.c_double)
vp = ctypes.c_void_p
ERR_SZ = 1024

# status codes of tdcr_model.h (tdcr_status)
OK, EINVAL, ENOMEM, EIO, EPARSE, ENOCONV, ENUMERIC, ENOPLAN = range(8)


def dbl(a):
    """Pointer to the data of a C-contiguous float64 array."""
    return a.ctypes.data_as(c_double_p)


def ints(a):
    """Pointer to the data of a C-contiguous intc array."""
    return a.ctypes.data_as(c_int_p)


def f64(x, shape=None, what="array"):
    """x as a C-contiguous float64 array (of the given shape). A complex
    array is refused: numpy's cast would drop the imaginary part."""
    if np.iscomplexobj(x):
        raise ArgumentError("%s: complex values where real ones are needed (the imaginary "
                            "part would be dropped)" % what)
    try:
        a = np.ascontiguousarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ArgumentError("%s: not an array of real numbers (%s)" % (what, e)) from None
    if shape is not None and a.shape != shape:
        raise ArgumentError("%s: expected an array of shape %s, got %s" % (what, shape, a.shape))
    return a


INT_MIN, INT_MAX = -2**31, 2**31 - 1


def c_int(x, what):
    """An integral value that fits C's int (ctypes and numpy would wrap
    2**31 to -2**31 or truncate 1.5 to 1)."""
    if isinstance(x, bool) or not isinstance(x, (numbers.Integral, numbers.Real)):
        raise ArgumentError("%s: %r is not an integer" % (what, x))
    if not isinstance(x, numbers.Integral):
        if not math.isfinite(x) or x != int(x):
            raise ArgumentError("%s: %r is not an integer" % (what, x))
    v = int(x)
    if not INT_MIN <= v <= INT_MAX:
        raise ArgumentError("%s: %d is outside C's int (%d..%d)" % (what, v, INT_MIN, INT_MAX))
    return v


def text_arg(s, what):
    """str (UTF-8) or bytes for a char* argument: C reads up to the first
    NUL, so text that holds one is refused instead of silently cut."""
    if isinstance(s, str):
        k, n, b = s.find("\0"), len(s), None
    else:
        b = bytes(s)
        k, n = b.find(b"\0"), len(b)
    if k >= 0:
        raise ArgumentError("%s: NUL character at character %d of %d (C would stop reading "
                            "there)" % (what, k + 1, n))
    return b if b is not None else s.encode()


_sig = {
    # model
    "tdcr_status_str": (ctypes.c_char_p, [ctypes.c_int]),
    "tdcr_version": (ctypes.c_char_p, []),
    "tdcr_gsl_error_handler_off": (None, []),
    "tdcr_robot_load": (vp, [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_size_t]),
    "tdcr_robot_load_string": (vp, [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p,
                                    ctypes.c_size_t]),
    "tdcr_robot_destroy": (None, [vp]),
    "tdcr_sequence_load": (vp, [ctypes.c_char_p, vp, ctypes.c_char_p, ctypes.c_size_t]),
    "tdcr_sequence_take_robot": (vp, [vp]),
    "tdcr_sequence_load_string": (vp, [ctypes.c_char_p, ctypes.c_char_p, vp, ctypes.c_char_p,
                                       ctypes.c_size_t]),
    "tdcr_sequence_destroy": (None, [vp]),
    "tdcr_data_create": (vp, [vp]),
    "tdcr_data_destroy": (None, [vp]),
    "tdcr_data_reset": (None, [vp, vp]),
    # stiffness
    "tdcr_compliance_work_create": (vp, [vp]),
    "tdcr_compliance_work_destroy": (None, [vp]),
    "tdcr_compliance": (ctypes.c_int, [vp, vp, vp, c_double_p]),
    # planner
    "tdcr_goal_load": (vp, [ctypes.c_char_p, vp, ctypes.c_char_p, ctypes.c_size_t]),
    "tdcr_goal_take_robot": (vp, [vp]),
    "tdcr_goal_destroy": (None, [vp]),
    "tdcr_plan_run": (ctypes.c_int, [vp, vp, vp, ctypes.POINTER(vp), ctypes.c_char_p,
                                     ctypes.c_size_t]),
    "tdcr_plan_destroy": (None, [vp]),
    # ffi (tdcr_ffi.h)
    "tdcr_ffi_robot_sizes": (None, [vp, c_int_p]),
    "tdcr_ffi_robot_length": (ctypes.c_double, [vp]),
    "tdcr_ffi_robot_locks": (None, [vp, c_int_p]),
    "tdcr_ffi_robot_path": (ctypes.c_char_p, [vp]),
    "tdcr_ffi_steps_create": (vp, [ctypes.c_int]),
    "tdcr_ffi_steps_destroy": (None, [vp]),
    "tdcr_ffi_step_at": (vp, [vp, ctypes.c_int]),
    "tdcr_ffi_step_set": (ctypes.c_int, [vp, vp, ctypes.c_int, c_int_p, ctypes.c_int,
                                         c_double_p, c_double_p, ctypes.c_char_p,
                                         ctypes.c_size_t]),
    "tdcr_ffi_step_add_load": (ctypes.c_int, [vp, vp, ctypes.c_int, c_double_p, c_double_p,
                                              ctypes.c_char_p, ctypes.c_size_t]),
    "tdcr_ffi_step_get": (None, [vp, c_int_p, c_int_p, c_double_p, c_double_p, c_int_p,
                                 c_int_p]),
    "tdcr_ffi_step_load": (ctypes.c_int, [vp, ctypes.c_int, c_int_p, c_double_p, c_double_p]),
    "tdcr_ffi_step_set_displacement": (ctypes.c_int, [vp, vp, ctypes.c_int, c_double_p, c_int_p,
                                                      ctypes.c_char_p, ctypes.c_size_t]),
    "tdcr_ffi_step_displacement": (ctypes.c_int, [vp, c_double_p, c_int_p]),
    "tdcr_ffi_data_tendons": (None, [vp, vp, c_double_p, c_double_p, c_int_p, c_int_p]),
    "tdcr_ffi_sequence_n_step": (ctypes.c_int, [vp]),
    "tdcr_ffi_sequence_steps": (vp, [vp]),
    "tdcr_ffi_sequence_robot_path": (ctypes.c_char_p, [vp]),
    "tdcr_ffi_data_errmsg": (ctypes.c_char_p, [vp]),
    # the hot path takes addresses as plain ints (ndarray.ctypes.data): no
    # pointer objects are built per call
    "tdcr_ffi_solve_step": (ctypes.c_int, [vp, vp, vp, vp, vp, vp, vp]),
    "tdcr_ffi_solve_sequence": (ctypes.c_int, [vp, vp, vp, ctypes.c_int, vp, vp, vp, vp, vp,
                                               vp]),
    "tdcr_ffi_cmi": (ctypes.c_int, [c_double_p, c_double_p, c_double_p, c_double_p]),
    "tdcr_ffi_counterpart": (ctypes.c_int, [vp, vp, ctypes.c_int, vp, c_int_p,
                                            ctypes.c_char_p, ctypes.c_size_t]),
    "tdcr_ffi_goal_robot_path": (ctypes.c_char_p, [vp]),
    "tdcr_ffi_goal_set_search": (ctypes.c_int, [vp, ctypes.c_int, ctypes.c_ulong,
                                                ctypes.c_double, ctypes.c_char_p,
                                                ctypes.c_size_t]),
    "tdcr_ffi_plan_summary": (None, [vp, c_int_p, c_double_p]),
    "tdcr_ffi_plan_alt": (vp, [vp, ctypes.c_int, c_int_p, c_double_p]),
    "tdcr_ffi_plan_alt_structure": (None, [vp, ctypes.c_int, ctypes.c_char_p,
                                           ctypes.c_size_t]),
    "tdcr_ffi_calibrate": (vp, [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                                ctypes.c_size_t]),
    "tdcr_ffi_calib_destroy": (None, [vp]),
    "tdcr_ffi_calib_summary": (None, [vp, c_int_p, c_double_p]),
    "tdcr_ffi_calib_param": (ctypes.c_char_p, [vp, ctypes.c_int, c_double_p]),
    "tdcr_ffi_calib_reading": (ctypes.c_char_p, [vp, ctypes.c_int, c_int_p, c_int_p,
                                                 c_double_p]),
}

for _name, (_res, _args) in _sig.items():
    _f = getattr(lib, _name)
    _f.restype = _res
    _f.argtypes = _args

# GSL's default handler would abort the interpreter on a numerical error:
# the library reports errors by status instead (tdcr_model.h).
lib.tdcr_gsl_error_handler_off()


def status_name(s):
    return lib.tdcr_status_str(s).decode()


def text(b):
    return b.decode("utf-8", "replace") if b is not None else None


def path_arg(p):
    return text_arg(os.fsencode(os.fspath(p)), "path")
