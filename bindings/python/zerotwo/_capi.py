"""The C side of the bindings: finding libzerotwo, its types, and ONE
declaration table that sets argtypes, restype and an error check for every
function the library exports (lib/zerotwo.map).  Nothing here allocates
per sample; the public API lives in the other modules.
"""
import ctypes
import ctypes.util
import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Set, Tuple

from . import _errors
from ._errors import ERR_INVALID_ARGUMENT, ERR_TOO_LARGE, ERR_UNSUPPORTED, OK, ZeroTwoError

__all__ = ["lib", "library_path", "DECLARATIONS", "OPTIONAL", "has", "require",
           "candidates", "buffer_address", "ZtOptions", "ZtFloat2", "ZtSampler",
           "ZtSamplerP", "OwnedSampler", "LOG_FN", "SONAME", "ENV"]

# ------------------------------------------------------------------ types


class ZtSampler(ctypes.Structure):
    """struct zt_sampler: opaque; only POINTER(ZtSampler) crosses."""
    _fields_: List[Tuple[str, Any]] = []  # type: ignore[misc]


ZtSamplerP = ctypes.POINTER(ZtSampler)


class OwnedSampler(ZtSamplerP):  # type: ignore[misc, valid-type]
    """A zt_sampler * that owns its handle: zt_sampler_destroy runs when
    the last reference to this object goes.  A call on the handle holds a
    reference (its arguments) until it returns, so a handle dropped by
    Sampler.close() in another thread during a call is destroyed when
    that call returns, not under it: Python's reference count is the use
    count."""

    _type_ = ZtSampler
    _destroy: Any = None  # zt_sampler_destroy, set once declared

    def __del__(self) -> None:
        try:
            if self:  # not NULL (a failed create leaves it NULL)
                OwnedSampler._destroy(self)
        except Exception:  # interpreter shutdown: nothing sensible to do
            pass


class ZtFloat2(ctypes.Structure):
    """zt_float2 {float x, y}."""
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float)]


LOG_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p)


class ZtOptions(ctypes.Structure):
    """zt_options, the layout of zerotwo.h (no padding holes)."""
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


# Buffer formats (struct module codes) of each item kind: "f" float32,
# "I" uint32, "i" int32, "q" int64.
_FORMATS = {"f": ("f", "<f", "=f"), "I": ("I", "<I", "=I"),
            "i": ("i", "<i", "=i"), "q": ("q", "<q", "=q", "l", "<l", "=l")}
_KIND = {"f": "float32", "I": "uint32", "i": "int32", "q": "int64"}
_SIZE = {"f": 4, "I": 4, "i": 4, "q": 8}


def buffer_address(obj: Any, count: Optional[int], shapes: Optional[Sequence[Tuple[int, ...]]] = None,
                   fmt: str = "f", writable: bool = True) -> Optional[int]:
    """Address of `obj`, a (writable) C-contiguous buffer of items of kind
    `fmt` ("f" float32, "I" uint32, "i" int32, "q" int64) holding `count`
    items (any count when None), shaped as one of `shapes` (any when None);
    None for an empty buffer.  InvalidArgumentError otherwise."""
    size = _SIZE[fmt]
    try:
        mv = memoryview(obj)
    except TypeError:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out must be a %s buffer, not %s"
                           % (_KIND[fmt], type(obj).__name__)) from None
    with mv:
        if mv.format not in _FORMATS[fmt] or mv.itemsize != size:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out must hold %s values, not format %r"
                               % (_KIND[fmt], mv.format))
        if writable and mv.readonly:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out is read-only")
        if not mv.c_contiguous:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out is not C-contiguous")
        if count is not None and mv.nbytes != size * count:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out holds %d values, %d needed"
                               % (mv.nbytes // size, count))
        shape = tuple(mv.shape or ())
        if shapes is not None and shape not in shapes:
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "out has shape %s, expected %s"
                               % (shape, " or ".join(str(s) for s in shapes)))
        if mv.nbytes == 0:
            return None
        if mv.readonly:  # an input: from_buffer needs a writable one
            raise ZeroTwoError(ERR_INVALID_ARGUMENT, None, "the buffer is read-only")
    # The ctypes view lives only for this line; `obj` (held by the caller)
    # keeps the memory alive for the C call.
    return ctypes.addressof(ctypes.c_char.from_buffer(obj))


