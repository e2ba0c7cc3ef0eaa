"""The statuses of zerotwo.h and the exceptions that carry them.

ZeroTwoError(status, ...) builds the class that fits the status: an
InvalidArgumentError or a TooLargeError (both also ValueError, so that
`except ValueError` catches a bad argument as it does for the rest of
Python), or a plain ZeroTwoError for the other statuses.
"""
from typing import Callable, Dict, Optional, Tuple, Type

__all__ = ["OK", "ERR_INVALID_ARGUMENT", "ERR_OUT_OF_MEMORY", "ERR_TOO_LARGE",
           "ERR_BAD_STATE", "ERR_ARRAY_MISMATCH", "ERR_UNSUPPORTED", "STATUS_NAMES",
           "ZeroTwoError", "InvalidArgumentError", "TooLargeError"]

# Status codes, as numbered in zerotwo.h (never renumbered).
OK = 0
ERR_INVALID_ARGUMENT = 1
ERR_OUT_OF_MEMORY = 2
ERR_TOO_LARGE = 3
ERR_BAD_STATE = 4
ERR_ARRAY_MISMATCH = 5
ERR_UNSUPPORTED = 6

STATUS_NAMES: Dict[int, str] = {
    OK: "ZT_OK",
    ERR_INVALID_ARGUMENT: "ZT_ERR_INVALID_ARGUMENT",
    ERR_OUT_OF_MEMORY: "ZT_ERR_OUT_OF_MEMORY",
    ERR_TOO_LARGE: "ZT_ERR_TOO_LARGE",
    ERR_BAD_STATE: "ZT_ERR_BAD_STATE",
    ERR_ARRAY_MISMATCH: "ZT_ERR_ARRAY_MISMATCH",
    ERR_UNSUPPORTED: "ZT_ERR_UNSUPPORTED",
}

# Set by _capi once the library is loaded: the library's own sentence for
# a status (zt_status_string).  Before that (a failed load), the name.
status_text: Callable[[int], str] = lambda st: STATUS_NAMES.get(st, "status %d" % st)


class ZeroTwoError(Exception):
    """A zt_status other than ZT_OK, raised by every failing call.

    Attributes:
        status:   the zt_status number (zerotwo.ERR_*).
        message:  the library's own sentence for it (zt_status_string).
        function: the C function (or Python method) that failed, or None.
        detail:   extra words from the binding, or None.

    ZeroTwoError(status, function=None, detail=None) gives the subclass
    that fits the status: InvalidArgumentError for ERR_INVALID_ARGUMENT,
    TooLargeError for ERR_TOO_LARGE (both also ValueError), else a plain
    ZeroTwoError.
    """

    status: int
    function: Optional[str]
    detail: Optional[str]
    message: str

    def __new__(cls, status: int, function: Optional[str] = None,
                detail: Optional[str] = None) -> "ZeroTwoError":
        if cls is ZeroTwoError:
            cls = _BY_STATUS.get(int(status), ZeroTwoError)
        return super().__new__(cls)

    def __init__(self, status: int, function: Optional[str] = None,
                 detail: Optional[str] = None) -> None:
        self.status = int(status)
        self.function = function
        self.detail = detail
        self.message = status_text(self.status)
        text = "%s (%s)" % (self.message, self.name)
        if detail:
            text = "%s: %s" % (detail, text)
        if function:
            text = "%s: %s" % (function, text)
        super().__init__(text)

    def __reduce__(self) -> Tuple[type, Tuple[int, Optional[str], Optional[str]]]:
        """Picklable (multiprocessing): rebuilt from its parts."""
        return (type(self), (self.status, self.function, self.detail))

    @property
    def name(self) -> str:
        """The status's name in zerotwo.h, e.g. "ZT_ERR_TOO_LARGE"."""
        return STATUS_NAMES.get(self.status, "status %d" % self.status)


class InvalidArgumentError(ZeroTwoError, ValueError):
    """ERR_INVALID_ARGUMENT: NULL, a zero or negative count, an unknown
    option value.  Also a ValueError."""


class TooLargeError(ZeroTwoError, ValueError):
    """ERR_TOO_LARGE: a count beyond the documented limits, or whose
    storage would overflow.  Also a ValueError."""


_BY_STATUS: Dict[int, Type[ZeroTwoError]] = {
    ERR_INVALID_ARGUMENT: InvalidArgumentError,
    ERR_TOO_LARGE: TooLargeError,
}
