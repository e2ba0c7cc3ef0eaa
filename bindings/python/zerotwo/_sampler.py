"""Sampler: one zt_sampler handle, its calls, and its lifetime.

The handle is an OwnedSampler (zerotwo/_capi.py): zt_sampler_destroy runs
when the last reference to it goes.  Every call passes the handle to C,
and its arguments keep that reference until the call returns; close()
only drops the Sampler's own reference.  So a close() from another thread
during a call frees the handle when that call returns (not under it), and
the next call raises ERR_BAD_STATE.  This costs the calls nothing (a lock
around each call cost about 200 ns per call here, a quarter of a
get_1d).  The library's rule stays: one thread at a time per sampler;
distinct samplers share nothing.
"""
import ctypes
import warnings
from typing import Any, List, NoReturn, Optional, Tuple

from . import _args, _capi, _stateless
from ._capi import lib
from ._errors import ERR_BAD_STATE, ERR_INVALID_ARGUMENT, ERR_TOO_LARGE, ZeroTwoError

__all__ = ["Sampler", "ZeroTwoWarning", "MODES", "SCRAMBLES"]

MODES = {"pixel": 0, "pbrt3": 1}
SCRAMBLES = {None: -1, "default": -1, "owen": 0, "xor": 1, "none": 2}
_SCRAMBLE_NAMES = {0: "owen", 1: "xor", 2: "none"}
FLAG_EXACT_SPP, FLAG_NO_SHUFFLE, FLAG_FALLBACK_X_FIRST, FLAG_BLUE_NOISE = 1, 2, 4, 8


class ZeroTwoWarning(UserWarning):
    """A warning from the library's log callback (e.g. spp rounded up)."""


def make_options(spp: int, mode: str, scramble: Optional[str], seed: int,
                 sampled_dimensions: int, flags: int, where: str) -> _capi.ZtOptions:
    """A checked zt_options (log not set)."""
    o = _capi.ZtOptions()
    lib.zt_options_init(ctypes.byref(o))
    if mode not in MODES:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where,
                           "mode %r is not one of %s" % (mode, ", ".join(MODES)))
    if scramble not in SCRAMBLES:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where,
                           "scramble %r is not None, 'owen', 'xor' or 'none'" % (scramble,))
    spp = _args.integer(spp, "spp", where)
    if not -(1 << 63) <= spp <= _args.INT64_MAX:
        raise ZeroTwoError(ERR_TOO_LARGE if spp > 0 else ERR_INVALID_ARGUMENT,
                           where, "spp %d does not fit in int64_t" % spp)
    o.mode = MODES[mode]
    o.scramble = SCRAMBLES[scramble]
    o.samples_per_pixel = spp
    o.seed = _args.seed64(seed, where)
    o.sampled_dimensions = _args.int32(sampled_dimensions, "sampled_dimensions", where)
    o.flags = flags
    return o


