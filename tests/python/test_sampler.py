"""zerotwo.Sampler: every method, every error path, bulk calls equal to
the per-call ones bit for bit."""
import warnings

import numpy as np
import pytest

import zerotwo
from zerotwo import ZeroTwoError, Sampler

E = zerotwo


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float32).view(np.uint32)


def raises(status, call, *args, **kw):
    with pytest.raises(ZeroTwoError) as e:
        call(*args, **kw)
    assert e.value.status == status, str(e.value)
    assert e.value.message in str(e.value)
    return e.value


def per_call(s, n1, n2):
    """Every sample of the current pixel through set_sample_number and
    the gets: (spp, n1) 1D values and (spp, n2, 2) 2D points."""
    spp = s.samples_per_pixel
    v1 = np.zeros((spp, n1), np.float32)
    v2 = np.zeros((spp, n2, 2), np.float32)
    for i in range(spp):
        assert s.set_sample_number(i) is True
        for d in range(n1):
            v1[i, d] = s.get_1d()
        for d in range(n2):
            v2[i, d] = s.get_2d()
    return v1, v2


# ------------------------------------------------------------- options

def test_defaults():
    with Sampler() as s:
        assert s.samples_per_pixel == 16
        assert (s.mode, s.scramble) == ("pixel", "owen")
        assert not s.closed
        assert "spp=16" in repr(s)
    with Sampler(mode="pbrt3") as s:
        assert (s.mode, s.scramble) == ("pbrt3", "xor")
    for name in ("owen", "xor", "none"):
        with Sampler(scramble=name) as s:
            assert s.scramble == name


def test_spp_rounding_warns_once():
    with pytest.warns(zerotwo.ZeroTwoWarning, match="samples_per_pixel 5 .* rounded up to 8") as w:
        s = Sampler(spp=5)
    assert len(w) == 1
    assert s.samples_per_pixel == 8
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert Sampler(spp=8).samples_per_pixel == 8
        raises(E.ERR_INVALID_ARGUMENT, Sampler, spp=5, exact_spp=True)
    assert Sampler(spp=4, exact_spp=True).samples_per_pixel == 4


@pytest.mark.parametrize("kw,status", [
    ({"spp": 0}, E.ERR_INVALID_ARGUMENT),
    ({"spp": -3}, E.ERR_INVALID_ARGUMENT),
    ({"spp": 2 ** 31 + 1}, E.ERR_TOO_LARGE),
    ({"spp": 2 ** 70}, E.ERR_TOO_LARGE),
    ({"spp": -2 ** 70}, E.ERR_INVALID_ARGUMENT),
    ({"mode": "pbrt4"}, E.ERR_INVALID_ARGUMENT),
    ({"mode": 1}, E.ERR_INVALID_ARGUMENT),
    ({"scramble": "sobol"}, E.ERR_INVALID_ARGUMENT),
    ({"mode": "pbrt3", "scramble": "owen"}, E.ERR_UNSUPPORTED),
    ({"mode": "pbrt3", "scramble": "none"}, E.ERR_UNSUPPORTED),
    ({"mode": "pbrt3", "seed": 1}, E.ERR_UNSUPPORTED),
    ({"mode": "pbrt3", "seed": -1}, E.ERR_UNSUPPORTED),
    ({"mode": "pbrt3", "sampled_dimensions": -1}, E.ERR_INVALID_ARGUMENT),
    ({"sampled_dimensions": 2 ** 31}, E.ERR_TOO_LARGE),
    ({"seed": 2 ** 64}, E.ERR_INVALID_ARGUMENT),
])
def test_bad_options(kw, status):
    raises(status, Sampler, **kw)


def test_option_types():
    with pytest.raises(TypeError):
        Sampler(spp=16.0)
    with pytest.raises(TypeError):
        Sampler(seed="7")
    assert Sampler(spp=np.int32(32)).samples_per_pixel == 32


