"""Robots, steps, sequences, solves, compliance and the reversed-order
counterpart: the Python side of tdcr_model.h and tdcr_stiffness.h.

Ownership mirrors the C API: a Robot owns its tdcr_robot, a Model its
tdcr_data (and compliance work), a Sequence its tdcr_sequence. Each frees
its object in close() (also called by `with` and by garbage collection) and
keeps a reference to the Robot it was made for, so the robot outlives it.

The C robot outlives every Model made from it, whatever the user closes: a
tdcr_data points at its tdcr_robot, so Robot.close() while a Model is open
only marks the Robot closed (nothing new can be made from it: Model(),
Sequence.load(), StepArray() and plan() raise "Robot is closed") and the C
robot is freed when the last of its Models closes. Open Models keep working
until then. Arguments C would truncate, wrap or cut raise ArgumentError
before reaching it.
Arrays are numpy float64 in SI units, in the base frame of CONVENTIONS.md.
"""
import ctypes
from collections import namedtuple

import numpy as np

from . import _lib
from ._lib import lib
from .errors import ArgumentError, LockplanError

_solve_step = lib.tdcr_ffi_solve_step

STATUS_NAMES = ("TDCR_OK", "TDCR_EINVAL", "TDCR_ENOMEM", "TDCR_EIO", "TDCR_EPARSE",
                "TDCR_ENOCONV", "TDCR_ENUMERIC", "TDCR_ENOPLAN")
MODEL_KINDS = ("auto", "full", "planar")


def _status(s):
    return STATUS_NAMES[s] if 0 <= s < len(STATUS_NAMES) else str(s)


def _raise(s, message):
    raise LockplanError(message or _lib.status_name(s), _status(s))


class _Handle:
    """An owned C object: ptr, and the destroy function that frees it."""

    _destroy = None

    def __init__(self, ptr):
        self._ptr = ptr

    @property
    def ptr(self):
        if not self._ptr:
            raise LockplanError("%s is closed" % type(self).__name__)
        return self._ptr

    def close(self):
        if self._ptr:
            type(self)._destroy(self._ptr)
            self._ptr = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: the process frees it
            pass


# ------------------------------------------------------------ robots

class Robot(_Handle):
    """A robot description (tdcr_robot), read-only once loaded. close()
    while Models use it defers the free to the last Model's close (module
    docstring); .closed says whether the user closed it."""

    _destroy = staticmethod(lib.tdcr_robot_destroy)

    def __init__(self, ptr):
        super().__init__(ptr)
        self._closed = False
        self._users = 0  # open Models whose tdcr_data points at this robot
        sizes = (ctypes.c_int * 4)()
        lib.tdcr_ffi_robot_sizes(ptr, sizes)
        self.n_disk, self.n_tendon, self.n_backbone, self.n_lock = list(sizes)
        self.length = lib.tdcr_ffi_robot_length(ptr)
        locks = np.zeros(self.n_lock, dtype=np.intc)
        lib.tdcr_ffi_robot_locks(ptr, _lib.ints(locks))
        self.lock_disks = locks.astype(int)
        self.path = _lib.text(lib.tdcr_ffi_robot_path(ptr))

    @property
    def ptr(self):
        if self._closed or not self._ptr:
            raise LockplanError("Robot is closed", "TDCR_EINVAL")
        return self._ptr

    @property
    def closed(self):
        return self._closed or not self._ptr

    def close(self):
        """Closed for the user at once; the C robot is freed now, or when the
        last Model using it closes."""
        self._closed = True
        if self._users == 0:
            super().close()

    def _acquire(self):
        """A Model starts using the C robot: its address."""
        p = self.ptr
        self._users += 1
        return p

    def _release(self):
        self._users -= 1
        if self._users == 0 and self._closed:
            super().close()

    @classmethod
    def load(cls, path):
        """Read a robot YAML file. Raises LockplanError ("FILE:LINE:COL: ...")."""
        err = ctypes.create_string_buffer(_lib.ERR_SZ)
        p = lib.tdcr_robot_load(_lib.path_arg(path), err, _lib.ERR_SZ)
        if not p:
            raise LockplanError(_lib.text(err.value), "TDCR_EPARSE")
        return cls(p)

    @classmethod
    def from_string(cls, yaml, name="<string>"):
        """A robot from YAML text; name stands for FILE in messages. Text or
        name with a NUL character raises ArgumentError (C would stop there)."""
        err = ctypes.create_string_buffer(_lib.ERR_SZ)
        p = lib.tdcr_robot_load_string(_lib.text_arg(yaml, "robot text"),
                                       _lib.text_arg(name, "name"), err, _lib.ERR_SZ)
        if not p:
            raise LockplanError(_lib.text(err.value), "TDCR_EPARSE")
        return cls(p)

    def __repr__(self):
        return "Robot(%r, n_disk=%d, n_tendon=%d, locks=%s)" % (
            self.path, self.n_disk, self.n_tendon, list(self.lock_disks))