class Sampler:
    """A zt_sampler: (0,2)-sequence samples, pixel by pixel.

    Sampler(spp=16, mode="pixel", scramble=None, seed=0,
            sampled_dimensions=4, exact_spp=False, no_shuffle=False,
            fallback_x_first=False, blue_noise=False)

    Args:
        spp: samples per pixel; not a power of two: rounded up with a
            ZeroTwoWarning (refused with ERR_INVALID_ARGUMENT when
            exact_spp).  PIXEL mode: at most 2^31.
        mode: "pixel" (default: deterministic per pixel, random access,
            unlimited dimensions) or "pbrt3" (pbrt-v3's
            ZeroTwoSequenceSampler, bit for bit).
        scramble: None (the mode's default: "owen" in pixel mode, "xor"
            in pbrt3), "owen", "xor" or "none".
        seed: PIXEL mode's 64-bit seed (a negative int as its two's
            complement); must be 0 in pbrt3 mode.
        sampled_dimensions: pbrt3 mode: pbrt's nSampledDimensions.
        exact_spp: refuse a spp that is not a power of two.
        no_shuffle: no decorrelation between dimensions (shows the
            artifact; for figures and tests only).
        fallback_x_first: pbrt3 mode: the RNG fallback's 2D draw order of
            pbrt-v3 built with clang.
        blue_noise: PIXEL mode (ZT_FLAG_BLUE_NOISE): neighbouring pixels'
            sequences arranged so that the image's error is blue noise
            (little energy at low spatial frequencies); every per-pixel
            guarantee stays, and the values then depend on spp.  pbrt3
            mode: ERR_UNSUPPORTED.

    Calls follow pbrt-v3's PixelSampler: request arrays, then per pixel
    start_pixel, per sample get_1d / get_2d / get_*_array, then
    start_next_sample.  1D and 2D dimensions are counted separately.

    Use it as a context manager, or call close() (idempotent); any call on
    a closed Sampler raises ZeroTwoError(ERR_BAD_STATE), also when close()
    came from another thread during the call.  A Sampler cannot be copied
    or pickled (copy.copy, copy.deepcopy and pickle raise TypeError): it
    owns a C handle; clone(seed) makes an independent one.
    """

    _handle: Optional[Any] = None  # so that __del__ works after a failed __init__

    def __init__(self, spp: int = 16, mode: str = "pixel", scramble: Optional[str] = None,
                 seed: int = 0, sampled_dimensions: int = 4, exact_spp: bool = False,
                 no_shuffle: bool = False, fallback_x_first: bool = False,
                 blue_noise: bool = False) -> None:
        flags = ((FLAG_EXACT_SPP if exact_spp else 0)
                 | (FLAG_NO_SHUFFLE if no_shuffle else 0)
                 | (FLAG_FALLBACK_X_FIRST if fallback_x_first else 0)
                 | (FLAG_BLUE_NOISE if blue_noise else 0))
        o = make_options(spp, mode, scramble, seed, sampled_dimensions, flags, "Sampler")
        messages: List[str] = []

        def log(user: Any, message: bytes) -> None:
            messages.append(message.decode("utf-8", "replace"))

        # The sampler keeps the options (log included): the callback must
        # live as long as the handle and its clones.
        o.log = _capi.LOG_FN(log)
        h = _capi.OwnedSampler()
        lib.zt_sampler_create(ctypes.byref(o), ctypes.byref(h))
        self._adopt(h, o.log, mode,
                    _SCRAMBLE_NAMES.get(o.scramble, "owen" if mode == "pixel" else "xor"),
                    o.seed, flags)
        for m in messages:
            warnings.warn(m, ZeroTwoWarning, stacklevel=2)

    def _adopt(self, handle: Any, log: Any, mode: str, scramble: str, seed: int,
               flags: int) -> None:
        self._log = log
        self._mode = mode
        self._scramble = scramble
        self._seed = seed
        self._flags = flags
        self._spp = lib.zt_samples_per_pixel(handle)
        self._handle = handle

    def _closed(self, where: str) -> NoReturn:
        raise ZeroTwoError(ERR_BAD_STATE, "Sampler." + where, "the sampler is closed")

    # ---------------------------------------------------------- lifetime

    def close(self) -> None:
        """Free the C sampler.  Idempotent.  Later calls raise
        ZeroTwoError(ERR_BAD_STATE).  A call in progress on this Sampler
        in another thread finishes normally, and the handle is freed when
        it returns."""
        self._handle = None  # the OwnedSampler's last reference, but a call's

    def __enter__(self) -> "Sampler":
        if self._handle is None:
            self._closed("__enter__")
        return self

    def __exit__(self, *exc: Any) -> None:
        """close()."""
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown: nothing sensible to do
            pass

    def _no_copy(self, what: str) -> NoReturn:
        raise TypeError("zerotwo.Sampler cannot be %s: it owns a C handle (two owners "
                        "would free it twice); use Sampler.clone(seed) for an independent "
                        "sampler with the same options" % what)

    def __copy__(self) -> NoReturn:
        """Refused (TypeError): use clone(seed)."""
        self._no_copy("copied")

    def __deepcopy__(self, memo: Any) -> NoReturn:
        """Refused (TypeError): use clone(seed)."""
        self._no_copy("copied")

    def __reduce_ex__(self, protocol: Any) -> NoReturn:
        """Refused (TypeError): a Sampler cannot be pickled."""
        self._no_copy("pickled")

    def __reduce__(self) -> NoReturn:
        """Refused (TypeError): a Sampler cannot be pickled."""
        self._no_copy("pickled")

    @property
    def closed(self) -> bool:
        """True once close() has run."""
        return self._handle is None

    def __repr__(self) -> str:
        return "<zerotwo.Sampler mode=%s scramble=%s spp=%d seed=%d%s>" % (
            self._mode, self._scramble, self._spp, self._seed,
            " closed" if self._handle is None else "")

    # ----------------------------------------------------------- options

    @property
    def samples_per_pixel(self) -> int:
        """Samples per pixel, after rounding up to a power of two."""
        h = self._handle or self._closed("samples_per_pixel")
        return int(lib.zt_samples_per_pixel(h))

    @property
    def mode(self) -> str:
        """The mode: "pixel" (ZT_MODE_PIXEL) or "pbrt3" (ZT_MODE_PBRT3)."""
        return self._mode

    @property
    def scramble(self) -> str:
        """The scramble in use: "owen", "xor" or "none" (the mode's
        default resolved)."""
        return self._scramble

    @property
    def blue_noise(self) -> bool:
        """Whether ZT_FLAG_BLUE_NOISE is set (blue_noise=True)."""
        return bool(self._flags & FLAG_BLUE_NOISE)

    @property
    def seed(self) -> int:
        """The 64-bit seed (PIXEL mode; 0 in pbrt3 mode)."""
        return self._seed

    def clone(self, seed: int) -> "Sampler":
        """A new, independent Sampler: the same options and state, a new
        seed.  pbrt3 mode: pbrt-v3's Clone(int seed) (the seed taken as
        int32 and sign-extended; the RNG stream restarts).  PIXEL mode: the
        same options with `seed` as the seed (a renderer wanting images
        independent of its tiling clones every tile with the same seed)."""
        seed = _args.seed64(seed, "Sampler.clone")
        h = _capi.OwnedSampler()
        lib.zt_sampler_clone(self._handle or self._closed("clone"), seed, ctypes.byref(h))
        c = Sampler.__new__(Sampler)
        c._adopt(h, self._log, self._mode, self._scramble,
                 seed if self._mode == "pixel" else 0, self._flags)
        return c

    def round_count(self, n: int) -> int:
        """The smallest power of two >= n (0 for 0): the array size to
        request.  ERR_INVALID_ARGUMENT for n < 0, ERR_TOO_LARGE for
        n > 2^30."""
        n = _args.int32(n, "n", "Sampler.round_count")
        return int(lib.zt_round_count(self._handle or self._closed("round_count"), n))

    # ---------------------------------------- arrays (before start_pixel)

    def request_1d_array(self, n: int) -> None:
        """Ask for an array of n 1D values per sample (n a power of two:
        round_count first), before the first start_pixel; handed out by
        get_1d_array in request order.  The n values of one sample are
        stratified, and so is their union over the pixel."""
        n = _args.int32(n, "n", "Sampler.request_1d_array")
        lib.zt_request_1d_array(self._handle or self._closed("request_1d_array"), n)

    def request_2d_array(self, n: int) -> None:
        """Ask for an array of n 2D points per sample (n a power of two),
        before the first start_pixel; handed out by get_2d_array.  Each
        sample's n points are a net, and their union over the pixel is a
        (0,2)-sequence prefix of spp * n points."""
        n = _args.int32(n, "n", "Sampler.request_2d_array")
        lib.zt_request_2d_array(self._handle or self._closed("request_2d_array"), n)

    # ------------------------------------------- per pixel, per sample

    def start_pixel(self, x: int, y: int) -> None:
        """Move to pixel (x, y) (negative coordinates are valid), at its
        sample 0."""
        x = _args.coord(x, "x", "Sampler.start_pixel")
        y = _args.coord(y, "y", "Sampler.start_pixel")
        lib.zt_start_pixel(self._handle or self._closed("start_pixel"), x, y)

    def start_next_sample(self) -> bool:
        """Move to the next sample of the pixel, dimension counters back
        to 0; True while samples remain (False after the last one)."""
        return bool(lib.zt_start_next_sample(self._handle or self._closed("start_next_sample")))

    def set_sample_number(self, i: int) -> bool:
        """Jump to sample i of the current pixel (O(1) in PIXEL mode),
        dimension counters back to 0; True if i < spp."""
        i = _args.integer(i, "i", "Sampler.set_sample_number")
        # Beyond int64 is beyond spp (the C answer: 0); below it, negative
        # (INVALID_ARGUMENT): clamp rather than let ctypes wrap it.
        i = max(min(i, _args.INT64_MAX), -1)
        return bool(lib.zt_set_sample_number(
            self._handle or self._closed("set_sample_number"), i))

    @property
    def sample_number(self) -> int:
        """The current sample index of the current pixel; -1 before the
        first start_pixel.  (Needs libzerotwo 1.1.)"""
        _capi.require("zt_sample_number", "Sampler.sample_number")
        return int(lib.zt_sample_number(self._handle or self._closed("sample_number")))

    def get_1d(self) -> float:
        """The next 1D dimension of the current sample, in [0, 1)."""
        return float(lib.zt_get_1d(self._handle or self._closed("get_1d")))

    def get_2d(self) -> Tuple[float, float]:
        """The next 2D dimension of the current sample: (x, y) in [0, 1)^2."""
        p = lib.zt_get_2d(self._handle or self._closed("get_2d"))
        return (p.x, p.y)

    def get_1d_array(self, n: int, out: Optional[Any] = None) -> Any:
        """The next requested 1D array of the current sample, of size n
        (ERR_ARRAY_MISMATCH for another size or none left): float32 (n,),
        copied out (or into `out`)."""
        n = _args.int32(n, "n", "Sampler.get_1d_array")
        if out is not None:  # checked first: a bad `out` consumes nothing
            buf, addr = _args.target(out, n, (n,), "Sampler.get_1d_array")
        # h, held until the copy is made: the array lives in the handle,
        # which a close() in another thread must not free before that.
        h = self._handle or self._closed("get_1d_array")
        ptr = lib.zt_get_1d_array(h, n)
        if out is None:  # after the call: a bad n allocates nothing
            buf, addr = _args.target(None, n, (n,), "Sampler.get_1d_array")
        if n:  # copied before another call can move the sampler on
            ctypes.memmove(addr, ptr, 4 * n)
        del h
        return buf

    def get_2d_array(self, n: int, out: Optional[Any] = None) -> Any:
        """The next requested 2D array of the current sample, of size n:
        float32 (n, 2), copied out (or into `out`)."""
        n = _args.int32(n, "n", "Sampler.get_2d_array")
        if out is not None:  # checked first: a bad `out` consumes nothing
            buf, addr = _args.target(out, 2 * n, (n, 2), "Sampler.get_2d_array")
        # h, held until the copy is made: the array lives in the handle,
        # which a close() in another thread must not free before that.
        h = self._handle or self._closed("get_2d_array")
        ptr = lib.zt_get_2d_array(h, n)
        if out is None:  # after the call: a bad n allocates nothing
            buf, addr = _args.target(None, 2 * n, (n, 2), "Sampler.get_2d_array")
        if n:
            ctypes.memmove(addr, ptr, 8 * n)
        del h
        return buf

    # -------------------------------------------------------------- bulk

    def pixel_1d(self, dim: int, out: Optional[Any] = None) -> Any:
        """1D dimension `dim` of every sample of the current pixel, one C
        call: float32 (spp,).  The sample cursor does not move.  pbrt3
        mode: only dim < sampled_dimensions."""
        dim = _args.int32(dim, "dim", "Sampler.pixel_1d")
        buf, addr = _args.target(out, self._spp, (self._spp,), "Sampler.pixel_1d")
        lib.zt_pixel_1d(self._handle or self._closed("pixel_1d"), dim, addr)
        return buf

    def pixel_2d(self, dim: int, out: Optional[Any] = None) -> Any:
        """2D dimension `dim` of every sample of the current pixel, one C
        call: float32 (spp, 2)."""
        dim = _args.int32(dim, "dim", "Sampler.pixel_2d")
        buf, addr = _args.target(out, 2 * self._spp, (self._spp, 2), "Sampler.pixel_2d")
        lib.zt_pixel_2d(self._handle or self._closed("pixel_2d"), dim, addr)
        return buf

    def sample_1d(self, x: Any, y: Any, index: Any, dim: Any) -> Any:
        """Stateless: the value of 1D dimension `dim` of sample `index` of
        pixel (x, y) in this sampler's configuration (PIXEL mode), equal,
        bit for bit, to what start_pixel(x, y), set_sample_number(index)
        and dim + 1 calls of get_1d give; the sampler does not move.

        Integers in: a float out (zt_sample_1d; no numpy needed).  Arrays
        (numpy, broadcast together) in: a float32 array of their broadcast
        shape out (zt_sample_1d_many, a few thousand queries per C call).

        Errors: InvalidArgumentError (index < 0, dim < 0), TooLargeError
        (index >= spp), ZeroTwoError ERR_UNSUPPORTED (pbrt3 mode)."""
        where = "Sampler.sample_1d"
        if _args.all_integers(x, y, index, dim):
            args = (_args.coord(x, "x", where), _args.coord(y, "y", where),
                    _args.index64(index, where), _args.int32(dim, "dim", where))
            v = ctypes.c_float()
            _capi.require("zt_sample_1d", where)
            lib.zt_sample_1d(self._handle or self._closed("sample_1d"), *args,
                             ctypes.byref(v))
            return v.value
        return _stateless.query(self._handle or self._closed("sample_1d"), 1,
                                x, y, index, dim, where)

    def sample_2d(self, x: Any, y: Any, index: Any, dim: Any) -> Any:
        """Stateless: the point of 2D dimension `dim` of sample `index` of
        pixel (x, y), as sample_1d: integers in, an (x, y) tuple out
        (zt_sample_2d); arrays in, float32 of the broadcast shape + (2,)
        out (zt_sample_2d_many)."""
        where = "Sampler.sample_2d"
        if _args.all_integers(x, y, index, dim):
            args = (_args.coord(x, "x", where), _args.coord(y, "y", where),
                    _args.index64(index, where), _args.int32(dim, "dim", where))
            v = _capi.ZtFloat2()
            _capi.require("zt_sample_2d", where)
            lib.zt_sample_2d(self._handle or self._closed("sample_2d"), *args,
                             ctypes.byref(v))
            return (v.x, v.y)
        return _stateless.query(self._handle or self._closed("sample_2d"), 2,
                                x, y, index, dim, where)