def test_round_count():
    s = Sampler()
    assert [s.round_count(n) for n in (0, 1, 2, 3, 5, 1000, 2 ** 30)] == \
        [0, 1, 2, 4, 8, 1024, 2 ** 30]
    raises(E.ERR_INVALID_ARGUMENT, s.round_count, -1)
    raises(E.ERR_INVALID_ARGUMENT, s.round_count, -2 ** 40)
    raises(E.ERR_TOO_LARGE, s.round_count, 2 ** 30 + 1)
    raises(E.ERR_TOO_LARGE, s.round_count, 2 ** 40)


# --------------------------------------------------------------- arrays

def test_request_errors_change_nothing():
    s = Sampler(spp=16)
    raises(E.ERR_INVALID_ARGUMENT, s.request_1d_array, 3)
    raises(E.ERR_INVALID_ARGUMENT, s.request_2d_array, -2)
    raises(E.ERR_TOO_LARGE, s.request_1d_array, 2 ** 31)
    raises(E.ERR_TOO_LARGE, s.request_2d_array, 2 ** 30 * 4)
    raises(E.ERR_TOO_LARGE, s.request_2d_array, 2 ** 30)   # 16 * 2^30 > 2^32
    with pytest.raises(TypeError):
        s.request_1d_array(2.0)
    s.request_1d_array(4)
    s.request_2d_array(8)
    s.request_1d_array(0)
    s.start_pixel(0, 0)
    raises(E.ERR_BAD_STATE, s.request_1d_array, 4)
    raises(E.ERR_BAD_STATE, s.request_2d_array, 4)
    a = s.get_1d_array(4)
    b = s.get_2d_array(8)
    z = s.get_1d_array(0)
    assert a.shape == (4,) and b.shape == (8, 2) and z.shape == (0,)
    raises(E.ERR_ARRAY_MISMATCH, s.get_1d_array, 4)   # none left
    raises(E.ERR_ARRAY_MISMATCH, s.get_2d_array, 8)


def test_array_size_mismatch_and_bad_out_consume_nothing():
    s = Sampler(spp=4)
    s.request_2d_array(4)
    s.request_1d_array(2)
    s.start_pixel(5, 6)
    e = raises(E.ERR_ARRAY_MISMATCH, s.get_2d_array, 8)
    assert e.function == "zt_get_2d_array"
    raises(E.ERR_ARRAY_MISMATCH, s.get_1d_array, 4)
    raises(E.ERR_INVALID_ARGUMENT, s.get_2d_array, 4, out=np.zeros((4, 2), np.float64))
    raises(E.ERR_INVALID_ARGUMENT, s.get_2d_array, 4, out=np.zeros((8, 2), np.float32))
    raises(E.ERR_INVALID_ARGUMENT, s.get_1d_array, 2, out=np.zeros(3, np.float32))
    raises(E.ERR_ARRAY_MISMATCH, s.get_1d_array, -1)
    raises(E.ERR_TOO_LARGE, s.get_1d_array, 2 ** 31)
    got = s.get_2d_array(4)
    one = s.get_1d_array(2)
    # The same sample again gives the same arrays, now into out=.
    s.set_sample_number(0)
    out2 = np.zeros((4, 2), np.float32)
    out1 = np.zeros(2, np.float32)
    assert s.get_2d_array(4, out=out2) is out2
    assert s.get_1d_array(2, out=out1) is out1
    assert np.array_equal(bits(out2), bits(got)) and np.array_equal(bits(out1), bits(one))


def test_arrays_union_is_a_net():
    # PIXEL mode: the union over the pixel's samples of an n-point array
    # is a (0,2)-sequence prefix of spp*n points (here 16 * 4 = 2^6).
    s = Sampler(spp=16, seed=3)
    s.request_2d_array(4)
    s.start_pixel(-7, 12)
    pts = []
    for i in range(16):
        s.set_sample_number(i)
        pts.append(s.get_2d_array(4))
    pts = np.concatenate(pts).astype(np.float64)
    for a in range(7):
        cell = np.floor(pts[:, 0] * 2 ** a) * 2 ** (6 - a) + np.floor(pts[:, 1] * 2 ** (6 - a))
        assert np.unique(cell).size == 64, a