# ------------------------------------------------------------ steps

Load = namedtuple("Load", "disk force moment")
Load.__doc__ = "A load on a disk's centre: force (N) and moment (N*m), base frame."


class Step:
    """One step (D_e, tau_e): engaged lock disks, applied tensions (N; the
    robot's pretension is added by the solve), gravity (m/s^2) and loads.
    Or, instead of tensions, displacements (m: how far each tendon is pulled
    in from where it lies in the straight robot; docs/displacement.md) with
    optional friction_directions (-1, 0, 1 each; 0: the solve decides).
    Lock and load disk numbers must be integers within C's int, the arrays
    real (ArgumentError otherwise); whether they fit a robot is checked when
    the step is solved or put in a StepArray."""

    def __init__(self, locks, tensions=None, gravity=(0.0, 0.0, 0.0), loads=(), line=0,
                 displacements=None, friction_directions=None):
        if (tensions is None) == (displacements is None):
            raise ArgumentError("a step gives tensions or displacements (one of them)")
        self.locks = [_lib.c_int(x, "step lock") for x in locks]
        self.displacements = (None if displacements is None else
                              _lib.f64(displacements, what="step displacements").reshape(-1).copy())
        self.friction_directions = (None if friction_directions is None else
                                    [_lib.c_int(x, "friction direction")
                                     for x in friction_directions])
        if tensions is None:
            tensions = np.zeros(len(self.displacements))
        self.tensions = _lib.f64(tensions, what="step tensions").reshape(-1).copy()
        self.gravity = _lib.f64(gravity, what="step gravity").reshape(3).copy()
        self.loads = [Load(_lib.c_int(l[0], "load disk"), _lib.f64(l[1], (3,), "load force"),
                           _lib.f64(l[2], (3,), "load moment"))
                      for l in loads]
        self.line = line

    def __repr__(self):
        if self.displacements is not None:
            return "Step(locks=%s, displacements=%s)" % (self.locks, list(self.displacements))
        return "Step(locks=%s, tensions=%s)" % (self.locks, list(self.tensions))


def _step_size():
    a = lib.tdcr_ffi_steps_create(2)
    try:
        return lib.tdcr_ffi_step_at(a, 1) - a
    finally:
        lib.tdcr_ffi_steps_destroy(a)


_STEP_SIZE = _step_size()


def _read_step(ptr):
    n_lock, n_load, line = ctypes.c_int(), ctypes.c_int(), ctypes.c_int()
    locks = (ctypes.c_int * 64)()
    tens = np.zeros(16)
    grav = np.zeros(3)
    lib.tdcr_ffi_step_get(ptr, ctypes.byref(n_lock), locks, _lib.dbl(tens), _lib.dbl(grav),
                          ctypes.byref(n_load), ctypes.byref(line))
    loads = []
    for i in range(n_load.value):
        disk, f, m = ctypes.c_int(), np.zeros(3), np.zeros(3)
        lib.tdcr_ffi_step_load(ptr, i, ctypes.byref(disk), _lib.dbl(f), _lib.dbl(m))
        loads.append(Load(disk.value, f, m))
    disp, fric = np.zeros(16), (ctypes.c_int * 16)()
    if not lib.tdcr_ffi_step_displacement(ptr, _lib.dbl(disp), fric):
        disp, fric = None, None
    return n_lock.value, list(locks[:n_lock.value]), tens, grav, line.value, loads, disp, fric


