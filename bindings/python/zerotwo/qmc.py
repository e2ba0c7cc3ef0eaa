"""zerotwo.qmc: the (0,2)-sequence as a scipy.stats.qmc engine.

    from zerotwo.qmc import ZeroTwo
    points = ZeroTwo(4, seed=7).random_base2(10)   # (1024, 4) float64

ZeroTwo is a scipy.stats.qmc.QMCEngine subclass when scipy is installed
(so qmc.scale, qmc.discrepancy and the rest take it), and a plain class
with the same methods when it is not.  numpy is needed either way.
"""
import secrets
import warnings
from typing import Any, Optional

from . import _args

try:
    from scipy.stats import qmc as _scipy_qmc
    _Base: Any = _scipy_qmc.QMCEngine
    HAVE_SCIPY = True
except ImportError:  # the same methods without scipy
    _Base = object
    HAVE_SCIPY = False

__all__ = ["ZeroTwo", "HAVE_SCIPY"]

MAX_BITS = 31  # PIXEL mode's spp limit, 2^31 samples of one pixel


def _library_seed(seed: Any, scramble: bool) -> int:
    """The 64-bit seed for the library from what scipy accepts as a seed."""
    np = _args.np
    if seed is None:
        return secrets.randbits(64) if scramble else 0
    if isinstance(seed, np.random.Generator):
        return int(seed.integers(0, 1 << 64, dtype=np.uint64))
    if isinstance(seed, np.random.RandomState):
        return int(seed.randint(0, 1 << 64, dtype=np.uint64))
    if isinstance(seed, (bool, np.bool_)):
        raise TypeError("ZeroTwo: seed must be None, an int or a numpy.random.Generator, "
                        "not bool")
    v = _args.integer(seed, "seed", "ZeroTwo")
    if not 0 <= v < (1 << 64):
        raise ValueError("ZeroTwo: seed %d is not in [0, 2**64)" % v)
    return v


