"""The exceptions lockplan raises."""


class LockplanError(Exception):
    """A lockplan call failed. str(e) is the library's message (for input
    files "FILE:LINE:COL: PATH: message"); status is the tdcr_status name
    ("TDCR_EPARSE", "TDCR_EINVAL", ...) when the call returned one."""

    def __init__(self, message, status=None):
        super().__init__(message)
        self.message = message
        self.status = status


class ArgumentError(LockplanError, ValueError):
    """A Python argument the C API cannot take as it is: an integer outside
    C's int, text with a NUL, a time limit that is not a positive finite
    number, a seed outside 0..2^32-1, a complex or wrongly shaped array.
    Raised before anything reaches C (nothing is truncated, wrapped or cut).
    It is a LockplanError (status "TDCR_EINVAL") and a ValueError."""

    def __init__(self, message):
        super().__init__(message, "TDCR_EINVAL")
