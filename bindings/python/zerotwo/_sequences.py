"""The stateless sequences of the library (the Gray-code loop): one C call
fills a whole buffer."""
from typing import Any, Optional

from . import _args
from ._capi import lib
from ._errors import ERR_TOO_LARGE

__all__ = ["van_der_corput", "sobol02", "sobol02_owen", "van_der_corput_u32", "sobol02_u32"]


def van_der_corput(n: int, scramble: int = 0, out: Optional[Any] = None) -> Any:
    """n scrambled Van der Corput values in Gray-code order.

    pbrt-v3's GrayCodeSample(CVanDerCorput, n, scramble), bit for bit:
    value i is scramble XOR the radical inverse of gray(i), converted as
    pbrt-v3 does.  Every aligned block of 2^m values is stratified.

    Args:
        n: how many values, 0 .. 2^32-1 (ERR_TOO_LARGE above).
        scramble: the 32-bit XOR scramble.
        out: a writable C-contiguous float32 buffer of n values to fill
            (numpy array, array.array('f')), or None for a new one.

    Returns:
        float32 numpy array of shape (n,) (array.array('f') without numpy),
        or `out`.
    """
    n = _args.u32(n, "n", "van_der_corput", ERR_TOO_LARGE)
    scramble = _args.u32(scramble, "scramble", "van_der_corput")
    buf, addr = _args.target(out, n, (n,), "van_der_corput")
    lib.zt_van_der_corput(n, scramble, addr)
    return buf


def sobol02(n: int, scramble_x: int = 0, scramble_y: int = 0, out: Optional[Any] = None) -> Any:
    """n points of the XOR-scrambled (0,2)-sequence in Gray-code order.

    pbrt-v3's GrayCodeSample(CSobol[0], CSobol[1], n, {sx, sy}), bit for
    bit.  Every aligned block of 2^m points is a (0,m,2)-net.  This is a
    random digit shift (XOR) of the sequence, not an Owen scramble: compare
    it with scipy.stats.qmc.Sobol(scramble=False), not with scrambled Sobol.

    Args:
        n: how many points, 0 .. 2^32-1.
        scramble_x, scramble_y: the 32-bit XOR scrambles of x and y.
        out: a float32 buffer of 2n values (shape (n, 2) or flat), or None.

    Returns:
        float32 array of shape (n, 2) (flat array.array('f') without numpy).
    """
    n = _args.u32(n, "n", "sobol02", ERR_TOO_LARGE)
    sx = _args.u32(scramble_x, "scramble_x", "sobol02")
    sy = _args.u32(scramble_y, "scramble_y", "sobol02")
    buf, addr = _args.target(out, 2 * n, (n, 2), "sobol02")
    lib.zt_sobol02(n, sx, sy, addr)
    return buf


def sobol02_owen(n: int, seed: int, out: Optional[Any] = None) -> Any:
    """n points of the Owen-scrambled (0,2)-sequence in natural order.

    Nested uniform (Owen) scrambling, hash-based, keyed by `seed`; every
    aligned block of 2^m points is a (0,m,2)-net on the float32 values
    themselves (PIXEL mode's truncating conversion).

    Args:
        n: how many points, 0 .. 2^32-1.
        seed: 64-bit seed (a negative int is taken as its two's complement).
        out: a float32 buffer of 2n values (shape (n, 2) or flat), or None.

    Returns:
        float32 array of shape (n, 2) (flat array.array('f') without numpy).
    """
    n = _args.u32(n, "n", "sobol02_owen", ERR_TOO_LARGE)
    seed = _args.seed64(seed, "sobol02_owen")
    buf, addr = _args.target(out, 2 * n, (n, 2), "sobol02_owen")
    lib.zt_sobol02_owen(n, seed, addr)
    return buf


def van_der_corput_u32(n: int, scramble: int = 0, out: Optional[Any] = None) -> Any:
    """The 32-bit fixed-point values behind van_der_corput.

    Returns:
        uint32 array of shape (n,) (array.array('I') without numpy).
    """
    n = _args.u32(n, "n", "van_der_corput_u32", ERR_TOO_LARGE)
    scramble = _args.u32(scramble, "scramble", "van_der_corput_u32")
    buf, addr = _args.target(out, n, (n,), "van_der_corput_u32", "I")
    lib.zt_van_der_corput_u32(n, scramble, addr)
    return buf


def sobol02_u32(n: int, scramble_x: int = 0, scramble_y: int = 0,
                out: Optional[Any] = None) -> Any:
    """The 32-bit fixed-point values behind sobol02.

    Returns:
        uint32 array of shape (n, 2) (flat array.array('I') without numpy).
    """
    n = _args.u32(n, "n", "sobol02_u32", ERR_TOO_LARGE)
    sx = _args.u32(scramble_x, "scramble_x", "sobol02_u32")
    sy = _args.u32(scramble_y, "scramble_y", "sobol02_u32")
    buf, addr = _args.target(out, 2 * n, (n, 2), "sobol02_u32", "I")
    lib.zt_sobol02_u32(n, sx, sy, addr)
    return buf
