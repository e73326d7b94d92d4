"""lockplan: the static model, compliance and lock-sequence planner of
tendon-driven continuum robots with rod-based locking, from Python.

A ctypes layer over the lockplan shared libraries (nothing is compiled for
it); numpy arrays in and out, SI units, the frames of docs/conventions.md. It
needs numpy: Debian's /usr/bin/python3 with python3-numpy; an interpreter
without numpy (a pyenv or venv python) gets an ImportError that says so.

    import lockplan
    robot = lockplan.Robot.load("configs/robots/paper-b.yaml")
    seq = lockplan.Sequence.load("configs/sequences/case3.yaml", robot)
    model = lockplan.Model(robot)
    sol = model.solve(seq)           # positions (steps, n+1, 3), converged, ...
    C = model.compliance()           # 6x6 at the last equilibrium
    print(lockplan.cmi(C).cmi3_si)   # m^3/N^3

Every failure raises lockplan.LockplanError with the library's message
(FILE:LINE:COL for input files); an argument C cannot take as it is (an
integer past C's int, text with a NUL, a complex array, a time limit or
seed out of range) raises lockplan.ArgumentError, a LockplanError and a
ValueError. A Model keeps its robot's C object alive: Robot.close() while
Models use it defers the free to the last one's close. A solve that does not converge is not an
error: its step has converged False and NaN positions.
"""
import sys as _sys

# Every module of the package passes numpy arrays: without numpy, say which
# interpreter has it instead of a ModuleNotFoundError from deep inside.
try:
    import numpy as _np  # noqa: F401
except ImportError:
    raise ImportError(
        "lockplan needs numpy, which this Python (%s, %d.%d) does not have. Debian's "
        "/usr/bin/python3 has it once the package python3-numpy is installed "
        "(apt-get install python3-numpy); run lockplan with /usr/bin/python3, or install "
        "numpy into this interpreter (python -m pip install numpy)."
        % (_sys.executable, _sys.version_info[0], _sys.version_info[1])) from None

from ._lib import lib as _clib
from .core import (CMI, Evaluation, Load, Model, Robot, Sequence, Solution, Step, StepArray,
                   StepResult, Tendons, cmi, counterpart, evaluate)
from .errors import ArgumentError, LockplanError
from .calibrate import Calibration, Parameter, Reading, calibrate
from .plan import Alternative, Plan, plan
from .client import Client, ServeError

__version__ = _clib.tdcr_version().decode()

__all__ = ["Alternative", "ArgumentError", "CMI", "Calibration", "Client", "Evaluation", "Load",
           "LockplanError", "Model", "Parameter", "Plan", "Reading", "Robot", "Sequence",
           "ServeError", "Solution", "Step", "StepArray", "StepResult", "Tendons", "calibrate",
           "cmi", "counterpart", "evaluate", "plan", "__version__"]
