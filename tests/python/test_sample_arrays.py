"""zerotwo.sample_1d / sample_2d and Sampler.sample_1d / sample_2d: the
stateless per-pixel calls over numpy arrays (zt_sample_*_many).  Every
value is compared with the sequential Sampler (start_pixel, then
start_next_sample and the gets), not with golden numbers: PIXEL values
may change once in 1.1."""
import numpy as np
import pytest

import zerotwo
from zerotwo import InvalidArgumentError, Sampler, TooLargeError, ZeroTwoError, _capi
from zerotwo import _stateless

pytestmark = pytest.mark.skipif(not _capi.has("zt_sample_2d_many"),
                                reason="the loaded libzerotwo has no zt_sample_*_many (1.0)")


def sequential(x, y, spp, n1, n2, **kw):
    """Pixel (x, y) through the pixel loop: (spp, n1) and (spp, n2, 2)."""
    v1 = np.zeros((spp, n1), np.float32)
    v2 = np.zeros((spp, n2, 2), np.float32)
    with Sampler(spp=spp, **kw) as s:
        s.start_pixel(x, y)
        for i in range(spp):
            for d in range(n1):
                v1[i, d] = s.get_1d()
            for d in range(n2):
                v2[i, d] = s.get_2d()
            assert s.start_next_sample() is (i + 1 < spp)
    return v1, v2


def bits(a):
    return np.ascontiguousarray(a, np.float32).view(np.uint32)


@pytest.mark.parametrize("kw", [dict(seed=0), dict(seed=7, scramble="xor"),
                                dict(seed=2 ** 64 - 1, scramble="none"), dict(seed=12345)])
@pytest.mark.parametrize("xy", [(0, 0), (3, 5), (-7, 2), (2 ** 31 - 1, -2 ** 31)])
def test_equal_to_the_sequential_sampler(kw, xy):
    spp, n1, n2 = 32, 3, 40  # 40 > the sampler's 32 cached dimensions
    v1, v2 = sequential(xy[0], xy[1], spp, n1, n2, **kw)
    i = np.arange(spp)[:, None]
    scramble = kw.get("scramble", "owen")
    a1 = zerotwo.sample_1d(xy[0], xy[1], i, np.arange(n1), seed=kw["seed"],
                           scramble=scramble, spp=spp)
    a2 = zerotwo.sample_2d(xy[0], xy[1], i, np.arange(n2), seed=kw["seed"],
                           scramble=scramble, spp=spp)
    assert a1.dtype == a2.dtype == np.float32
    assert a1.shape == (spp, n1) and a2.shape == (spp, n2, 2)
    assert (bits(a1) == bits(v1)).all()
    assert (bits(a2) == bits(v2)).all()
    with Sampler(spp=spp, **kw) as s:  # the method: the sampler's own options
        assert (bits(s.sample_2d(xy[0], xy[1], i, np.arange(n2))) == bits(v2)).all()
        assert (bits(s.sample_1d(xy[0], xy[1], i, np.arange(n1))) == bits(v1)).all()


def test_a_whole_image_equals_the_sampler_pixel_by_pixel():
    spp, w, h = 16, 5, 4
    y, x, i = np.ogrid[0:h, 0:w, 0:spp]
    img = zerotwo.sample_2d(x[..., None], y[..., None], i[..., None], np.arange(2), seed=3,
                            spp=spp)
    assert img.shape == (h, w, spp, 2, 2)
    with Sampler(spp=spp, seed=3) as s:
        for py in range(h):
            for px in range(w):
                s.start_pixel(px, py)
                ref = np.stack([s.pixel_2d(0), s.pixel_2d(1)], axis=1)
                assert (bits(img[py, px]) == bits(ref)).all(), (px, py)


def test_large_indices_and_the_default_spp():
    # spp defaults to 2^31: any index below it; values equal a Sampler's
    # random access (set_sample_number) at the same spp.
    idx = np.array([0, 1, 2 ** 20 + 3, 2 ** 31 - 1])
    v = zerotwo.sample_2d(1, 2, idx, 5, seed=9)
    with Sampler(spp=2 ** 31, seed=9) as s:
        s.start_pixel(1, 2)
        for k, j in enumerate(idx):
            s.set_sample_number(int(j))
            for _ in range(5):
                s.get_2d()
            assert tuple(v[k]) == s.get_2d()
    with pytest.raises(TooLargeError):
        zerotwo.sample_2d(1, 2, 2 ** 31, 0)


@pytest.mark.parametrize("block", [1, 2, 3, 7, 64, 1 << 30])
def test_blocking_never_changes_a_value(block, monkeypatch):
    # The calls hand the C library blocks of queries; every way of cutting
    # the broadcast shape into blocks gives the one-block result.
    rng = np.random.default_rng(5)
    x = rng.integers(-4, 4, (3, 1, 5))
    y = rng.integers(-4, 4, (1, 4, 1))
    i = rng.integers(0, 64, (4, 5))
    d = np.arange(3)[:, None, None]
    with Sampler(spp=64, seed=1) as s:
        monkeypatch.setattr(_stateless, "BLOCK", 1 << 30)
        ref1, ref2 = s.sample_1d(x, y, i, d), s.sample_2d(x, y, i, d)
        monkeypatch.setattr(_stateless, "BLOCK", block)
        assert (bits(s.sample_1d(x, y, i, d)) == bits(ref1)).all()
        assert (bits(s.sample_2d(x, y, i, d)) == bits(ref2)).all()
    assert ref1.shape == (3, 4, 5) and ref2.shape == (3, 4, 5, 2)


