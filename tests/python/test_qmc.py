"""zerotwo.qmc.ZeroTwo, the scipy.stats.qmc engine.

Statistical checks use 16 seeds and compare means; each states its
tolerance and why.  The discrepancies measured here are printed (pytest
-s shows them) beside scipy's scrambled Sobol' and independent uniform
points."""
import copy
import pickle
import warnings

import numpy as np
import pytest

import zerotwo
from zerotwo import _capi

pytestmark = pytest.mark.skipif(not _capi.has("zt_sample_2d_many"),
                                reason="the loaded libzerotwo has no zt_sample_*_many (1.0)")
try:
    from scipy.stats import qmc
except ImportError:  # only the last test runs (it blocks scipy anyway)
    qmc = None
from zerotwo.qmc import ZeroTwo  # noqa: E402

needs_scipy = pytest.mark.skipif(qmc is None, reason="no scipy")

SEEDS = range(16)


def is_net(pts, m):
    """Every elementary interval of area 2^-m, of every shape, holds one
    point: 2^m points (float32 values, so the products are exact)."""
    assert len(pts) == 1 << m
    for a in range(m + 1):
        cx = np.floor(pts[:, 0] * (1 << a)).astype(np.int64)
        cy = np.floor(pts[:, 1] * (1 << (m - a))).astype(np.int64)
        if len(np.unique(cx << (m - a) | cy)) != 1 << m:
            return False
    return True


@needs_scipy
def test_is_a_scipy_engine():
    e = ZeroTwo(3, seed=1)
    assert isinstance(e, qmc.QMCEngine)
    p = e.random(8)
    assert p.shape == (8, 3) and p.dtype == np.float64
    assert ((p >= 0) & (p < 1)).all()
    assert e.num_generated == 8
    # scipy's own helpers take it.
    s = qmc.scale(ZeroTwo(2, seed=1).random(16), [0, -1], [10, 1])
    assert s.shape == (16, 2) and (s[:, 0] >= 0).all() and (s[:, 0] < 10).all()
    assert (s[:, 1] >= -1).all() and (s[:, 1] < 1).all()
    ints = ZeroTwo(2, seed=2).integers([0, 0], u_bounds=[4, 8], n=32)
    assert ints.shape == (32, 2) and ints.max() < 8


@needs_scipy
def test_dimensions_are_the_samplers():
    # Pairs (0,1), (2,3) are 2D dimensions 0, 1 of pixel (0, 0); an odd
    # last one is 1D dimension 0.
    e = ZeroTwo(5, seed=11, bits=6)
    p = e.random(64)
    with zerotwo.Sampler(spp=64, seed=11) as s:
        s.start_pixel(0, 0)
        for i in range(64):
            assert (p[i, 0], p[i, 1]) == s.get_2d()
            assert (p[i, 2], p[i, 3]) == s.get_2d()
            assert p[i, 4] == s.get_1d()
            s.start_next_sample()
    v = zerotwo.sample_2d(0, 0, np.arange(64)[:, None], [0, 1], seed=11, spp=64)
    assert (p[:, :4] == v.reshape(64, 4)).all()


@needs_scipy
@pytest.mark.parametrize("d", [2, 4, 8])
def test_every_prefix_of_every_pair_is_a_net(d):
    p = ZeroTwo(d, seed=5).random(1 << 10)
    for j in range(0, d, 2):
        for m in range(11):
            assert is_net(p[:1 << m, j:j + 2], m), (j, m)
        # and aligned blocks past the prefix (random access: 256..511)
        assert is_net(p[256:512, j:j + 2], 8)


@needs_scipy
def test_odd_last_dimension_is_stratified():
    p = ZeroTwo(3, seed=5).random(1 << 9)
    for m in range(10):
        cells = np.floor(p[:1 << m, 2] * (1 << m)).astype(int)
        assert len(np.unique(cells)) == 1 << m


@needs_scipy
@pytest.mark.parametrize("m", [6, 8, 10])
def test_2d_discrepancy_no_worse_than_scrambled_sobol(m):
    # Both are scrambled (0,2)-sequences in 2D (scipy's first two Sobol'
    # dimensions are that sequence, with LMS + digital shift scrambling):
    # their expected discrepancies are equal.  Means over 16 seeds come
    # within 2% of each other (measured); 5% is the tolerance.
    n = 1 << m
    zt = np.mean([qmc.discrepancy(ZeroTwo(2, seed=s).random(n)) for s in SEEDS])
    sb = np.mean([qmc.discrepancy(qmc.Sobol(2, scramble=True, seed=s).random(n)) for s in SEEDS])
    print("\nd=2 n=%d: zerotwo %.3e, scipy Sobol %.3e" % (n, zt, sb))
    assert zt <= 1.05 * sb


@needs_scipy
@pytest.mark.parametrize("d", [4, 8])
@pytest.mark.parametrize("m", [6, 10])
def test_padded_discrepancy_beats_uniform(d, m):
    # Padded pairs are stratified pair by pair, not jointly: better than
    # independent uniform points (measured means: 0.2x-0.45x), worse than
    # Sobol' points, which are a (t,m,d)-net in all d dimensions.  Bound:
    # the mean below 0.7x the uniform mean (the uniform means over 16
    # seeds vary by about 10%).
    n = 1 << m
    zt = np.mean([qmc.discrepancy(ZeroTwo(d, seed=s).random(n)) for s in SEEDS])
    sb = np.mean([qmc.discrepancy(qmc.Sobol(d, scramble=True, seed=s).random(n)) for s in SEEDS])
    un = np.mean([qmc.discrepancy(np.random.default_rng(s).random((n, d))) for s in SEEDS])
    print("\nd=%d n=%d: zerotwo %.3e, scipy Sobol %.3e, uniform %.3e" % (d, n, zt, sb, un))
    assert zt < 0.7 * un


