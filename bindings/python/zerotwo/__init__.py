"""zerotwo: (0,2)-sequence samples for renderers, pixel by pixel.

Thin ctypes bindings for libzerotwo (no compiled extension).  The C
declarations are in zerotwo/_capi.py; this module gives them a Python
shape:

    import zerotwo
    with zerotwo.Sampler(spp=64) as s:
        s.start_pixel(3, 5)
        lens = s.pixel_2d(1)          # (64, 2) float32: 2D dimension 1
        while True:
            u = s.get_1d(); film = s.get_2d()
            if not s.start_next_sample():
                break
    pts = zerotwo.sobol02_owen(1 << 20, seed=7)   # (2**20, 2) float32

Every failing status raises ZeroTwoError (.status, .message).  Bulk calls
return numpy float32 arrays ((n,) or (n, 2)) filled in place by the C
call, or write into `out=`; without numpy they return array.array('f')
(flattened: x0 y0 x1 y1 ... for 2D).  The library is found through
$ZEROTWO_LIBRARY (a file or a directory), then the build trees
build-make/ and build/ of the source tree this package sits in, then the
system (ctypes.util.find_library, the dynamic loader).
"""
import array as _array
import ctypes as _ct
import operator as _operator
import warnings as _warnings

from . import _capi
from ._capi import (ZeroTwoError, OK, ERR_INVALID_ARGUMENT, ERR_OUT_OF_MEMORY,
                    ERR_TOO_LARGE, ERR_BAD_STATE, ERR_ARRAY_MISMATCH,
                    ERR_UNSUPPORTED, library_path)

try:
    import numpy as _np
except ImportError:  # everything still works; bulk calls give array.array
    _np = None

__version__ = "1.1.0"
HAVE_NUMPY = _np is not None

__all__ = [
    "Sampler", "ZeroTwoError", "ZeroTwoWarning", "version", "version_number",
    "status_string", "van_der_corput", "sobol02", "sobol02_owen",
    "van_der_corput_u32", "sobol02_u32", "HAVE_NUMPY", "library_path",
    "OK", "ERR_INVALID_ARGUMENT", "ERR_OUT_OF_MEMORY", "ERR_TOO_LARGE",
    "ERR_BAD_STATE", "ERR_ARRAY_MISMATCH", "ERR_UNSUPPORTED",
]

_lib = _capi.lib
_INT32 = (-(1 << 31), (1 << 31) - 1)
_INT64_MAX = (1 << 63) - 1
_MODES = {"pixel": 0, "pbrt3": 1}
_SCRAMBLES = {None: -1, "default": -1, "owen": 0, "xor": 1, "none": 2}
_SCRAMBLE_NAMES = {0: "owen", 1: "xor", 2: "none"}
_FLAG_EXACT_SPP, _FLAG_NO_SHUFFLE, _FLAG_FALLBACK_X_FIRST = 1, 2, 4


class ZeroTwoWarning(UserWarning):
    """A warning from the library's log callback (e.g. spp rounded up)."""


# ---------------------------------------------------------------- helpers

def _int(v, name, where):
    try:
        return _operator.index(v)
    except TypeError:
        raise TypeError("%s: %s must be an integer, not %s"
                        % (where, name, type(v).__name__)) from None


def _int32(v, name, where):
    """An int32_t argument: out of range is TOO_LARGE above,
    INVALID_ARGUMENT below (the statuses the library gives for counts)."""
    v = _int(v, name, where)
    if v > _INT32[1]:
        raise ZeroTwoError(ERR_TOO_LARGE, where, "%s %d does not fit in int32_t" % (name, v))
    if v < _INT32[0]:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "%s %d does not fit in int32_t" % (name, v))
    return v


def _coord(v, name, where):
    v = _int(v, name, where)
    if not _INT32[0] <= v <= _INT32[1]:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "%s %d does not fit in int32_t" % (name, v))
    return v


def _u32(v, name, where, too_large=ERR_INVALID_ARGUMENT):
    v = _int(v, name, where)
    if v < 0:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "%s %d is negative" % (name, v))
    if v > 0xFFFFFFFF:
        raise ZeroTwoError(too_large, where, "%s %d does not fit in uint32_t" % (name, v))
    return v


def _index64(v, where):
    """A sample index: beyond int64 is beyond spp (TOO_LARGE), below it
    negative (INVALID_ARGUMENT); clamped so that ctypes does not wrap."""
    return max(min(_int(v, "index", where), _INT64_MAX), -1)


def _seed(v, where):
    """A 64-bit seed: 0 .. 2^64-1, or a negative int taken as its two's
    complement (pbrt-v3 passes an int: -1 is 0xFFFFFFFFFFFFFFFF)."""
    v = _int(v, "seed", where)
    if not -(1 << 63) <= v < (1 << 64):
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, where, "seed %d does not fit in 64 bits" % v)
    return v & 0xFFFFFFFFFFFFFFFF


