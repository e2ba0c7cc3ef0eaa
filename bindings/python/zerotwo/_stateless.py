"""Stateless per-pixel sampling over numpy arrays: sample_1d and sample_2d,
through zt_sample_1d_many / zt_sample_2d_many (libzerotwo 1.1).

The inputs broadcast together (numpy rules); the C call gets contiguous
blocks of a few thousand queries at a time, built from the small
broadcast forms of the inputs, so that a whole image needs neither a
Python loop per sample nor full-size copies of the index arrays.
"""
import ctypes
import threading
from typing import Any, Dict, Iterator, List, Tuple

from . import _args, _capi
from ._capi import lib
from ._errors import ERR_INVALID_ARGUMENT, ERR_TOO_LARGE, ZeroTwoError

__all__ = ["sample_1d", "sample_2d", "query"]

# Queries per C call: the blocks (20 bytes per query in, 8 out) stay in
# the L2 cache.
BLOCK = 1 << 15


def _ints(v: Any, name: str, where: str, lo: int, hi: int, dtype: Any,
          above: int = ERR_INVALID_ARGUMENT) -> Any:
    """v as an integer numpy array of `dtype`; values below lo raise
    INVALID_ARGUMENT, above hi `above`.  Checked before broadcasting, on
    the small arrays the caller gave."""
    np = _args.np
    a = np.asarray(v)
    if a.dtype == dtype:
        return a
    if a.dtype.kind not in "iu" and not (
            a.dtype == object and all(type(e) is int for e in a.flat)):  # beyond int64
        raise TypeError("%s: %s must hold integers, not %s" % (where, name, a.dtype))
    if a.size:
        mn, mx = a.min(), a.max()
        if mn < lo or mx > hi:
            bad = mn if mn < lo else mx
            raise ZeroTwoError(ERR_INVALID_ARGUMENT if mn < lo else above, where,
                               "%s %d does not fit in %s" % (name, int(bad), np.dtype(dtype).name))
    return a.astype(dtype)


def _blocks(shape: Tuple[int, ...], ops: List[Any], block: int) -> Iterator[Tuple[int, int, List[Any]]]:
    """The queries of the broadcast of `ops` over `shape`, in C order, as
    (offset, count, [one contiguous array per operand]) blocks of at most
    `block` queries (or one row of the last axis when that alone is longer).

    A block is a range of the flattened shape: fixed leading ("outer")
    axes, a run of rows of the split axis, all the trailing axes.  An
    operand broadcast along the outer and split axes has the same values
    in every block: it is made once.  The others are copied per block from
    their (small) broadcast form; nothing of the full size is made."""
    np = _args.np
    nd = len(shape)
    ops = [op.reshape((1,) * (nd - op.ndim) + op.shape) for op in ops]
    inner, s = 1, nd
    while s > 0 and inner * shape[s - 1] <= block:
        s -= 1
        inner *= shape[s]
    if s == 0:  # one block
        yield 0, inner, [np.ascontiguousarray(np.broadcast_to(op, shape)).reshape(-1)
                         for op in ops]
        return
    s -= 1  # the split axis; axes below it are outer
    rows = max(1, block // inner)
    bshape = (rows,) + tuple(shape[s + 1:])
    fixed = [all(op.shape[j] == 1 for j in range(s + 1)) for op in ops]
    bufs = [np.ascontiguousarray(np.broadcast_to(op[(0,) * (s + 1)], bshape)).reshape(-1)
            if f else np.empty(rows * inner, op.dtype) for op, f in zip(ops, fixed)]
    outer_shape = tuple(shape[:s])
    for outer in np.ndindex(*outer_shape):
        base = (int(np.ravel_multi_index(outer, outer_shape)) if s else 0) * shape[s]
        for r0 in range(0, shape[s], rows):
            r1 = min(r0 + rows, shape[s])
            n = (r1 - r0) * inner
            views = []
            for op, f, buf in zip(ops, fixed, bufs):
                if not f:
                    sel = tuple(o if op.shape[j] != 1 else 0 for j, o in enumerate(outer))
                    sel += (slice(r0, r1) if op.shape[s] != 1 else slice(0, 1),)
                    np.copyto(buf[:n].reshape((r1 - r0,) + bshape[1:]), op[sel])
                views.append(buf[:n])
            yield (base + r0) * inner, n, views


def query(handle: Any, kind: int, x: Any, y: Any, index: Any, dim: Any, where: str) -> Any:
    """The values of queries (x, y, index, dim), broadcast, on `handle`:
    float32 of the broadcast shape (kind 1) or that shape + (2,) (kind 2).
    The caller keeps the handle alive (and open) during the call."""
    _args.need_numpy(where)
    fn_name = "zt_sample_1d_many" if kind == 1 else "zt_sample_2d_many"
    _capi.require(fn_name, where)
    np = _args.np
    i32, i64 = np.dtype(np.int32), np.dtype(np.int64)
    ops = [_ints(x, "x", where, -(1 << 31), (1 << 31) - 1, i32),
           _ints(y, "y", where, -(1 << 31), (1 << 31) - 1, i32),
           # index: the library's statuses (negative: INVALID_ARGUMENT,
           # >= spp: TOO_LARGE), so beyond int64 is TOO_LARGE here.
           _ints(index, "index", where, -(1 << 63), (1 << 63) - 1, i64, ERR_TOO_LARGE),
           _ints(dim, "dim", where, -(1 << 31), (1 << 31) - 1, i32)]
    shape = tuple(np.broadcast_shapes(*(a.shape for a in ops)))
    out = np.empty(shape + ((2,) if kind == 2 else ()), np.float32)
    if out.size:
        fn = getattr(lib, fn_name)
        vp = ctypes.c_void_p
        base, item = out.ctypes.data, 4 * kind
        for offset, n, (bx, by, bi, bd) in _blocks(shape, ops, BLOCK):
            fn(handle, n, vp(bx.ctypes.data), vp(by.ctypes.data), vp(bi.ctypes.data),
               vp(bd.ctypes.data), vp(base + offset * item))
    return out[()] if out.ndim == 0 else out


# Module-level calls keep a few samplers, one per configuration.  A call
# holds its Sampler for the call's duration, so that dropping it from the
# cache (another thread, another configuration) never frees a handle in use.
_CACHE: Dict[Tuple[int, str, int, bool], Any] = {}
_CACHE_LOCK = threading.Lock()
_CACHE_SIZE = 16


def _sampler_for(seed: int, scramble: str, spp: int, blue_noise: bool, where: str) -> Any:
    from ._sampler import Sampler  # (import cycle: _sampler uses query)
    if scramble not in ("owen", "xor", "none"):
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where,
                           "scramble %r is not 'owen', 'xor' or 'none'" % (scramble,))
    key = (_args.seed64(seed, where), scramble, _args.integer(spp, "spp", where),
           bool(blue_noise))
    with _CACHE_LOCK:
        s = _CACHE.get(key)
    if s is not None:
        return s
    s = Sampler(spp=key[2], seed=key[0], scramble=scramble, exact_spp=True,
                blue_noise=key[3])
    with _CACHE_LOCK:
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE.setdefault(key, s)
        return _CACHE[key]