class StepArray(_Handle):
    """Steps converted once to a C array of tdcr_step for robot (checked
    against its sizes), so that repeated solves pay no conversion. Only a
    Model of the same robot solves it."""

    _destroy = staticmethod(lib.tdcr_ffi_steps_destroy)

    def __init__(self, robot, steps):
        self._fill(robot, robot.ptr, steps)

    @classmethod
    def _for_model(cls, robot, rptr, steps):
        """A Model's own conversion: its robot may be closed (not freed)."""
        out = cls.__new__(cls)
        out._fill(robot, rptr, steps)
        return out

    def _fill(self, robot, rptr, steps):
        steps = list(steps)
        if not steps:
            raise LockplanError("no steps", "TDCR_EINVAL")
        n = _lib.c_int(len(steps), "number of steps")
        super().__init__(lib.tdcr_ffi_steps_create(n))
        if not self._ptr:
            raise MemoryError("lockplan: no memory for %d steps" % len(steps))
        self.n = n
        self.robot = robot
        err = ctypes.create_string_buffer(_lib.ERR_SZ)
        for i, s in enumerate(steps):
            at = lib.tdcr_ffi_step_at(self._ptr, i)
            locks = np.ascontiguousarray(s.locks, dtype=np.intc)
            tens = _lib.f64(s.tensions)
            st = lib.tdcr_ffi_step_set(rptr, at, len(locks), _lib.ints(locks), len(tens),
                                       _lib.dbl(tens), _lib.dbl(_lib.f64(s.gravity, (3,))),
                                       err, _lib.ERR_SZ)
            if st:
                _raise(st, "step %d: %s" % (i + 1, _lib.text(err.value)))
            if s.displacements is not None:
                disp = _lib.f64(s.displacements)
                fric = None
                if s.friction_directions is not None:
                    fric = np.ascontiguousarray(s.friction_directions, dtype=np.intc)
                st = lib.tdcr_ffi_step_set_displacement(
                    rptr, at, len(disp), _lib.dbl(disp),
                    None if fric is None else _lib.ints(fric), err, _lib.ERR_SZ)
                if st:
                    _raise(st, "step %d: %s" % (i + 1, _lib.text(err.value)))
            for ld in s.loads:
                st = lib.tdcr_ffi_step_add_load(rptr, at, ld.disk,
                                                _lib.dbl(_lib.f64(ld.force, (3,))),
                                                _lib.dbl(_lib.f64(ld.moment, (3,))), err,
                                                _lib.ERR_SZ)
                if st:
                    _raise(st, "step %d: %s" % (i + 1, _lib.text(err.value)))


def _steps_from_c(ptr, n, n_tendon):
    out = []
    for i in range(n):
        at = lib.tdcr_ffi_step_at(ptr, i)
        _, locks, tens, grav, line, loads, disp, fric = _read_step(at)
        if disp is not None:
            out.append(Step(locks, None, grav, loads, line=line, displacements=disp[:n_tendon],
                            friction_directions=list(fric[:n_tendon])))
        else:
            out.append(Step(locks, tens[:n_tendon], grav, loads, line=line))
    return out


# ------------------------------------------------------------ sequences

