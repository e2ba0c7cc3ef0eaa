"""van_der_corput, sobol02, sobol02_owen and the _u32 forms: against a
pure-Python Gray-code reference, bit for bit, plus their errors."""
import array

import numpy as np
import pytest

import zerotwo
from zerotwo import ZeroTwoError

from helpers import SOBOL1, VDC, gray_code_u32, pbrt_float

SCRAMBLES = [0, 1, 0x12345678, 0x80000000, 0xFFFFFFFF]


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float32).view(np.uint32)


@pytest.mark.parametrize("scramble", SCRAMBLES)
def test_van_der_corput_u32_equals_reference(scramble):
    n = 300
    want = gray_code_u32(VDC, n, scramble)
    got = zerotwo.van_der_corput_u32(n, scramble)
    assert got.dtype == np.uint32 and got.shape == (n,)
    assert got.tolist() == want


@pytest.mark.parametrize("sx,sy", [(0, 0), (1, 2), (0xFFFFFFFF, 0xDEADBEEF), (0x80000000, 7)])
def test_sobol02_u32_equals_reference(sx, sy):
    n = 300
    got = zerotwo.sobol02_u32(n, sx, sy)
    assert got.dtype == np.uint32 and got.shape == (n, 2)
    assert got[:, 0].tolist() == gray_code_u32(VDC, n, sx)
    assert got[:, 1].tolist() == gray_code_u32(SOBOL1, n, sy)


@pytest.mark.parametrize("scramble", SCRAMBLES)
def test_van_der_corput_floats_are_pbrts_conversion(scramble):
    n = 257
    got = zerotwo.van_der_corput(n, scramble)
    assert got.dtype == np.float32 and got.shape == (n,)
    want = np.array([pbrt_float(u) for u in gray_code_u32(VDC, n, scramble)], np.float32)
    assert np.array_equal(bits(got), bits(want))
    assert ((got >= 0) & (got < 1)).all()


@pytest.mark.parametrize("sx,sy", [(0, 0), (0xFFFFFFFF, 0xFFFFFFFF), (3, 0x7FFFFFFF)])
def test_sobol02_floats_are_pbrts_conversion(sx, sy):
    n = 129
    got = zerotwo.sobol02(n, sx, sy)
    assert got.dtype == np.float32 and got.shape == (n, 2)
    u = zerotwo.sobol02_u32(n, sx, sy)
    want = np.array([[pbrt_float(a), pbrt_float(b)] for a, b in u.tolist()], np.float32)
    assert np.array_equal(bits(got), bits(want))
    assert ((got >= 0) & (got < 1)).all()


def test_sobol02_first_points():
    assert zerotwo.sobol02(4).tolist() == [[0, 0], [0.5, 0.5], [0.75, 0.25], [0.25, 0.75]]
    assert zerotwo.van_der_corput(4).tolist() == [0, 0.5, 0.75, 0.25]


def is_net(pts, m):
    """Every elementary interval of area 2^-m holds exactly one point
    (exact: the floats are multiples of 2^-24 and m <= 24)."""
    x = pts[:, 0].astype(np.float64)
    y = pts[:, 1].astype(np.float64)
    for a in range(m + 1):
        cell = np.floor(x * 2 ** a).astype(np.int64) * (1 << (m - a)) + \
            np.floor(y * 2 ** (m - a)).astype(np.int64)
        if np.unique(cell).size != 1 << m:
            return False
    return True


@pytest.mark.parametrize("seed", [0, 1, 2 ** 63, 2 ** 64 - 1, -1])
def test_sobol02_owen_blocks_are_nets(seed):
    pts = zerotwo.sobol02_owen(1 << 10, seed)
    assert pts.dtype == np.float32 and pts.shape == (1024, 2)
    assert ((pts >= 0) & (pts < 1)).all()
    assert np.array_equal(pts * 2.0 ** 24, np.floor(pts * 2.0 ** 24))
    for m in (1, 4, 7, 10):
        for b in range(0, 1024, 1 << m):
            assert is_net(pts[b:b + (1 << m)], m), (seed, m, b)


def test_sobol02_owen_seeds():
    a = zerotwo.sobol02_owen(64, 5)
    assert np.array_equal(bits(a), bits(zerotwo.sobol02_owen(64, 5)))
    assert not np.array_equal(a, zerotwo.sobol02_owen(64, 6))
    # Negative seeds are their two's complement.
    assert np.array_equal(bits(zerotwo.sobol02_owen(64, -1)),
                          bits(zerotwo.sobol02_owen(64, 2 ** 64 - 1)))
    # A prefix is the same points as the longer call's first ones.
    assert np.array_equal(bits(zerotwo.sobol02_owen(1000, 9)[:37]), bits(zerotwo.sobol02_owen(37, 9)))


def test_plain_sobol_is_a_net():
    for sx, sy in [(0, 0), (0xA5A5A5A5, 0x5A5A5A5A)]:
        pts = zerotwo.sobol02(1 << 8, sx, sy)
        assert is_net(pts, 8)


