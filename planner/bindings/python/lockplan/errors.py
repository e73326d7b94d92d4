"""The exception every lockplan failure raises."""


class LockplanError(Exception):
    """A lockplan call failed. str(e) is the library's message (for input
    files "FILE:LINE:COL: PATH: message"); status is the tdcr_status name
    ("TDCR_EPARSE", "TDCR_EINVAL", ...) when the call returned one."""

    def __init__(self, message, status=None):
        super().__init__(message)
        self.message = message
        self.status = status