class Sequence(_Handle):
    """A sequence file (tdcr_sequence) checked against its robot; .steps
    gives its steps as Step objects (locks, tensions, gravity, loads). A
    step's tension path (`path:` in the file) is not read into Python;
    solving the Sequence itself uses its C steps."""

    _destroy = staticmethod(lib.tdcr_sequence_destroy)

    def __init__(self, ptr, robot):
        super().__init__(ptr)
        self.robot = robot
        self.n_step = lib.tdcr_ffi_sequence_n_step(ptr)
        self.steps = _steps_from_c(lib.tdcr_ffi_sequence_steps(ptr), self.n_step,
                                   robot.n_tendon)

    @classmethod
    def load(cls, path, robot=None):
        """Read a sequence file and (unless given) the robot it names.
        Raises LockplanError with "FILE:LINE:COL: ..." for bad input."""
        err = ctypes.create_string_buffer(_lib.ERR_SZ)
        # one parse: without a robot, the loader loads the one the file names
        p = lib.tdcr_sequence_load(_lib.path_arg(path), None if robot is None else robot.ptr,
                                   err, _lib.ERR_SZ)
        if not p:
            raise LockplanError(_lib.text(err.value), "TDCR_EPARSE")
        if robot is None:
            robot = Robot(lib.tdcr_sequence_take_robot(p))
        return cls(p, robot)

    def c_steps(self):
        return lib.tdcr_ffi_sequence_steps(self.ptr), self.n_step


# ------------------------------------------------------------ solves

Tendons = namedtuple("Tendons", "tensions displacements friction_directions n_taut")


class StepResult(namedtuple("StepResult",
                            "converged positions rotations residual iterations n_portion model")):
    """One solved step. positions (n+1, 3) m and rotations (n+1, 3, 3) of
    disks 0..n are NaN when the step did not converge (never a shape)."""

    @property
    def tip(self):
        return self.positions[-1]


class Solution(namedtuple("Solution",
                          "converged positions rotations residual iterations failed_step")):
    """A solved sequence, per step k: converged[k], positions[k] (n+1, 3),
    rotations[k] (n+1, 3, 3), residual[k] (N*m), iterations[k].
    failed_step: index of the first step that did not converge, or None;
    it and every later step have NaN shapes."""

    @property
    def all_converged(self):
        return bool(np.all(self.converged))


CMI = namedtuple("CMI", "cmi6_si cmi6_mm cmi3_si cmi3_mm log10_cmi6_si log10_cmi6_mm "
                        "log10_cmi3_si log10_cmi3_mm sv6 sv3")
CMI.__doc__ = ("Compliance manipulability indices (tdcr_cmi): cmi6 in rad^3/N^6 (SI and "
               "mm units), cmi3 in m^3/N^3 and mm^3/N^3, their log10s, and the singular "
               "values sv6 (SI, mixed units) and sv3 (m/N).")


def cmi(C):
    """CMI of a 6x6 compliance matrix (SI, row-major as numpy). A complex
    matrix raises ArgumentError (its imaginary part would be dropped)."""
    C = _lib.f64(C, (6, 6), "cmi: compliance matrix")
    vals = np.zeros(8)
    sv6 = np.zeros(6)
    sv3 = np.zeros(3)
    st = lib.tdcr_ffi_cmi(_lib.dbl(C), _lib.dbl(vals), _lib.dbl(sv6), _lib.dbl(sv3))
    if st:
        _raise(st, "cmi: " + _lib.status_name(st))
    return CMI(*[float(v) for v in vals], sv6, sv3)