@needs_scipy
def test_reset_and_fast_forward_agree_with_slicing():
    e = ZeroTwo(5, seed=3)
    a = e.random(64)
    assert (e.reset().random(16) == a[:16]).all()
    assert (e.random(48) == a[16:]).all()
    assert e.num_generated == 64
    assert (e.reset().fast_forward(20).random(44) == a[20:]).all()
    assert e.fast_forward(0) is e
    with pytest.raises(ValueError):
        e.fast_forward(-1)


@needs_scipy
def test_random_base2_keeps_the_balance():
    e = ZeroTwo(2, seed=3)
    a = e.random_base2(4)
    b = e.random_base2(4)
    assert a.shape == b.shape == (16, 2)
    assert is_net(np.vstack([a, b]).astype(np.float32), 5)
    with pytest.raises(ValueError, match="balance properties"):
        e.random_base2(3)  # 32 + 8 is not a power of two
    assert e.num_generated == 32


@needs_scipy
def test_non_power_of_two_warns_as_scipy():
    with pytest.warns(UserWarning) as ours:
        ZeroTwo(2, seed=1).random(10)
    with pytest.warns(UserWarning) as theirs:
        qmc.Sobol(2, seed=1).random(10)
    assert str(ours[0].message) == str(theirs[0].message)
    assert ours[0].filename == __file__  # stacklevel: the caller's line
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        e = ZeroTwo(2, seed=1)
        e.random(16)
        e.random(10)  # only the first draw is checked, as in scipy


@needs_scipy
def test_seeds_as_scipy_takes_them():
    a = ZeroTwo(4, seed=123).random(8)
    assert (ZeroTwo(4, seed=np.int64(123)).random(8) == a).all()
    assert ZeroTwo(4, seed=123).seed == 123  # an int is the library's seed
    assert not (ZeroTwo(4, seed=124).random(8) == a).all()
    g1, g2 = np.random.default_rng(7), np.random.default_rng(7)
    assert (ZeroTwo(4, seed=g1).random(8) == ZeroTwo(4, seed=g2).random(8)).all()
    assert (ZeroTwo(4, rng=np.random.default_rng(7)).random(8)
            == ZeroTwo(4, seed=np.random.default_rng(7)).random(8)).all()
    ZeroTwo(2, seed=np.random.RandomState(1)).random(4)
    x, y = ZeroTwo(2).random(8), ZeroTwo(2).random(8)  # None: fresh entropy
    assert not (x == y).all()
    for bad in (-1, 2 ** 64):
        with pytest.raises(ValueError):
            ZeroTwo(2, seed=bad)
    for bad in (1.5, "7", True):
        with pytest.raises(TypeError):
            ZeroTwo(2, seed=bad)
    with pytest.raises(TypeError):
        ZeroTwo(2, seed=1, rng=1)


@needs_scipy
def test_unscrambled():
    # scramble=False: no scrambling of the values (the seeded index
    # permutation still picks which points of the sequence, and keeps the
    # pairs apart); seed None is 0, so the points are deterministic, as
    # scipy's Sobol(scramble=False) are.
    a = ZeroTwo(4, scramble=False).random(64)
    assert (ZeroTwo(4, scramble=False).random(64) == a).all()
    assert (ZeroTwo(4, scramble=False, seed=0).random(64) == a).all()
    assert not (ZeroTwo(4, scramble=True, seed=0).random(64) == a).all()
    for j in (0, 2):
        assert is_net(a[:, j:j + 2].astype(np.float32), 6)


@needs_scipy
def test_bits_and_limits():
    e = ZeroTwo(2, seed=1, bits=4)
    e.random(16)
    with pytest.raises(ValueError, match="At most 2\\*\\*4=16"):
        e.random(1)
    assert ZeroTwo(2, seed=1).maxn == 2 ** 31
    for bad in (0, 32):
        with pytest.raises(ValueError):
            ZeroTwo(2, bits=bad)
    with pytest.raises(ValueError):
        ZeroTwo(-1)
    assert ZeroTwo(0, seed=1).random(4).shape == (4, 0)
    assert ZeroTwo(3, seed=1).random(0).shape == (0, 3)


@needs_scipy
def test_copies_and_pickles_are_exact():
    e = ZeroTwo(3, seed=9, bits=20)
    e.random(4)
    e.fast_forward(1)
    for f in (copy.copy(e), copy.deepcopy(e), pickle.loads(pickle.dumps(e))):
        assert f.num_generated == 5 and f.bits == 20
        assert (f.random(7) == e.reset().fast_forward(5).random(7)).all()


def test_without_scipy_the_same_methods():
    from helpers import BINDINGS, run_python
    code = ("import sys; sys.modules['scipy'] = None\n"
            "from zerotwo import qmc\n"
            "assert not qmc.HAVE_SCIPY\n"
            "e = qmc.ZeroTwo(3, seed=4)\n"
            "a = e.random_base2(3); b = e.random(8)\n"
            "e.reset().fast_forward(8)\n"
            "assert (e.random(8) == b).all() and a.shape == (8, 3)\n"
            "print(float(a[0, 0]))\n")
    env = {"PYTHONPATH": BINDINGS} if zerotwo.__file__.startswith(BINDINGS) else {}
    rc, out, err = run_python(code, env=env)
    assert rc == 0, err
    assert float(out) == ZeroTwo(3, seed=4).random(1)[0, 0]