# ------------------------------------------------------ state, samples

def test_calls_before_start_pixel():
    s = Sampler()
    s.request_1d_array(2)
    for call, args in [(s.get_1d, ()), (s.get_2d, ()), (s.start_next_sample, ()),
                       (s.set_sample_number, (0,)), (s.get_1d_array, (2,)),
                       (s.get_2d_array, (2,)), (s.pixel_1d, (0,)), (s.pixel_2d, (0,))]:
        e = raises(E.ERR_BAD_STATE, call, *args)
        assert e.function.startswith("zt_"), e.function
    s.start_pixel(0, 0)
    assert 0 <= s.get_1d() < 1


def test_start_pixel_coordinates():
    s = Sampler()
    for x, y in [(0, 0), (-1, -1), (2 ** 31 - 1, -2 ** 31)]:
        s.start_pixel(x, y)
        assert 0 <= s.get_1d() < 1
    raises(E.ERR_INVALID_ARGUMENT, s.start_pixel, 2 ** 31, 0)
    raises(E.ERR_INVALID_ARGUMENT, s.start_pixel, 0, -2 ** 31 - 1)
    with pytest.raises(TypeError):
        s.start_pixel(0.5, 0)


def test_sample_loop_and_past_the_end():
    s = Sampler(spp=4)
    s.start_pixel(1, 2)
    seen = 1
    while s.start_next_sample():
        seen += 1
    assert seen == 4
    raises(E.ERR_BAD_STATE, s.get_1d)
    raises(E.ERR_BAD_STATE, s.get_2d)
    assert s.start_next_sample() is False  # stays at the end, no error
    assert s.set_sample_number(4) is False
    raises(E.ERR_BAD_STATE, s.get_1d)
    assert s.set_sample_number(2 ** 80) is False
    raises(E.ERR_BAD_STATE, s.get_2d)
    raises(E.ERR_INVALID_ARGUMENT, s.set_sample_number, -1)
    raises(E.ERR_INVALID_ARGUMENT, s.set_sample_number, -2 ** 64)  # not wrapped to 0
    assert s.set_sample_number(3) is True
    v = s.get_1d()
    assert isinstance(v, float) and 0 <= v < 1
    p = s.get_2d()
    assert isinstance(p, tuple) and len(p) == 2 and all(0 <= c < 1 for c in p)


@pytest.mark.parametrize("kw", [
    {"spp": 32}, {"spp": 16, "scramble": "xor", "seed": 9}, {"spp": 8, "scramble": "none"},
    {"spp": 16, "no_shuffle": True}, {"spp": 64, "seed": 2 ** 64 - 1},
])
def test_pixel_bulk_equals_per_call_pixel_mode(kw):
    s = Sampler(**kw)
    for px, py in [(0, 0), (3, -4), (100, 7)]:
        s.start_pixel(px, py)
        v1, v2 = per_call(s, 6, 6)
        for d in range(6):
            assert np.array_equal(bits(s.pixel_1d(d)), bits(v1[:, d])), (px, py, d)
            assert np.array_equal(bits(s.pixel_2d(d)), bits(v2[:, d])), (px, py, d)
        assert ((v1 >= 0) & (v1 < 1)).all() and ((v2 >= 0) & (v2 < 1)).all()


@pytest.mark.parametrize("kw", [{"spp": 16}, {"spp": 8, "sampled_dimensions": 2},
                                {"spp": 4, "no_shuffle": True}])
def test_pixel_bulk_equals_per_call_pbrt3_mode(kw):
    s = Sampler(mode="pbrt3", **kw)
    dims = kw.get("sampled_dimensions", 4)
    for px, py in [(0, 0), (1, 0), (-2, 5)]:
        s.start_pixel(px, py)
        v1, v2 = per_call(s, dims, dims)
        for d in range(dims):
            assert np.array_equal(bits(s.pixel_1d(d)), bits(v1[:, d]))
            assert np.array_equal(bits(s.pixel_2d(d)), bits(v2[:, d]))
        raises(E.ERR_INVALID_ARGUMENT, s.pixel_1d, dims)
        raises(E.ERR_INVALID_ARGUMENT, s.pixel_2d, dims)
        s.set_sample_number(s.samples_per_pixel)  # counters reset for the next pixel