def sample_1d(x: Any, y: Any, index: Any, dim: Any, *, seed: int = 0,
              scramble: str = "owen", spp: int = 1 << 31, blue_noise: bool = False) -> Any:
    """PIXEL mode's 1D dimension `dim` of sample `index` of pixel (x, y).

    Stateless and vectorised: x, y, index and dim are integers or integer
    numpy arrays that broadcast together (numpy rules); one C call per
    few thousand queries (zt_sample_1d_many), no Python loop per sample.
    Each value equals, bit for bit, what a Sampler(spp=spp, seed=seed,
    scramble=scramble) gives after start_pixel(x, y),
    set_sample_number(index) and dim + 1 calls of get_1d.

    Args:
        x, y: pixel coordinates (int32; negative ones are valid).
        index: sample indices, 0 <= index < spp (ERR_TOO_LARGE above).
        dim: 1D dimension numbers, >= 0 (1D and 2D dimensions are
            counted separately, as in the Sampler).
        seed: the 64-bit seed.
        scramble: "owen" (default), "xor" or "none".
        spp: samples per pixel, a power of two <= 2^31 (the default: the
            largest, so any index below 2^31 is valid).
        blue_noise: ZT_FLAG_BLUE_NOISE: the pixels' sequences arranged so
            that the image's error is blue noise.  The values then depend
            on spp: pass the spp the image is rendered with.

    Returns:
        float32 array of the broadcast shape (a numpy float32 scalar when
        every input is a scalar), values in [0, 1).

    Raises:
        InvalidArgumentError: index < 0, dim < 0, a coordinate outside
            int32, spp not a power of two.
        TooLargeError: index >= spp, spp > 2^31.
        TypeError: non-integer inputs.
        ImportError: numpy is missing.
    """
    s = _sampler_for(seed, scramble, spp, blue_noise, "sample_1d")
    return query(s._handle, 1, x, y, index, dim, "sample_1d")


def sample_2d(x: Any, y: Any, index: Any, dim: Any, *, seed: int = 0,
              scramble: str = "owen", spp: int = 1 << 31, blue_noise: bool = False) -> Any:
    """PIXEL mode's 2D dimension `dim` of sample `index` of pixel (x, y).

    As sample_1d, for 2D dimensions (zt_sample_2d_many): equal, bit for
    bit, to the Sampler's get_2d after start_pixel(x, y),
    set_sample_number(index) and dim earlier get_2d calls.

    Returns:
        float32 array of the broadcast shape + (2,): [..., 0] is x and
        [..., 1] is y, in [0, 1).
    """
    s = _sampler_for(seed, scramble, spp, blue_noise, "sample_2d")
    return query(s._handle, 2, x, y, index, dim, "sample_2d")
