"""The C side of the bindings: finding libzerotwo, its types, and ONE
declaration table that sets argtypes, restype and an error check for every
function the library exports (lib/zerotwo.map).  Nothing here allocates
per sample; the public API lives in zerotwo/__init__.py.
"""
import ctypes
import ctypes.util
import os

__all__ = ["ZeroTwoError", "lib", "library_path", "DECLARATIONS",
           "ZtOptions", "ZtFloat2", "ZtSampler", "ZtSamplerP", "LOG_FN"]

# Status codes, as numbered in zerotwo.h (never renumbered).
OK = 0
ERR_INVALID_ARGUMENT = 1
ERR_OUT_OF_MEMORY = 2
ERR_TOO_LARGE = 3
ERR_BAD_STATE = 4
ERR_ARRAY_MISMATCH = 5
ERR_UNSUPPORTED = 6

STATUS_NAMES = {
    OK: "ZT_OK",
    ERR_INVALID_ARGUMENT: "ZT_ERR_INVALID_ARGUMENT",
    ERR_OUT_OF_MEMORY: "ZT_ERR_OUT_OF_MEMORY",
    ERR_TOO_LARGE: "ZT_ERR_TOO_LARGE",
    ERR_BAD_STATE: "ZT_ERR_BAD_STATE",
    ERR_ARRAY_MISMATCH: "ZT_ERR_ARRAY_MISMATCH",
    ERR_UNSUPPORTED: "ZT_ERR_UNSUPPORTED",
}


class ZeroTwoError(Exception):
    """A zt_status other than ZT_OK.

    .status    the zt_status number (zerotwo.ERR_*)
    .message   the library's own sentence for it (zt_status_string)
    .function  the C function (or Python method) that failed
    .detail    extra words from the bindings, or None
    """

    def __init__(self, status, function=None, detail=None):
        self.status = int(status)
        self.function = function
        self.detail = detail
        self.message = status_string(self.status)
        text = "%s (%s)" % (self.message, STATUS_NAMES.get(self.status, "status %d" % self.status))
        if detail:
            text = "%s: %s" % (detail, text)
        if function:
            text = "%s: %s" % (function, text)
        super().__init__(text)

    def __reduce__(self):  # picklable (multiprocessing): rebuilt from its parts
        return (type(self), (self.status, self.function, self.detail))

    @property
    def name(self):
        return STATUS_NAMES.get(self.status, "status %d" % self.status)


# ------------------------------------------------------------------ types

class ZtSampler(ctypes.Structure):
    """struct zt_sampler: opaque; only POINTER(ZtSampler) crosses."""
    _fields_ = []


ZtSamplerP = ctypes.POINTER(ZtSampler)


class ZtFloat2(ctypes.Structure):
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float)]


LOG_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p)


class ZtOptions(ctypes.Structure):
    # The layout of zerotwo.h's zt_options (no padding holes).
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("mode", ctypes.c_int32),
        ("scramble", ctypes.c_int32),
        ("sampled_dimensions", ctypes.c_int32),
        ("flags", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("samples_per_pixel", ctypes.c_int64),
        ("seed", ctypes.c_uint64),
        ("log", LOG_FN),
        ("log_user", ctypes.c_void_p),
    ]


_FORMATS = {"f": ("f", "<f", "=f"), "I": ("I", "<I", "=I")}
_KIND = {"f": "float32", "I": "uint32"}


def buffer_address(obj, count, shapes=None, fmt="f"):
    """Address of `obj`, a writable C-contiguous buffer of 4-byte items of
    kind `fmt` ("f" float32, "I" uint32) holding `count` items (any count
    when None), shaped as one of `shapes` (any when None); None for an
    empty buffer.  ZeroTwoError(ZT_ERR_INVALID_ARGUMENT) otherwise."""
    try:
        mv = memoryview(obj)
    except TypeError:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out must be a %s buffer, not %s"
                           % (_KIND[fmt], type(obj).__name__)) from None
    with mv:
        if mv.format not in _FORMATS[fmt] or mv.itemsize != 4:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out must hold %s values, not format %r"
                               % (_KIND[fmt], mv.format))
        if mv.readonly:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out is read-only")
        if not mv.c_contiguous:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out is not C-contiguous")
        if count is not None and mv.nbytes != 4 * count:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out holds %d values, %d needed"
                               % (mv.nbytes // 4, count))
        if shapes is not None and tuple(mv.shape) not in shapes:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out has shape %s, expected %s"
                               % (tuple(mv.shape), " or ".join(str(s) for s in shapes)))
        if mv.nbytes == 0:
            return None
    # The ctypes view lives only for this line; `obj` (held by the caller)
    # keeps the memory alive for the C call.
    return ctypes.addressof(ctypes.c_char.from_buffer(obj))