class FloatOut:
    """argtype of `float *` and `zt_float2 *` outputs: a writable,
    C-contiguous float32 buffer (numpy array, array.array('f'), ctypes
    array of c_float), checked here, or a ctypes.c_void_p address (taken
    as is: the modules of the package pass one after their own checks).
    Anything else raises ctypes.ArgumentError.  The size is the caller's
    to check."""
    fmt = "f"
    writable = True

    @classmethod
    def from_param(cls, obj: Any) -> Any:
        """What to pass for `obj`: its address, or for a read-only input a
        copy (which ctypes keeps alive for the call)."""
        if type(obj) is ctypes.c_void_p:  # an address the caller vouches for
            return obj
        if not cls.writable:
            try:
                with memoryview(obj) as mv:
                    if (mv.readonly and mv.format in _FORMATS[cls.fmt]
                            and mv.itemsize == _SIZE[cls.fmt] and mv.c_contiguous):
                        return (ctypes.c_char * mv.nbytes).from_buffer_copy(mv)
            except TypeError:
                pass  # not a buffer: buffer_address says so below
        return ctypes.c_void_p(buffer_address(obj, None, None, cls.fmt, cls.writable))


class U32Out(FloatOut):
    """argtype of `uint32_t *` outputs (numpy uint32, array.array('I'))."""
    fmt = "I"


class I32In(FloatOut):
    """argtype of `const int32_t *` inputs (numpy int32, array.array('i'))."""
    fmt = "i"
    writable = False


class I64In(FloatOut):
    """argtype of `const int64_t *` inputs (numpy int64, array.array('q'))."""
    fmt = "q"
    writable = False


# ------------------------------------------------------------ the library

SONAME = "libzerotwo.so.1"
ENV = "ZEROTWO_LIBRARY"
HERE = os.path.dirname(os.path.abspath(__file__))


def _repo_root() -> Optional[str]:
    """The source tree this package sits in (bindings/python/zerotwo), or
    None when installed elsewhere."""
    root = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
    if os.path.isfile(os.path.join(root, "lib", "zerotwo.map")) and \
            os.path.isfile(os.path.join(root, "include", "zerotwo.h")):
        return root
    return None


def candidates() -> List[Tuple[str, str]]:
    """Where the library is looked for, in order: (label, path-or-name).

    $ZEROTWO_LIBRARY when set and not empty (then nothing else); the
    package's own copy (a wheel carries one); the build trees of the
    source tree the package sits in; ctypes.util.find_library; the
    dynamic loader."""
    out = []
    env = os.environ.get(ENV)
    if env:  # an empty value counts as unset
        path = os.path.join(env, SONAME) if os.path.isdir(env) else env
        out.append(("$%s" % ENV, os.path.abspath(path)))
        return out  # named explicitly: nothing else is tried
    own = os.path.join(HERE, SONAME)
    if os.path.exists(own):
        out.append(("the package's own copy", own))
    root = _repo_root()
    if root:
        for d in ("build-make", "build"):
            out.append(("build tree", os.path.join(root, d, SONAME)))
    found = ctypes.util.find_library("zerotwo")
    if found:
        out.append(("ctypes.util.find_library", found))
    out.append(("dynamic loader", SONAME))
    return out


def _mapped_path(handle: ctypes.CDLL, name: str) -> str:
    """The file the loader picked for `name` (Linux: /proc/self/maps
    holds the mapping of zt_version's address), else `name` itself."""
    addr = ctypes.cast(handle.zt_version, ctypes.c_void_p).value or 0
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


def _load() -> Tuple[ctypes.CDLL, str]:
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
        "build the tree (make / meson), install the library, or install the "
        "package from a wheel (pip install . at the top of the source tree), "
        "which carries its own copy."
        % (SONAME, "\n  ".join(tried), ENV, SONAME))


lib, library_path = _load()


def status_string(status: int) -> str:
    """zt_status_string(status), decoded."""
    return str(lib.zt_status_string(status).decode("utf-8", "replace"))


# ---------------------------------------------------------- error checks

def _check_status(result: int, func: Any, args: Tuple[Any, ...]) -> int:
    if result != OK:
        raise ZeroTwoError(result, func.__name__)
    return result


