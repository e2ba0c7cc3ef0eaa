"""zerotwo: (0,2)-sequence samples for renderers, pixel by pixel.

Python bindings (ctypes, no compiled extension) of libzerotwo, the C99
library: scrambled Van der Corput points for 1D dimensions and the
two-dimensional Sobol' (0,2)-sequence for 2D dimensions, decorrelated
across dimensions, in two modes: "pixel" (the default: deterministic per
pixel, Owen-scrambled, random access, every power-of-two prefix of a
pixel's samples a net) and "pbrt3" (pbrt-v3's ZeroTwoSequenceSampler,
bit for bit).

Three ways to use it:

1. A Sampler, as a renderer's sampler (pbrt-v3's PixelSampler calls)::

       import zerotwo
       with zerotwo.Sampler(spp=16, seed=1) as s:
           s.start_pixel(3, 5)
           while True:
               film = s.get_2d()            # 2D dimension 0
               lens = s.get_2d()            # 2D dimension 1
               time = s.get_1d()            # 1D dimension 0
               if not s.start_next_sample():
                   break

   or a whole dimension of a pixel at once: s.pixel_2d(dim) -> (spp, 2).

2. Stateless arrays (numpy): any sample of any pixel, broadcast::

       import numpy as np
       y, x, i = np.ogrid[0:256, 0:256, 0:16]
       film = zerotwo.sample_2d(x, y, i, 0, seed=1)    # (256, 256, 16, 2)

3. A scipy.stats.qmc engine::

       from zerotwo.qmc import ZeroTwo
       points = ZeroTwo(4, seed=7).random_base2(10)    # (1024, 4) float64

Also the stateless sequences of pbrt-v3 (van_der_corput, sobol02 and
their _u32 forms) and sobol02_owen.

Errors: every failing status raises ZeroTwoError (.status, .message,
.function, .detail); InvalidArgumentError and TooLargeError (statuses
ERR_INVALID_ARGUMENT and ERR_TOO_LARGE) are also ValueError.  Bulk calls
return numpy float32 arrays filled in place by one C call, or write into
`out=`; without numpy they return array.array('f') (flattened: x0 y0 x1
y1 ... for 2D), and the numpy-only calls (sample_1d, sample_2d,
zerotwo.qmc) raise ImportError.

The library: $ZEROTWO_LIBRARY (a file or a directory; an empty value
counts as unset), else the package's own copy (a wheel carries one),
else the build trees build-make/ and build/ of the source tree the
package sits in, else the system (ctypes.util.find_library, the dynamic
loader).  zerotwo.library_path says which one was loaded.
"""
from . import _capi
from ._capi import library_path
from ._errors import (ERR_ARRAY_MISMATCH, ERR_BAD_STATE, ERR_INVALID_ARGUMENT,
                      ERR_OUT_OF_MEMORY, ERR_TOO_LARGE, ERR_UNSUPPORTED, OK,
                      InvalidArgumentError, TooLargeError, ZeroTwoError)
from ._args import coord as _coord, np as _np
from ._sampler import Sampler, ZeroTwoWarning
from ._sequences import (sobol02, sobol02_owen, sobol02_u32, van_der_corput,
                         van_der_corput_u32)
from ._stateless import sample_1d, sample_2d

from ._version import __version__
HAVE_NUMPY: bool = _np is not None
"""True when numpy is importable (bulk calls then return numpy arrays)."""

__all__ = [
    "Sampler", "sample_1d", "sample_2d", "qmc",
    "van_der_corput", "sobol02", "sobol02_owen", "van_der_corput_u32", "sobol02_u32",
    "ZeroTwoError", "InvalidArgumentError", "TooLargeError", "ZeroTwoWarning",
    "version", "version_number", "status_string", "HAVE_NUMPY", "library_path",
    "OK", "ERR_INVALID_ARGUMENT", "ERR_OUT_OF_MEMORY", "ERR_TOO_LARGE",
    "ERR_BAD_STATE", "ERR_ARRAY_MISMATCH", "ERR_UNSUPPORTED",
]


def version() -> str:
    """The loaded library's version string, e.g. "1.1.0"."""
    return str(_capi.lib.zt_version_string().decode("ascii"))


def version_number() -> int:
    """The loaded library's version as major*10000 + minor*100 + patch."""
    return int(_capi.lib.zt_version())


def status_string(status: int) -> str:
    """The library's sentence for a zt_status (any int32)."""
    return _capi.status_string(_coord(status, "status", "status_string"))


def __getattr__(name: str) -> object:
    # zerotwo.qmc imports scipy when it is there: only on first use.
    if name == "qmc":
        import importlib
        return importlib.import_module(".qmc", __name__)
    raise AttributeError("module 'zerotwo' has no attribute %r" % name)