class ZeroTwo(_Base):  # type: ignore[misc]
    """d-dimensional padded (0,2)-sequence points from PIXEL mode.

    ZeroTwo(d, *, scramble=True, seed=None, bits=None)

    Point k has dimensions (2j, 2j+1) = 2D dimension j of sample k of
    pixel (0, 0) of a PIXEL-mode sampler, and, when d is odd, dimension
    d-1 = its 1D dimension 0.  Each pair is an Owen-scrambled
    (0,2)-sequence over the points (every aligned block of 2^m points, so
    every 2^m prefix, is a (0,m,2)-net in that pair), and the pairs are
    decorrelated from one another by independent index permutations and
    scrambles ("padding").  The points are stratified pair by pair, not
    jointly: for d > 2 this is not a (t,m,d)-net in all d dimensions the
    way Sobol' points are (it is what a renderer's sampler gives: each
    pair of dimensions well spread, the pairs independent).

    Args:
        d: the dimension, >= 0.
        scramble: True (default): Owen scrambling keyed by the seed.
            False: no scrambling of the values (ZT_SCRAMBLE_NONE): they
            are points of the plain (0,2)-sequence, but the seeded index
            permutation (which keeps the pairs decorrelated) still picks
            which; seed=None then means seed 0 (deterministic, as scipy's
            Sobol(scramble=False) is).
        seed: as scipy takes it: None (fresh entropy), an int, or a
            numpy.random.Generator (or RandomState), from which one 64-bit
            draw is taken.  An int is the library's 64-bit seed itself, so
            ZeroTwo(2, seed=s, bits=b).random(n) equals
            zerotwo.sample_2d(0, 0, range(n), 0, seed=s, spp=2**b).
            ``rng`` (scipy's newer name for it) is accepted too.
        bits: log2 of the number of points available, 1 .. 31 (None: 31,
            the library's 2^31 samples per pixel).  It is the sampler's
            samples per pixel, 2^bits.

    Values are float64 holding float32 ones (24 bits of precision, the
    library's exact truncating conversion): more than 2^24 points repeat
    values in each coordinate.

    Methods: random(n), random_base2(m), reset(), fast_forward(n) (O(1)),
    and with scipy everything a QMCEngine has (integers, ...).
    """

    def __init__(self, d: int, *, scramble: bool = True, seed: Any = None,
                 bits: Optional[int] = None, rng: Any = None) -> None:
        _args.need_numpy("qmc.ZeroTwo")
        np = _args.np
        from ._sampler import Sampler  # (import cycle)
        if rng is not None:
            if seed is not None:
                raise TypeError("ZeroTwo: give seed or rng, not both")
            seed = rng
        d = _args.integer(d, "d", "ZeroTwo")
        if d < 0:
            raise ValueError("d must be a non-negative integer value")
        if bits is None:
            bits = MAX_BITS
        bits = _args.integer(bits, "bits", "ZeroTwo")
        if not 1 <= bits <= MAX_BITS:
            raise ValueError("ZeroTwo: bits must be in 1 .. %d, not %d" % (MAX_BITS, bits))
        self._lib_seed = _library_seed(seed, bool(scramble))
        if HAVE_SCIPY:
            # The base class keeps a Generator (for its own helpers); it is
            # derived from the library seed, so reset() and copies agree.
            gen = np.random.default_rng(self._lib_seed)
            if hasattr(_Base, "_initialize"):  # scipy >= 1.15
                self._initialize(d, rng=gen)
            else:
                _Base.__init__(self, d=d, seed=gen)
        else:
            self.d = d
            self.num_generated = 0
        self.scramble = bool(scramble)
        self.bits = bits
        self.maxn = 1 << bits
        self._sampler = Sampler(spp=self.maxn, seed=self._lib_seed,
                                scramble="owen" if scramble else "none", exact_spp=True)

    @property
    def seed(self) -> int:
        """The library's 64-bit seed that this engine's points come from."""
        return self._lib_seed

    def _random(self, n: int = 1, *, workers: int = 1) -> Any:
        """The next n points, float64 (n, d) (without moving the count:
        random() does that)."""
        from ._stateless import query
        np = _args.np
        n = _args.integer(n, "n", "ZeroTwo.random")
        if n < 0:
            raise ValueError("ZeroTwo: n must be >= 0, not %d" % n)
        out = np.empty((n, self.d), np.float64)
        if n == 0:
            return out
        total = self.num_generated + n
        if total > self.maxn:
            raise ValueError(
                "At most 2**%d=%d distinct points can be generated. %d points have been "
                "previously generated, then: n=%d+%d=%d. Consider increasing `bits`."
                % (self.bits, self.maxn, self.num_generated, self.num_generated, n, total))
        if self.num_generated == 0 and n & (n - 1):
            warnings.warn("The balance properties of Sobol' points require"
                          " n to be a power of 2.", stacklevel=3)
        index = np.arange(self.num_generated, total, dtype=np.int64)
        h = self._sampler._handle
        pairs = self.d // 2
        if pairs:
            # Queried pair by pair (the index varies fastest), then laid out
            # point by point.
            v = query(h, 2, 0, 0, index[None, :], np.arange(pairs, dtype=np.int32)[:, None],
                      "ZeroTwo.random")
            out[:, :2 * pairs] = v.transpose(1, 0, 2).reshape(n, 2 * pairs)
        if self.d % 2:
            out[:, -1] = query(h, 1, 0, 0, index, 0, "ZeroTwo.random")
        return out

    if not HAVE_SCIPY:
        def random(self, n: int = 1, *, workers: int = 1) -> Any:
            """Draw the next n points in [0, 1)^d: float64 (n, d)."""
            sample = self._random(n, workers=workers)
            self.num_generated += n
            return sample

    def random_base2(self, m: int) -> Any:
        """Draw the next 2^m points, keeping the balance properties: the
        count so far plus 2^m must be a power of two (else ValueError, as
        scipy's Sobol says; random() draws any n)."""
        m = _args.integer(m, "m", "ZeroTwo.random_base2")
        if m < 0:
            raise ValueError("ZeroTwo: m must be >= 0, not %d" % m)
        n = 1 << m
        total = self.num_generated + n
        if total & (total - 1):
            raise ValueError("The balance properties of Sobol' points require "
                             "n to be a power of 2. %d points have been previously "
                             "generated, then: n=%d+2**%d=%d. If you still want to do "
                             "this, the function 'ZeroTwo.random()' can be used."
                             % (self.num_generated, self.num_generated, m, total))
        return self.random(n)

    def reset(self) -> "ZeroTwo":
        """Back to the first point (the same points again).  Returns self."""
        if HAVE_SCIPY:
            super().reset()
        self.num_generated = 0
        return self

    def fast_forward(self, n: int) -> "ZeroTwo":
        """Skip the next n points, in O(1) (random access).  Returns self."""
        n = _args.integer(n, "n", "ZeroTwo.fast_forward")
        if n < 0:
            raise ValueError("ZeroTwo: n must be >= 0, not %d" % n)
        self.num_generated += n
        return self

    def __repr__(self) -> str:
        return "ZeroTwo(d=%d, scramble=%s, seed=%d, bits=%d)" % (
            self.d, self.scramble, self._lib_seed, self.bits)

    def __reduce__(self) -> Any:
        """Copies and pickles are exact: the options, the seed and the
        count of points drawn are the whole state."""
        return (_rebuild, (self.d, self.scramble, self._lib_seed, self.bits,
                           self.num_generated))


def _rebuild(d: int, scramble: bool, seed: int, bits: int, num_generated: int) -> ZeroTwo:
    e = ZeroTwo(d, scramble=scramble, seed=seed, bits=bits)
    e.num_generated = num_generated
    return e