def test_pixel_bulk_out_and_errors():
    s = Sampler(spp=8)
    s.start_pixel(2, 2)
    want1, want2 = s.pixel_1d(3), s.pixel_2d(1)
    assert want1.shape == (8,) and want1.dtype == np.float32
    assert want2.shape == (8, 2) and want2.dtype == np.float32
    o1, o2 = np.zeros(8, np.float32), np.zeros((8, 2), np.float32)
    assert s.pixel_1d(3, out=o1) is o1 and s.pixel_2d(1, out=o2) is o2
    assert np.array_equal(bits(o1), bits(want1)) and np.array_equal(bits(o2), bits(want2))
    raises(E.ERR_INVALID_ARGUMENT, s.pixel_1d, -1)
    raises(E.ERR_INVALID_ARGUMENT, s.pixel_2d, -1)
    raises(E.ERR_TOO_LARGE, s.pixel_1d, 2 ** 31)
    raises(E.ERR_INVALID_ARGUMENT, s.pixel_1d, 0, out=np.zeros(16, np.float32))
    raises(E.ERR_INVALID_ARGUMENT, s.pixel_2d, 0, out=np.zeros(8, np.float32))
    raises(E.ERR_INVALID_ARGUMENT, s.pixel_2d, 0, out=np.zeros((8, 2), np.float64))
    # The sample cursor did not move: sample 0's dimension 0 is still next.
    assert s.get_1d() == s.pixel_1d(0)[0]


def test_random_access_and_render_order_do_not_matter():
    a = Sampler(spp=16, seed=11)
    a.start_pixel(9, 9)
    ref1, ref2 = per_call(a, 3, 3)
    b = Sampler(spp=16, seed=11)
    for p in [(0, 0), (8, 9), (9, 8)]:  # other pixels first
        b.start_pixel(*p)
        b.get_2d()
    b.start_pixel(9, 9)
    for i in [15, 0, 7, 3, 12]:
        b.set_sample_number(i)
        assert [b.get_1d() for _ in range(3)] == ref1[i].tolist()
        assert [b.get_2d() for _ in range(3)] == [tuple(p) for p in ref2[i].tolist()]


def test_clone_pixel_mode_equals_a_fresh_sampler():
    s = Sampler(spp=16, seed=1)
    s.request_2d_array(2)
    s.start_pixel(4, 4)
    before = s.pixel_2d(0)
    c = s.clone(77)
    assert c is not s and c.samples_per_pixel == 16
    assert (c.mode, c.scramble) == ("pixel", "owen")
    fresh = Sampler(spp=16, seed=77)
    fresh.request_2d_array(2)
    fresh.start_pixel(4, 4)
    assert np.array_equal(bits(c.pixel_2d(0)), bits(fresh.pixel_2d(0)))
    assert np.array_equal(bits(c.get_2d_array(2)), bits(fresh.get_2d_array(2)))
    assert not np.array_equal(c.pixel_2d(0), before)
    assert np.array_equal(bits(s.pixel_2d(0)), bits(before))  # s untouched
    c.close()
    assert s.get_2d() == tuple(before[0].tolist())
    raises(E.ERR_INVALID_ARGUMENT, s.clone, 2 ** 64)
    with pytest.raises(TypeError):
        s.clone(1.5)


def test_clone_pbrt3_takes_the_seed_as_int32():
    s = Sampler(mode="pbrt3", spp=8)

    def first(seed):
        c = s.clone(seed)
        c.start_pixel(0, 0)
        v = c.pixel_2d(0).tolist(), [c.get_1d() for _ in range(6)]
        c.close()
        return v
    assert first(5) == first(5 + 2 ** 32)
    assert first(-1) == first(2 ** 32 - 1) == first(2 ** 64 - 1)
    assert first(5) != first(6)