def test_shapes_scalars_and_empty():
    v = zerotwo.sample_1d(0, 0, 3, 0)
    assert isinstance(v, np.float32) and 0 <= v < 1
    p = zerotwo.sample_2d(0, 0, 3, 0)
    assert p.shape == (2,) and p.dtype == np.float32
    assert zerotwo.sample_2d(0, 0, np.zeros((0, 3), int), 0).shape == (0, 3, 2)
    assert zerotwo.sample_1d([1, 2], 0, [[0], [1], [2]], 0).shape == (3, 2)
    # Every integer dtype is taken; the result does not depend on it.
    a = zerotwo.sample_2d(np.int8(3), np.uint16(4), np.arange(8, dtype=np.uint8), 1)
    b = zerotwo.sample_2d(3, 4, list(range(8)), 1)
    assert (bits(a) == bits(b)).all()
    with pytest.raises(ValueError):  # shapes that do not broadcast
        zerotwo.sample_1d([1, 2], 0, [0, 1, 2], 0)


@pytest.mark.parametrize("args,kw,exc", [
    ((0, 0, -1, 0), {}, InvalidArgumentError),
    ((0, 0, 0, -1), {}, InvalidArgumentError),
    ((0, 0, [0, 16], 0), {"spp": 16}, TooLargeError),
    ((2 ** 31, 0, 0, 0), {}, InvalidArgumentError),
    ((0, -2 ** 31 - 1, 0, 0), {}, InvalidArgumentError),
    ((0, 0, 2 ** 63, 0), {}, TooLargeError),
    ((0, 0, [2 ** 70], 0), {}, TooLargeError),
    ((0, 0, [-2 ** 70], 0), {}, InvalidArgumentError),
    ((0, 0, 0, 2 ** 31), {}, InvalidArgumentError),
    ((0, 0, 0, 0), {"spp": 12}, InvalidArgumentError),
    ((0, 0, 0, 0), {"spp": 2 ** 32}, TooLargeError),
    ((0, 0, 0, 0), {"scramble": "sobol"}, InvalidArgumentError),
    ((0, 0, 0, 0), {"seed": 2 ** 64}, InvalidArgumentError),
])
def test_bad_arguments(args, kw, exc):
    for fn in (zerotwo.sample_1d, zerotwo.sample_2d):
        with pytest.raises(exc) as e:
            fn(*args, **kw)
        assert isinstance(e.value, ValueError) and isinstance(e.value, ZeroTwoError)


def test_non_integers_are_type_errors():
    for bad in (0.5, np.array([1.0]), "3", np.array([True])):
        with pytest.raises(TypeError):
            zerotwo.sample_2d(0, 0, bad, 0)
    with pytest.raises(TypeError):
        zerotwo.sample_1d(0, 0, 0, 0, seed=1.5)


def test_pbrt3_sampler_is_unsupported():
    with Sampler(mode="pbrt3") as s:
        with pytest.raises(ZeroTwoError) as e:
            s.sample_2d(0, 0, 0, 0)
        assert e.value.status == zerotwo.ERR_UNSUPPORTED


def test_closed_sampler_raises():
    s = Sampler()
    s.close()
    with pytest.raises(ZeroTwoError) as e:
        s.sample_1d(0, 0, 0, 0)
    assert e.value.status == zerotwo.ERR_BAD_STATE


def test_sample_number():
    with Sampler(spp=8) as s:
        assert s.sample_number == -1
        s.start_pixel(0, 0)
        assert s.sample_number == 0
        s.start_next_sample()
        s.set_sample_number(5)
        assert s.sample_number == 5
        s.sample_2d(0, 0, [1, 2], 0)  # stateless: the cursor stays
        assert s.sample_number == 5


def test_blue_noise():
    # ZT_FLAG_BLUE_NOISE: other values (they depend on spp then), the same
    # equality with the sequential sampler, PBRT3 refuses it.
    spp = 16
    v1, v2 = sequential(5, 6, spp, 2, 3, seed=4, blue_noise=True)
    i = np.arange(spp)[:, None]
    b2 = zerotwo.sample_2d(5, 6, i, np.arange(3), seed=4, spp=spp, blue_noise=True)
    b1 = zerotwo.sample_1d(5, 6, i, np.arange(2), seed=4, spp=spp, blue_noise=True)
    assert (bits(b2) == bits(v2)).all() and (bits(b1) == bits(v1)).all()
    plain = zerotwo.sample_2d(5, 6, i, np.arange(3), seed=4, spp=spp)
    assert not (bits(plain) == bits(b2)).all()
    with Sampler(spp=spp, blue_noise=True) as s:
        assert s.blue_noise
    with pytest.raises(ZeroTwoError) as e:
        Sampler(mode="pbrt3", blue_noise=True)
    assert e.value.status == zerotwo.ERR_UNSUPPORTED
