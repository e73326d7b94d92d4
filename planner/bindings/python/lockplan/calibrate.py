"""Calibration from a measurements file: the Python side of tdcr_calibrate.h,
as `lockplan calibrate` runs it (the file's calibration block; the algorithm
may be overridden)."""
import ctypes
import math
from collections import namedtuple

import numpy as np

from . import _lib
from ._lib import lib
from .errors import LockplanError

Parameter = namedtuple("Parameter", "name start value std_error lower upper")
Parameter.__doc__ = ("A fitted parameter (SI: Pa, rad, 1, N): its start (the robot file's "
                     "value), fitted value, standard error (NaN for Nelder-Mead) and bounds.")

Reading = namedtuple("Reading", "label train converged disks error")
Reading.__doc__ = ("One reading at the fitted values: its label, whether it is in the "
                   "training set, whether its sequence converged, the measured disks and "
                   "each one's error (m; NaN when not converged).")

Calibration = namedtuple("Calibration", "parameters youngs_modulus friction pretension "
                                        "base_rotation_deg objective n_eval n_solve "
                                        "n_unconverged time_s length readings")
Calibration.__doc__ = ("A calibration: parameters (name -> Parameter), the fitted Young's "
                       "modulus (Pa), friction, pretension (N), base rotation (deg, about "
                       "x, y, z), the training objective (m), objective evaluations, model "
                       "solves, readings that did not converge, time (s), robot length (m) "
                       "and the readings.")

ALGORITHMS = {None: -1, "neldermead": 0, "lm": 1}


def calibrate(measurements_path, algorithm=None):
    """Fit the parameters of a measurements file (configs/measurements/README.md)
    to its training readings and evaluate every reading at the fitted values.
    algorithm: None (the file's), "neldermead" or "lm". Raises LockplanError
    with FILE:LINE:COL for a bad file."""
    if algorithm not in ALGORITHMS:
        raise ValueError("algorithm must be None, 'neldermead' or 'lm', got %r" % (algorithm,))
    err = ctypes.create_string_buffer(_lib.ERR_SZ)
    c = lib.tdcr_ffi_calibrate(_lib.path_arg(measurements_path), ALGORITHMS[algorithm], err,
                               _lib.ERR_SZ)
    if not c:
        raise LockplanError(_lib.text(err.value), "TDCR_EINVAL")
    try:
        iv = (ctypes.c_int * 5)()
        dv = np.zeros(9)
        lib.tdcr_ffi_calib_summary(c, iv, _lib.dbl(dv))
        params = {}
        pv = np.zeros(5)
        for i in range(iv[0]):
            name = _lib.text(lib.tdcr_ffi_calib_param(c, i, _lib.dbl(pv)))
            params[name] = Parameter(name, *(float(v) for v in pv))
        readings = []
        ri = (ctypes.c_int * 3)()
        disks = np.zeros(64, dtype=np.intc)
        errs = np.zeros(64)
        for i in range(iv[1]):
            label = _lib.text(lib.tdcr_ffi_calib_reading(c, i, ri, _lib.ints(disks),
                                                          _lib.dbl(errs)))
            n = ri[2]
            readings.append(Reading(label, bool(ri[0]), bool(ri[1]), disks[:n].copy(),
                                    errs[:n].copy()))
        rot = tuple(math.degrees(v) for v in dv[3:6])
        return Calibration(params, float(dv[0]), float(dv[1]), float(dv[2]), rot,
                           float(dv[6]), iv[2], iv[3], iv[4], float(dv[7]), float(dv[8]),
                           readings)
    finally:
        lib.tdcr_ffi_calib_destroy(c)