def _check_last_error_if(zero: Callable[[Any], bool]) -> Callable[[Any, Any, Tuple[Any, ...]], Any]:
    """For calls whose failure value is also a normal value (zt_get_1d's
    0.0f, zt_start_next_sample's 0): on that value, ask last_error."""
    def check(result: Any, func: Any, args: Tuple[Any, ...]) -> Any:
        if zero(result):
            st = lib.zt_sampler_last_error(args[0])
            if st != OK:
                raise ZeroTwoError(st, func.__name__)
        return result
    return check


def _check_pointer(result: Any, func: Any, args: Tuple[Any, ...]) -> Any:
    if not result:
        raise ZeroTwoError(lib.zt_sampler_last_error(args[0]), func.__name__)
    return result


def _check_spp(result: int, func: Any, args: Tuple[Any, ...]) -> int:
    if result < 0:
        raise ZeroTwoError(ERR_INVALID_ARGUMENT, func.__name__)
    return result


def _check_round(result: int, func: Any, args: Tuple[Any, ...]) -> int:
    if result < 0:
        n = args[1]
        raise ZeroTwoError(ERR_TOO_LARGE if n > 0 else ERR_INVALID_ARGUMENT,
                           func.__name__, "count %d" % n)
    return result


def _check_none(result: Any, func: Any, args: Tuple[Any, ...]) -> Any:
    """No failure value (void, last_error, -1 for "no sample", or strings
    never NULL by contract, decoded by the caller)."""
    return result


_u32, _i32, _i64, _u64 = ctypes.c_uint32, ctypes.c_int32, ctypes.c_int64, ctypes.c_uint64
_S = ZtSamplerP
_status = ctypes.c_int32  # zt_status
_size = ctypes.c_size_t

# name: (restype, argtypes, errcheck).  Exactly the symbols of
# lib/zerotwo.map (tests/python/test_capi.py holds the two together).
DECLARATIONS: Dict[str, Tuple[Any, List[Any], Callable[..., Any]]] = {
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
    # ZEROTWO_1.1
    "zt_sample_1d": (_status, [_S, _i32, _i32, _i64, _i32, ctypes.POINTER(ctypes.c_float)],
                     _check_status),
    "zt_sample_2d": (_status, [_S, _i32, _i32, _i64, _i32, ctypes.POINTER(ZtFloat2)],
                     _check_status),
    "zt_sample_1d_many": (_status, [_S, _size, I32In, I32In, I64In, I32In, FloatOut],
                          _check_status),
    "zt_sample_2d_many": (_status, [_S, _size, I32In, I32In, I64In, I32In, FloatOut],
                          _check_status),
    "zt_sample_number": (_i64, [_S], _check_none),
}

# Added in 1.1: a 1.0 library still loads (the calls that need these then
# say so, through require()).
OPTIONAL = frozenset(["zt_sample_1d", "zt_sample_2d", "zt_sample_1d_many",
                      "zt_sample_2d_many", "zt_sample_number"])


def has(name: str) -> bool:
    """Whether the loaded library exports `name` (declared here)."""
    return name in _DECLARED


def require(name: str, where: str) -> None:
    """ZeroTwoError(ERR_UNSUPPORTED) unless the loaded library has `name`."""
    if name not in _DECLARED:
        raise ZeroTwoError(ERR_UNSUPPORTED, where,
                           "the loaded libzerotwo %s (%s) lacks %s, added in 1.1"
                           % (lib.zt_version_string().decode(), library_path, name))


_DECLARED: Set[str] = set()


def _declare() -> None:
    missing = [n for n in DECLARATIONS if not hasattr(lib, n) and n not in OPTIONAL]
    if missing:
        raise ImportError("zerotwo: %s lacks %s" % (library_path, ", ".join(missing)))
    for name, (restype, argtypes, errcheck) in DECLARATIONS.items():
        if not hasattr(lib, name):
            continue
        f = getattr(lib, name)
        f.restype = restype
        f.argtypes = argtypes
        f.errcheck = errcheck
        _DECLARED.add(name)


_declare()
_errors.status_text = status_string
OwnedSampler._destroy = lib.zt_sampler_destroy