def _new(count, shape, fmt="f"):
    if _np is not None:
        return _np.empty(shape, _np.float32 if fmt == "f" else _np.uint32)
    return _array.array(fmt, bytes(4 * count))


_VOIDP_NULL = _ct.c_void_p(None)


def _target(out, count, shape, where, fmt="f"):
    """The buffer a bulk call fills and its address (a c_void_p): a new
    buffer, or `out` once checked (a writable C-contiguous buffer of
    `count` 4-byte values of kind `fmt`, shaped `shape` or flat)."""
    if out is None:
        buf = _new(count, shape, fmt)
        if not count:
            return buf, _VOIDP_NULL
        return buf, _ct.c_void_p(_ct.addressof(_ct.c_char.from_buffer(buf)))
    try:
        addr = _capi.buffer_address(out, count, (shape, (count,)), fmt)
    except ZeroTwoError as e:
        raise ZeroTwoError(e.status, where, e.detail) from None
    return out, _ct.c_void_p(addr)


def version():
    """The loaded library's version string, e.g. "1.0.0"."""
    return _lib.zt_version_string().decode("ascii")


def version_number():
    """The loaded library's major*10000 + minor*100 + patch."""
    return _lib.zt_version()


def status_string(status):
    """The library's sentence for a zt_status (any int32)."""
    return _capi.status_string(_coord(status, "status", "status_string"))


# ---------------------------------------------------- stateless sequences

def van_der_corput(n, scramble=0, out=None):
    """n scrambled Van der Corput values in Gray-code order (pbrt-v3's
    GrayCodeSample, bit for bit): float32 array of shape (n,)."""
    n = _u32(n, "n", "van_der_corput", ERR_TOO_LARGE)
    scramble = _u32(scramble, "scramble", "van_der_corput")
    buf, addr = _target(out, n, (n,), "van_der_corput")
    _lib.zt_van_der_corput(n, scramble, addr)
    return buf


def sobol02(n, scramble_x=0, scramble_y=0, out=None):
    """n points of the XOR-scrambled (0,2)-sequence in Gray-code order
    (pbrt-v3's GrayCodeSample(CSobol[0], CSobol[1], ...)): shape (n, 2)."""
    n = _u32(n, "n", "sobol02", ERR_TOO_LARGE)
    sx = _u32(scramble_x, "scramble_x", "sobol02")
    sy = _u32(scramble_y, "scramble_y", "sobol02")
    buf, addr = _target(out, 2 * n, (n, 2), "sobol02")
    _lib.zt_sobol02(n, sx, sy, addr)
    return buf


def sobol02_owen(n, seed, out=None):
    """n points of the Owen-scrambled (0,2)-sequence in natural order
    (every aligned power-of-two block a net on the floats): shape (n, 2)."""
    n = _u32(n, "n", "sobol02_owen", ERR_TOO_LARGE)
    seed = _seed(seed, "sobol02_owen")
    buf, addr = _target(out, 2 * n, (n, 2), "sobol02_owen")
    _lib.zt_sobol02_owen(n, seed, addr)
    return buf


def van_der_corput_u32(n, scramble=0, out=None):
    """The 32-bit fixed-point values behind van_der_corput: uint32 (n,)."""
    n = _u32(n, "n", "van_der_corput_u32", ERR_TOO_LARGE)
    scramble = _u32(scramble, "scramble", "van_der_corput_u32")
    buf, addr = _target(out, n, (n,), "van_der_corput_u32", "I")
    _lib.zt_van_der_corput_u32(n, scramble, addr)
    return buf


def sobol02_u32(n, scramble_x=0, scramble_y=0, out=None):
    """The 32-bit fixed-point values behind sobol02: uint32 (n, 2)."""
    n = _u32(n, "n", "sobol02_u32", ERR_TOO_LARGE)
    sx = _u32(scramble_x, "scramble_x", "sobol02_u32")
    sy = _u32(scramble_y, "scramble_y", "sobol02_u32")
    buf, addr = _target(out, 2 * n, (n, 2), "sobol02_u32", "I")
    _lib.zt_sobol02_u32(n, sx, sy, addr)
    return buf


# ---------------------------------------------------------------- sampler

