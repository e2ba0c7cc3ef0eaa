"""Argument checks shared by the modules: Python ints into the C types
(out of range: the status the library gives for counts), and the buffers
that bulk calls fill."""
import array
import ctypes
import operator
from typing import Any, Sequence, Tuple

from . import _capi
from ._errors import ERR_INVALID_ARGUMENT, ERR_TOO_LARGE, ZeroTwoError

try:
    import numpy as np
except ImportError:  # everything but the numpy-only calls still works
    np = None  # type: ignore[assignment]

__all__ = ["np", "INT32", "INT64_MAX", "integer", "int32", "coord", "u32", "index64",
           "all_integers", "seed64", "new_buffer", "target", "need_numpy"]

INT32 = (-(1 << 31), (1 << 31) - 1)
INT64_MAX = (1 << 63) - 1
VOIDP_NULL = ctypes.c_void_p(None)


def integer(v: Any, name: str, where: str) -> int:
    """v as a Python int (anything with __index__), else TypeError."""
    try:
        return operator.index(v)
    except TypeError:
        raise TypeError("%s: %s must be an integer, not %s"
                        % (where, name, type(v).__name__)) from None


def int32(v: Any, name: str, where: str) -> int:
    """An int32_t count: out of range is TOO_LARGE above, INVALID_ARGUMENT
    below (the statuses the library gives for counts)."""
    i = integer(v, name, where)
    if i > INT32[1]:
        raise ZeroTwoError(ERR_TOO_LARGE, where, "%s %d does not fit in int32_t" % (name, i))
    if i < INT32[0]:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "%s %d does not fit in int32_t" % (name, i))
    return i


def coord(v: Any, name: str, where: str) -> int:
    """An int32_t coordinate: out of range is INVALID_ARGUMENT."""
    i = integer(v, name, where)
    if not INT32[0] <= i <= INT32[1]:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "%s %d does not fit in int32_t" % (name, i))
    return i


def u32(v: Any, name: str, where: str, too_large: int = ERR_INVALID_ARGUMENT) -> int:
    """A uint32_t: negative is INVALID_ARGUMENT, above 2^32-1 `too_large`."""
    i = integer(v, name, where)
    if i < 0:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "%s %d is negative" % (name, i))
    if i > 0xFFFFFFFF:
        raise ZeroTwoError(too_large, where, "%s %d does not fit in uint32_t" % (name, i))
    return i


def index64(v: Any, where: str) -> int:
    """A sample index: beyond int64 is beyond spp (the library then says
    TOO_LARGE), below it negative (INVALID_ARGUMENT); clamped so that
    ctypes does not wrap it."""
    return max(min(integer(v, "index", where), INT64_MAX), -1)


def all_integers(*values: Any) -> bool:
    """Whether every value is one integer (an int, a numpy integer, a 0-d
    integer array), not an array of them."""
    try:
        for v in values:
            operator.index(v)
    except TypeError:
        return False
    return True


def seed64(v: Any, where: str) -> int:
    """A 64-bit seed: 0 .. 2^64-1, or a negative int taken as its two's
    complement (pbrt-v3 passes an int: -1 is 0xFFFFFFFFFFFFFFFF)."""
    i = integer(v, "seed", where)
    if not -(1 << 63) <= i < (1 << 64):
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "seed %d does not fit in 64 bits" % i)
    return i & 0xFFFFFFFFFFFFFFFF


def new_buffer(count: int, shape: Tuple[int, ...], fmt: str = "f") -> Any:
    """A new buffer of `count` 4-byte items: numpy (shaped) or array.array
    (flat) without numpy."""
    if np is not None:
        return np.empty(shape, np.float32 if fmt == "f" else np.uint32)
    return array.array(fmt, bytes(4 * count))


def target(out: Any, count: int, shape: Tuple[int, ...], where: str,
           fmt: str = "f") -> Tuple[Any, ctypes.c_void_p]:
    """The buffer a bulk call fills and its address (a c_void_p): a new
    buffer, or `out` once checked (a writable C-contiguous buffer of
    `count` 4-byte values of kind `fmt`, shaped `shape` or flat)."""
    if out is None:
        buf = new_buffer(count, shape, fmt)
        if not count:
            return buf, VOIDP_NULL
        return buf, ctypes.c_void_p(ctypes.addressof(ctypes.c_char.from_buffer(buf)))
    shapes: Sequence[Tuple[int, ...]] = (shape, (count,))
    try:
        addr = _capi.buffer_address(out, count, shapes, fmt)
    except ZeroTwoError as e:
        raise ZeroTwoError(e.status, where, e.detail) from None
    return out, ctypes.c_void_p(addr)


def need_numpy(where: str) -> None:
    """ImportError unless numpy is there (for the numpy-only calls)."""
    if np is None:
        raise ImportError("zerotwo.%s needs numpy (pip install numpy)" % where)