class Model(_Handle):
    """Solve state for one robot (tdcr_data): an equilibrium that steps move
    from, plus all working memory. One per thread; reuse it across solves
    (it never allocates while solving). It keeps its robot's C object alive
    until it closes, even when the Robot is closed first."""

    _destroy = staticmethod(lib.tdcr_data_destroy)

    def __init__(self, robot):
        self._held = None
        p = lib.tdcr_data_create(robot.ptr)
        if not p:
            raise MemoryError("lockplan: tdcr_data_create failed")
        super().__init__(p)
        robot._acquire()
        self._held = robot
        self.robot = robot
        self._work = None
        self._nd = robot.n_disk + 1
        self._info = (ctypes.c_int * 4)()
        self._res = ctypes.c_double()
        self._rptr = robot.ptr  # alive until close() releases it (Robot._release)
        self._info_addr = ctypes.addressof(self._info)
        self._pos = np.empty((self._nd, 3))
        self._rot = np.empty((self._nd, 3, 3))
        self._pos_addr = self._pos.ctypes.data
        self._rot_addr = self._rot.ctypes.data
        self._res_addr = ctypes.addressof(self._res)

    @property
    def _robot_ptr(self):
        """The C robot, alive while this model is open (checked first: a
        closed model may have released the last hold on it)."""
        if not self._ptr:
            raise LockplanError("Model is closed", "TDCR_EINVAL")
        return self._rptr

    def close(self):
        if getattr(self, "_work", None):
            lib.tdcr_compliance_work_destroy(self._work)
            self._work = None
        super().close()
        held, self._held = getattr(self, "_held", None), None
        if held is not None:
            held._release()

    def _msg(self):
        return _lib.text(lib.tdcr_ffi_data_errmsg(self.ptr))

    def reset(self):
        """Back to the straight, unloaded, unlocked start."""
        lib.tdcr_data_reset(self._robot_ptr, self.ptr)

    def solve_step(self, step, index=0):
        """Move from the current equilibrium to the equilibrium of a step: a
        Step, or step `index` of a StepArray or Sequence (no conversion:
        the fast path). Non-convergence is a result (converged False, NaN
        shape); bad input raises LockplanError, and so does a StepArray or
        Sequence made for another robot."""
        if isinstance(step, (StepArray, Sequence)) and step.robot is not self.robot:
            raise LockplanError("%s checked against another robot" % type(step).__name__,
                                "TDCR_EINVAL")
        if type(step) is StepArray:
            if not 0 <= index < step.n:
                raise IndexError("step index %d out of range 0..%d" % (index, step.n - 1))
            return self._solve_c(step.ptr + index * _STEP_SIZE)
        if isinstance(step, Sequence):
            if not 0 <= index < step.n_step:
                raise IndexError("step index %d out of range 0..%d" % (index, step.n_step - 1))
            return self._solve_c(lib.tdcr_ffi_step_at(step.c_steps()[0], index))
        tmp = StepArray._for_model(self.robot, self._robot_ptr, [step])
        return self._solve_c(tmp.ptr)

    def tendons(self):
        """The tendons at the last equilibrium: Tendons(tensions (N, with
        pretension), displacements (m: path-length change from the straight
        robot plus stretch), friction_directions (+1 loading, -1
        unloading), n_taut (taut tendons of a displacement-driven step, 0
        after a tension-driven one))."""
        n = self.robot.n_tendon
        t, dsp = np.zeros(n), np.zeros(n)
        f, na = (ctypes.c_int * n)(), ctypes.c_int()
        lib.tdcr_ffi_data_tendons(self._robot_ptr, self.ptr, _lib.dbl(t), _lib.dbl(dsp), f,
                                  ctypes.byref(na))
        return Tendons(t, dsp, list(f), na.value)

    def _solve_c(self, cstep):
        # C writes into the model's own buffers (addresses taken once:
        # ndarray.ctypes costs microseconds per call); the caller gets copies.
        # self.ptr raises for a closed model before C sees self._rptr.
        st = _solve_step(self._rptr, self.ptr, cstep, self._pos_addr, self._rot_addr,
                         self._info_addr, self._res_addr)
        if st and st != _lib.ENOCONV and st != _lib.ENUMERIC:
            _raise(st, self._msg())
        i = self._info
        return StepResult(i[0] == 1, self._pos.copy(), self._rot.copy(), self._res.value, i[1],
                          i[2], MODEL_KINDS[i[3]])

    def solve(self, steps):
        """Reset, then solve a list of Steps or a Sequence in order."""
        if isinstance(steps, Sequence):
            if steps.robot is not self.robot:
                raise LockplanError("sequence checked against another robot", "TDCR_EINVAL")
            cptr, n = steps.c_steps()
            keep = steps
        else:
            keep = StepArray._for_model(self.robot, self._robot_ptr, steps)
            cptr, n = keep.ptr, keep.n
        pos = np.empty((n, self._nd, 3))
        rot = np.empty((n, self._nd, 3, 3))
        conv = np.zeros(n, dtype=np.intc)
        res = np.zeros(n)
        its = np.zeros(n, dtype=np.intc)
        failed = ctypes.c_int()
        st = lib.tdcr_ffi_solve_sequence(self._robot_ptr, self.ptr, cptr, n, pos.ctypes.data,
                                         rot.ctypes.data, conv.ctypes.data, res.ctypes.data,
                                         its.ctypes.data, ctypes.addressof(failed))
        del keep
        if st not in (_lib.OK, _lib.ENOCONV, _lib.ENUMERIC):
            _raise(st, "step %d: %s" % (failed.value + 1, self._msg()))
        f = failed.value if failed.value >= 0 else None
        return Solution(conv.astype(bool), pos, rot, res, its.astype(int), f)

    def compliance(self):
        """Tip compliance matrix C (6x6, SI) at the current converged
        equilibrium (tdcr_compliance): wrench (f, m) -> (dx, rotation)."""
        if not self._work:
            self._work = lib.tdcr_compliance_work_create(self._robot_ptr)
            if not self._work:
                raise MemoryError("lockplan: tdcr_compliance_work_create failed")
        C = np.empty((6, 6))
        st = lib.tdcr_compliance(self._robot_ptr, self.ptr, self._work, _lib.dbl(C))
        if st:
            _raise(st, self._msg())
        return C