class Sampler:
    """A zt_sampler.  One thread at a time per Sampler; distinct Samplers
    share nothing.  Use it as a context manager or call close() (which is
    idempotent); a closed Sampler raises ZeroTwoError(ERR_BAD_STATE).

    Sampler(spp=16, mode="pixel", scramble=None, seed=0,
            sampled_dimensions=4, exact_spp=False, no_shuffle=False,
            fallback_x_first=False)

    mode "pixel" (default) or "pbrt3"; scramble None (the mode's default:
    "owen" in pixel mode, "xor" in pbrt3), "owen", "xor" or "none"; seed
    (pixel mode only; 64 bits, negative ints as two's complement);
    sampled_dimensions (pbrt3: pbrt's nSampledDimensions).  A spp that is
    not a power of two is rounded up with a ZeroTwoWarning (refused with
    ERR_INVALID_ARGUMENT when exact_spp).
    """

    _handle = None  # so that __del__ works after a failed __init__

    def __init__(self, spp=16, mode="pixel", scramble=None, seed=0,
                 sampled_dimensions=4, exact_spp=False, no_shuffle=False,
                 fallback_x_first=False):
        where = "Sampler"
        o = _capi.ZtOptions()
        _lib.zt_options_init(_ct.byref(o))
        if mode not in _MODES:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, where,
                               "mode %r is not one of %s" % (mode, ", ".join(_MODES)))
        if scramble not in _SCRAMBLES:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, where,
                               "scramble %r is not None, 'owen', 'xor' or 'none'" % (scramble,))
        spp = _int(spp, "spp", where)
        if not -(1 << 63) <= spp <= _INT64_MAX:
            raise ZeroTwoError(ERR_TOO_LARGE if spp > 0 else ERR_INVALID_ARGUMENT,
                               where, "spp %d does not fit in int64_t" % spp)
        o.mode = _MODES[mode]
        o.scramble = _SCRAMBLES[scramble]
        o.samples_per_pixel = spp
        o.seed = _seed(seed, where)
        o.sampled_dimensions = _int32(sampled_dimensions, "sampled_dimensions", where)
        o.flags = ((_FLAG_EXACT_SPP if exact_spp else 0)
                   | (_FLAG_NO_SHUFFLE if no_shuffle else 0)
                   | (_FLAG_FALLBACK_X_FIRST if fallback_x_first else 0))
        messages = []

        def log(user, message):
            messages.append(message.decode("utf-8", "replace"))

        # The sampler keeps the options (log included): the callback must
        # live as long as the handle and its clones.
        o.log = _capi.LOG_FN(log)
        h = _capi.ZtSamplerP()
        _lib.zt_sampler_create(_ct.byref(o), _ct.byref(h))
        self._adopt(h, o.log, mode,
                    _SCRAMBLE_NAMES.get(o.scramble, "owen" if mode == "pixel" else "xor"),
                    o.seed)
        for m in messages:
            _warnings.warn(m, ZeroTwoWarning, stacklevel=2)

    def _adopt(self, handle, log, mode, scramble, seed):
        self._log = log
        self._mode = mode
        self._scramble = scramble
        self._seed = seed
        self._destroy = _lib.zt_sampler_destroy  # reachable at shutdown
        self._spp = _lib.zt_samples_per_pixel(handle)
        self._handle = handle

    def _h(self, where):
        h = self._handle
        if h is None:
            raise ZeroTwoError(ERR_BAD_STATE, "Sampler." + where, "the sampler is closed")
        return h

    # lifetime
    def close(self):
        """Free the C sampler.  Idempotent."""
        h, self._handle = self._handle, None
        if h is not None:
            self._destroy(h)

    def __enter__(self):
        self._h("__enter__")
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: nothing sensible to do
            pass

    @property
    def closed(self):
        return self._handle is None

    def __repr__(self):
        return "<zerotwo.Sampler mode=%s scramble=%s spp=%d seed=%d%s>" % (
            self._mode, self._scramble, self._spp, self._seed,
            " closed" if self._handle is None else "")

    # options
    @property
    def samples_per_pixel(self):
        """Samples per pixel after rounding up to a power of two."""
        return _lib.zt_samples_per_pixel(self._h("samples_per_pixel"))

    @property
    def mode(self):
        return self._mode

    @property
    def scramble(self):
        return self._scramble

    def clone(self, seed):
        """A deep copy with a new seed (pbrt3: pbrt-v3's Clone(int seed):
        the seed taken as int32 and sign-extended)."""
        seed = _seed(seed, "Sampler.clone")
        h = _capi.ZtSamplerP()
        _lib.zt_sampler_clone(self._h("clone"), seed, _ct.byref(h))
        c = Sampler.__new__(Sampler)
        c._adopt(h, self._log, self._mode, self._scramble,
                 seed if self._mode == "pixel" else 0)
        return c

    def round_count(self, n):
        """The smallest power of two >= n (0 for 0); ERR_INVALID_ARGUMENT
        for n < 0, ERR_TOO_LARGE for n > 2^30."""
        return _lib.zt_round_count(self._h("round_count"),
                                   _int32(n, "n", "Sampler.round_count"))

    # arrays (before the first start_pixel)
    def request_1d_array(self, n):
        _lib.zt_request_1d_array(self._h("request_1d_array"),
                                 _int32(n, "n", "Sampler.request_1d_array"))

    def request_2d_array(self, n):
        _lib.zt_request_2d_array(self._h("request_2d_array"),
                                 _int32(n, "n", "Sampler.request_2d_array"))

    # per pixel, per sample
    def start_pixel(self, x, y):
        _lib.zt_start_pixel(self._h("start_pixel"),
                            _coord(x, "x", "Sampler.start_pixel"),
                            _coord(y, "y", "Sampler.start_pixel"))

    def start_next_sample(self):
        """True while samples remain."""
        return _lib.zt_start_next_sample(self._h("start_next_sample")) != 0

    def set_sample_number(self, i):
        """Jump to sample i of the current pixel; True if i < spp."""
        i = _int(i, "i", "Sampler.set_sample_number")
        # Beyond int64 is beyond spp (the C answer: 0); below it, negative
        # (INVALID_ARGUMENT): clamp rather than let ctypes wrap it.
        return _lib.zt_set_sample_number(self._h("set_sample_number"),
                                         max(min(i, _INT64_MAX), -1)) != 0

    @property
    def sample_number(self):
        """The current sample index of the current pixel (-1 before the
        first start_pixel)."""
        return _lib.zt_sample_number(self._h("sample_number"))

    def sample_1d(self, x, y, index, dim):
        """The value of 1D dimension `dim` of sample `index` of pixel
        (x, y), as the sequential calls give it, without moving the
        sampler (PIXEL mode)."""
        where = "Sampler.sample_1d"
        v = _ct.c_float()
        _lib.zt_sample_1d(self._h("sample_1d"), _coord(x, "x", where), _coord(y, "y", where),
                          _index64(index, where), _int32(dim, "dim", where), _ct.byref(v))
        return v.value

    def sample_2d(self, x, y, index, dim):
        """The point of 2D dimension `dim` of sample `index` of pixel
        (x, y), as the sequential calls give it, without moving the
        sampler (PIXEL mode)."""
        where = "Sampler.sample_2d"
        v = _capi.ZtFloat2()
        _lib.zt_sample_2d(self._h("sample_2d"), _coord(x, "x", where), _coord(y, "y", where),
                          _index64(index, where), _int32(dim, "dim", where), _ct.byref(v))
        return (v.x, v.y)

    def get_1d(self):
        return _lib.zt_get_1d(self._h("get_1d"))

    def get_2d(self):
        p = _lib.zt_get_2d(self._h("get_2d"))
        return (p.x, p.y)

    def get_1d_array(self, n, out=None):
        """The next requested 1D array of the current sample: (n,)."""
        h = self._h("get_1d_array")
        n = _int32(n, "n", "Sampler.get_1d_array")
        if out is not None:  # checked first: a bad `out` consumes nothing
            buf, addr = _target(out, n, (n,), "Sampler.get_1d_array")
        ptr = _lib.zt_get_1d_array(h, n)
        if out is None:
            buf, addr = _target(None, n, (n,), "Sampler.get_1d_array")
        if n:
            _ct.memmove(addr, ptr, 4 * n)
        return buf

    def get_2d_array(self, n, out=None):
        """The next requested 2D array of the current sample: (n, 2)."""
        h = self._h("get_2d_array")
        n = _int32(n, "n", "Sampler.get_2d_array")
        if out is not None:  # checked first: a bad `out` consumes nothing
            buf, addr = _target(out, 2 * n, (n, 2), "Sampler.get_2d_array")
        ptr = _lib.zt_get_2d_array(h, n)
        if out is None:
            buf, addr = _target(None, 2 * n, (n, 2), "Sampler.get_2d_array")
        if n:
            _ct.memmove(addr, ptr, 8 * n)
        return buf

    # bulk
    def pixel_1d(self, dim, out=None):
        """1D dimension `dim` of every sample of the current pixel: (spp,).
        The sample cursor does not move."""
        h = self._h("pixel_1d")
        dim = _int32(dim, "dim", "Sampler.pixel_1d")
        buf, addr = _target(out, self._spp, (self._spp,), "Sampler.pixel_1d")
        _lib.zt_pixel_1d(h, dim, addr)
        return buf

    def pixel_2d(self, dim, out=None):
        """2D dimension `dim` of every sample of the current pixel:
        (spp, 2)."""
        h = self._h("pixel_2d")
        dim = _int32(dim, "dim", "Sampler.pixel_2d")
        buf, addr = _target(out, 2 * self._spp, (self._spp, 2), "Sampler.pixel_2d")
        _lib.zt_pixel_2d(h, dim, addr)
        return buf