@pytest.mark.parametrize("fn,args,shape", [
    (zerotwo.van_der_corput, (3,), (50,)),
    (zerotwo.sobol02, (3, 4), (50, 2)),
    (zerotwo.sobol02_owen, (3,), (50, 2)),
])
def test_out_is_filled_in_place(fn, args, shape):
    want = fn(50, *args)
    out = np.full(shape, np.nan, np.float32)
    got = fn(50, *args, out=out)
    assert got is out
    assert np.array_equal(bits(out), bits(want))
    flat = np.zeros(int(np.prod(shape)), np.float32)  # flat is accepted too
    assert fn(50, *args, out=flat) is flat
    assert np.array_equal(bits(flat), bits(want).ravel())
    buf = array.array("f", bytes(4 * flat.size))  # any float32 buffer
    assert fn(50, *args, out=buf) is buf
    assert buf.tobytes() == want.tobytes()


def test_u32_out():
    out = np.zeros((20, 2), np.uint32)
    assert zerotwo.sobol02_u32(20, 1, 2, out=out) is out
    assert out.tolist() == zerotwo.sobol02_u32(20, 1, 2).tolist()
    out1 = array.array("I", bytes(80))
    zerotwo.van_der_corput_u32(20, 9, out=out1)
    assert list(out1) == zerotwo.van_der_corput_u32(20, 9).tolist()
    with pytest.raises(ZeroTwoError):
        zerotwo.van_der_corput_u32(20, 9, out=np.zeros(20, np.float32))


def test_zero_points():
    for fn in (zerotwo.van_der_corput, zerotwo.sobol02, zerotwo.van_der_corput_u32,
               zerotwo.sobol02_u32):
        assert len(fn(0)) == 0
    assert zerotwo.sobol02_owen(0, 1).shape == (0, 2)
    assert zerotwo.sobol02(0, out=np.zeros((0, 2), np.float32)).shape == (0, 2)


@pytest.mark.parametrize("bad,status", [
    (np.zeros(50, np.float64), zerotwo.ERR_INVALID_ARGUMENT),      # dtype
    (np.zeros(49, np.float32), zerotwo.ERR_INVALID_ARGUMENT),      # size
    (np.zeros(51, np.float32), zerotwo.ERR_INVALID_ARGUMENT),      # size
    (np.zeros((25, 2), np.float32), zerotwo.ERR_INVALID_ARGUMENT),  # shape
    (np.zeros(100, np.float32)[::2], zerotwo.ERR_INVALID_ARGUMENT),  # strided
    ([0.0] * 50, zerotwo.ERR_INVALID_ARGUMENT),                     # not a buffer
    (bytearray(200), zerotwo.ERR_INVALID_ARGUMENT),                 # bytes, not floats
])
def test_bad_out_1d(bad, status):
    with pytest.raises(ZeroTwoError) as e:
        zerotwo.van_der_corput(50, out=bad)
    assert e.value.status == status and e.value.function == "van_der_corput"


def test_bad_out_2d_and_read_only():
    ro = np.zeros((8, 2), np.float32)
    ro.flags.writeable = False
    for bad in (ro, np.zeros((2, 8), np.float32), np.zeros((8, 2), np.float32).T,
                np.zeros((8, 3), np.float32)[:, :2]):
        with pytest.raises(ZeroTwoError) as e:
            zerotwo.sobol02(8, out=bad)
        assert e.value.status == zerotwo.ERR_INVALID_ARGUMENT
    assert not ro.any()


@pytest.mark.parametrize("call,status", [
    (lambda: zerotwo.van_der_corput(-1), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.van_der_corput(2 ** 32), zerotwo.ERR_TOO_LARGE),
    (lambda: zerotwo.van_der_corput(4, -1), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.van_der_corput(4, 2 ** 32), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.sobol02(-5), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.sobol02(4, 0, 2 ** 32), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.sobol02(4, -1, 0), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.sobol02_owen(2 ** 33, 0), zerotwo.ERR_TOO_LARGE),
    (lambda: zerotwo.sobol02_owen(4, 2 ** 64), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.sobol02_owen(4, -2 ** 63 - 1), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.sobol02_u32(-1), zerotwo.ERR_INVALID_ARGUMENT),
    (lambda: zerotwo.van_der_corput_u32(2 ** 40), zerotwo.ERR_TOO_LARGE),
])
def test_bad_arguments(call, status):
    with pytest.raises(ZeroTwoError) as e:
        call()
    assert e.value.status == status


def test_non_integers_are_type_errors():
    with pytest.raises(TypeError):
        zerotwo.van_der_corput(4.0)
    with pytest.raises(TypeError):
        zerotwo.sobol02_owen(4, "seed")
    # numpy integers are integers
    assert zerotwo.sobol02(np.int64(4), np.uint32(1)).shape == (4, 2)