class FloatOut:
    """argtype of `float *` and `zt_float2 *` outputs: a writable,
    C-contiguous float32 buffer (numpy array, array.array('f'), ctypes
    array of c_float), checked here, or a ctypes.c_void_p address (taken
    as is: zerotwo/__init__.py passes one after its own checks).  Anything
    else raises ctypes.ArgumentError.  The size is the caller's to check."""
    fmt = "f"

    @classmethod
    def from_param(cls, obj):
        if type(obj) is ctypes.c_void_p:  # an address the caller vouches for
            return obj
        return ctypes.c_void_p(buffer_address(obj, None, None, cls.fmt))


class U32Out(FloatOut):
    """argtype of `uint32_t *` outputs (numpy uint32, array.array('I'))."""
    fmt = "I"


# ------------------------------------------------------------ the library

SONAME = "libzerotwo.so.1"
ENV = "ZEROTWO_LIBRARY"


def _repo_root():
    """The source tree this package sits in (bindings/python/zerotwo), or
    None when installed elsewhere."""
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(os.path.dirname(here)))
    if os.path.isfile(os.path.join(root, "lib", "zerotwo.map")) and \
            os.path.isfile(os.path.join(root, "include", "zerotwo.h")):
        return root
    return None


def candidates():
    """Where the library is looked for, in order: (label, path-or-name)."""
    out = []
    env = os.environ.get(ENV)
    if env:
        path = os.path.join(env, SONAME) if os.path.isdir(env) else env
        out.append(("$%s" % ENV, os.path.abspath(path)))
        return out  # named explicitly: nothing else is tried
    root = _repo_root()
    if root:
        for d in ("build-make", "build"):
            out.append(("build tree", os.path.join(root, d, SONAME)))
    found = ctypes.util.find_library("zerotwo")
    if found:
        out.append(("ctypes.util.find_library", found))
    out.append(("dynamic loader", SONAME))
    return out


def _mapped_path(handle, name):
    """The file the loader picked for `name` (Linux: /proc/self/maps
    holds the mapping of zt_version's address), else `name` itself."""
    addr = ctypes.cast(handle.zt_version, ctypes.c_void_p).value
    try:
        with open("/proc/self/maps") as f:
            for line in f:
                parts = line.split(None, 5)
                lo, hi = (int(x, 16) for x in parts[0].split("-"))
                if lo <= addr < hi and len(parts) == 6:
                    return parts[5].strip()
    except (OSError, ValueError):
        pass
    return name


def _load():
    tried = []
    for label, path in candidates():
        if os.sep in path and not os.path.exists(path):
            tried.append("%s: %s (no such file)" % (label, path))
            continue
        try:
            handle = ctypes.CDLL(path)
        except OSError as e:
            tried.append("%s: %s (%s)" % (label, path, e))
            continue
        if not hasattr(handle, "zt_version"):
            tried.append("%s: %s (not libzerotwo: no zt_version)" % (label, path))
            continue
        handle.zt_version.restype = ctypes.c_uint
        handle.zt_version.argtypes = []
        if handle.zt_version() // 10000 != 1:
            tried.append("%s: %s (version %d, need 1.x)" % (label, path, handle.zt_version()))
            continue
        return handle, (os.path.abspath(path) if os.sep in path else _mapped_path(handle, path))
    raise ImportError(
        "zerotwo: cannot load libzerotwo (%s). Tried, in order:\n  %s\n"
        "Set %s to the library file (e.g. build-make/%s) or its directory, "
        "build the tree (make / meson), or install the library."
        % (SONAME, "\n  ".join(tried), ENV, SONAME))


lib, library_path = _load()


def status_string(status):
    return lib.zt_status_string(status).decode("utf-8", "replace")


# ---------------------------------------------------------- error checks

def _check_status(result, func, args):
    if result != OK:
        raise ZeroTwoError(result, func.__name__)
    return result


def _check_last_error_if(zero):
    """For calls whose failure value is also a normal value (zt_get_1d's
    0.0f, zt_start_next_sample's 0): on that value, ask last_error."""
    def check(result, func, args):
        if zero(result):
            st = lib.zt_sampler_last_error(args[0])
            if st != OK:
                raise ZeroTwoError(st, func.__name__)
        return result
    return check


def _check_pointer(result, func, args):
    if not result:
        raise ZeroTwoError(lib.zt_sampler_last_error(args[0]), func.__name__)
    return result