# ------------------------------------------------------------ counterparts

def counterpart(robot, steps):
    """The reversed-order counterpart (paper VI-B) of a forward sequence:
    (list of Steps, None), or (None, reason) when it has none."""
    if isinstance(steps, Sequence):
        cptr, n = steps.c_steps()
        keep = steps
    else:
        keep = StepArray(robot, steps)
        cptr, n = keep.ptr, keep.n
    out = StepArray.__new__(StepArray)
    _Handle.__init__(out, lib.tdcr_ffi_steps_create(n))
    out.n = n
    found = ctypes.c_int()
    reason = ctypes.create_string_buffer(256)
    st = lib.tdcr_ffi_counterpart(robot.ptr, cptr, n, out.ptr, ctypes.byref(found), reason, 256)
    if st:
        _raise(st, _lib.text(reason.value))
    del keep
    if not found.value:
        return None, _lib.text(reason.value)
    return _steps_from_c(out.ptr, n, robot.n_tendon), None


Evaluation = namedtuple("Evaluation", "forward reverse C_forward C_reverse cmi_forward "
                                      "cmi_reverse max_disk_diff reason")
Evaluation.__doc__ = (
    "A sequence against its reversed-order counterpart: both Solutions, the "
    "compliance and CMI at each final equilibrium, and the largest distance "
    "between the final disk centres (m). reverse and its fields are None, "
    "with reason set, when there is no counterpart or a run did not converge.")


def evaluate(robot, steps, model=None):
    """Solve a forward sequence and its counterpart and compare them, as
    `lockplan evaluate` does."""
    m = model or Model(robot)
    fwd = m.solve(steps)
    if not fwd.all_converged:
        return Evaluation(fwd, None, None, None, None, None, None, "forward run did not converge")
    Cf = m.compliance()
    rev_steps, reason = counterpart(robot, steps)
    if rev_steps is None:
        return Evaluation(fwd, None, Cf, None, cmi(Cf), None, None, reason)
    rev = m.solve(rev_steps)
    if not rev.all_converged:
        return Evaluation(fwd, rev, Cf, None, cmi(Cf), None, None,
                          "counterpart did not converge")
    Cr = m.compliance()
    diff = float(np.max(np.linalg.norm(fwd.positions[-1] - rev.positions[-1], axis=1)))
    return Evaluation(fwd, rev, Cf, Cr, cmi(Cf), cmi(Cr), diff, None)