def test_modes_and_flags_change_the_values():
    def pts(**kw):
        with Sampler(spp=16, **kw) as s:
            s.start_pixel(1, 1)
            return s.pixel_2d(2).tobytes()
    variants = [pts(), pts(seed=1), pts(scramble="xor"), pts(scramble="none"),
                pts(no_shuffle=True), pts(mode="pbrt3")]
    assert len(set(variants)) == len(variants)


def test_fallback_x_first_swaps_the_rng_fallback():
    def fallback(flag):
        s = Sampler(mode="pbrt3", spp=4, sampled_dimensions=1, fallback_x_first=flag)
        s.start_pixel(0, 0)
        s.get_2d()
        return s.get_2d()  # past the sampled dimensions: two RNG draws
    (ax, ay), (bx, by) = fallback(False), fallback(True)
    assert (ax, ay) == (by, bx)


# ------------------------------------------------------------ lifetime

def test_close_is_idempotent_and_everything_then_raises():
    s = Sampler()
    s.close()
    s.close()
    assert s.closed and "closed" in repr(s)
    for call, args in [(s.get_1d, ()), (s.get_2d, ()), (s.start_next_sample, ()),
                       (s.set_sample_number, (0,)), (s.get_1d_array, (1,)),
                       (s.get_2d_array, (1,)), (s.pixel_1d, (0,)), (s.pixel_2d, (0,)),
                       (s.start_pixel, (0, 0)), (s.request_1d_array, (1,)),
                       (s.request_2d_array, (1,)), (s.round_count, (3,)), (s.clone, (1,)),
                       (getattr, (s, "samples_per_pixel")), (s.__enter__, ())]:
        e = raises(E.ERR_BAD_STATE, call, *args)
        assert "closed" in str(e)


def test_context_manager_closes_even_on_error():
    with Sampler() as s:
        assert not s.closed
    assert s.closed
    with pytest.raises(ZeroTwoError):
        with Sampler() as t:
            t.get_1d()  # before start_pixel
    assert t.closed


def test_many_samplers_are_freed():
    # Creation and garbage collection of many handles (also via clone):
    # __del__ frees them; nothing accumulates in the bindings.
    import gc
    for i in range(2000):
        s = Sampler(spp=4, seed=i)
        c = s.clone(i + 1)
        s.start_pixel(i, i)
        del s, c
    gc.collect()


def test_stateless_calls_equal_the_sequential_ones():
    # zt_sample_1d / zt_sample_2d through the Sampler: the value of a
    # (pixel, sample, dimension), bit-equal to the sequential gets.
    with zerotwo.Sampler(spp=16, seed=3) as s, zerotwo.Sampler(spp=16, seed=3) as w:
        assert s.sample_number == -1
        s.start_pixel(2, 5)
        assert s.sample_number == 0
        for index in (0, 7, 15):
            w.start_pixel(-4, 9)
            w.set_sample_number(index)
            ones = [w.get_1d() for _ in range(3)]
            twos = [w.get_2d() for _ in range(3)]
            for d in range(3):
                assert s.sample_1d(-4, 9, index, d) == ones[d]
                assert s.sample_2d(-4, 9, index, d) == twos[d]
        assert s.sample_number == 0  # s did not move
        with pytest.raises(zerotwo.ZeroTwoError) as e:
            s.sample_2d(0, 0, 16, 0)
        assert e.value.status == zerotwo.ERR_TOO_LARGE
        with pytest.raises(zerotwo.ZeroTwoError) as e:
            s.sample_1d(0, 0, -1, 0)
        assert e.value.status == zerotwo.ERR_INVALID_ARGUMENT
    with zerotwo.Sampler(spp=16, mode="pbrt3") as p:
        p.start_pixel(0, 0)
        with pytest.raises(zerotwo.ZeroTwoError) as e:
            p.sample_1d(0, 0, 0, 0)
        assert e.value.status == zerotwo.ERR_UNSUPPORTED