def _check_spp(result, func, args):
    if result < 0:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, func.__name__)
    return result


def _check_round(result, func, args):
    if result < 0:
        n = args[1]
        raise ZeroTwoError(ERR_TOO_LARGE if n > 0 else ERR_INVALID_ARGUMENT,
                           func.__name__, "count %d" % n)
    return result


def _check_none(result, func, args):
    """No failure value (void, last_error, or strings never NULL by
    contract, decoded by the caller)."""
    return result


_u32, _i32, _i64, _u64 = ctypes.c_uint32, ctypes.c_int32, ctypes.c_int64, ctypes.c_uint64
_S = ZtSamplerP
_status = ctypes.c_int32  # zt_status

# name: (restype, argtypes, errcheck).  Exactly the symbols of
# lib/zerotwo.map (tests/python/test_capi.py holds the two together).
DECLARATIONS = {
    "zt_version": (ctypes.c_uint, [], _check_none),
    "zt_version_string": (ctypes.c_char_p, [], _check_none),
    "zt_status_string": (ctypes.c_char_p, [_status], _check_none),
    "zt_options_init": (None, [ctypes.POINTER(ZtOptions)], _check_none),
    "zt_sampler_create": (_status, [ctypes.POINTER(ZtOptions), ctypes.POINTER(_S)], _check_status),
    "zt_sampler_clone": (_status, [_S, _u64, ctypes.POINTER(_S)], _check_status),
    "zt_sampler_destroy": (None, [_S], _check_none),
    "zt_sampler_last_error": (_status, [_S], _check_none),
    "zt_samples_per_pixel": (_i64, [_S], _check_spp),
    "zt_round_count": (_i32, [_S, _i32], _check_round),
    "zt_request_1d_array": (_status, [_S, _i32], _check_status),
    "zt_request_2d_array": (_status, [_S, _i32], _check_status),
    "zt_start_pixel": (_status, [_S, _i32, _i32], _check_status),
    "zt_start_next_sample": (ctypes.c_int, [_S], _check_last_error_if(lambda r: r == 0)),
    "zt_set_sample_number": (ctypes.c_int, [_S, _i64], _check_last_error_if(lambda r: r == 0)),
    "zt_get_1d": (ctypes.c_float, [_S], _check_last_error_if(lambda r: r == 0.0)),
    "zt_get_2d": (ZtFloat2, [_S], _check_last_error_if(lambda r: r.x == 0.0 and r.y == 0.0)),
    "zt_get_1d_array": (ctypes.c_void_p, [_S, _i32], _check_pointer),
    "zt_get_2d_array": (ctypes.c_void_p, [_S, _i32], _check_pointer),
    "zt_pixel_1d": (_status, [_S, _i32, FloatOut], _check_status),
    "zt_pixel_2d": (_status, [_S, _i32, FloatOut], _check_status),
    "zt_van_der_corput": (_status, [_u32, _u32, FloatOut], _check_status),
    "zt_sobol02": (_status, [_u32, _u32, _u32, FloatOut], _check_status),
    "zt_van_der_corput_u32": (_status, [_u32, _u32, U32Out], _check_status),
    "zt_sobol02_u32": (_status, [_u32, _u32, _u32, U32Out], _check_status),
    "zt_sobol02_owen": (_status, [_u32, _u64, FloatOut], _check_status),
    # 1.1
    "zt_sample_number": (_i64, [_S], _check_none),
    "zt_sample_1d": (_status, [_S, _i32, _i32, _i64, _i32, ctypes.POINTER(ctypes.c_float)],
                     _check_status),
    "zt_sample_2d": (_status, [_S, _i32, _i32, _i64, _i32, ctypes.POINTER(ZtFloat2)],
                     _check_status),
    "zt_sample_1d_many": (_status, [_S, ctypes.c_size_t, ctypes.c_void_p, ctypes.c_void_p,
                                    ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p],
                          _check_status),
    "zt_sample_2d_many": (_status, [_S, ctypes.c_size_t, ctypes.c_void_p, ctypes.c_void_p,
                                    ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p],
                          _check_status),
}


def _declare():
    missing = [n for n in DECLARATIONS if not hasattr(lib, n)]
    if missing:
        raise ImportError("zerotwo: %s lacks %s" % (library_path, ", ".join(missing)))
    for name, (restype, argtypes, errcheck) in DECLARATIONS.items():
        f = getattr(lib, name)
        f.restype = restype
        f.argtypes = argtypes
        f.errcheck = errcheck


_declare()
