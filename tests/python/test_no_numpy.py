"""Without numpy (blocked for real in a fresh interpreter: sys.modules
['numpy'] = None makes `import numpy` fail) everything works and bulk calls
return array.array('f') (flattened) with the same bytes as the numpy
results here."""
import json

import numpy as np

import zerotwo

from helpers import BINDINGS, run_python

# Computes the same calls in both worlds; prints {name: hex of the bytes}.
SCRIPT = r'''
import array, json, sys
NO_NUMPY = %(no_numpy)r
if NO_NUMPY:
    sys.modules["numpy"] = None
import zerotwo
assert zerotwo.HAVE_NUMPY is (not NO_NUMPY), zerotwo.HAVE_NUMPY
r = {}
def put(name, v, kind="f", n=None):
    if NO_NUMPY:
        assert type(v) is array.array and v.typecode == kind, (name, type(v))
        if n is not None:
            assert len(v) == n, (name, len(v), n)
    r[name] = v.tobytes().hex()
put("vdc", zerotwo.van_der_corput(37, 5), n=37)
put("sobol", zerotwo.sobol02(37, 1, 2), n=74)
put("owen", zerotwo.sobol02_owen(100, 9), n=200)
put("vdc_u32", zerotwo.van_der_corput_u32(16, 3), "I", 16)
put("sobol_u32", zerotwo.sobol02_u32(16, 3, 4), "I", 32)
out = array.array("f", bytes(4 * 74))
assert zerotwo.sobol02(37, 1, 2, out=out) is out
put("sobol_out", out, n=74)
try:
    zerotwo.sobol02(37, out=array.array("f", bytes(4 * 73)))
    raise SystemExit("short out accepted")
except zerotwo.ZeroTwoError as e:
    assert e.status == zerotwo.ERR_INVALID_ARGUMENT
try:
    zerotwo.van_der_corput(4, out=array.array("d", bytes(32)))
    raise SystemExit("double out accepted")
except zerotwo.ZeroTwoError as e:
    assert e.status == zerotwo.ERR_INVALID_ARGUMENT
for mode in ("pixel", "pbrt3"):
    with zerotwo.Sampler(spp=8, mode=mode) as s:
        s.request_1d_array(4)
        s.request_2d_array(2)
        s.start_pixel(3, -1)
        put(mode + "_p1", s.pixel_1d(1), n=8)
        put(mode + "_p2", s.pixel_2d(0), n=16)
        put(mode + "_a1", s.get_1d_array(4), n=4)
        put(mode + "_a2", s.get_2d_array(2), n=4)
        put(mode + "_g", array.array("f", [s.get_1d(), *s.get_2d()]), n=3)
        s.set_sample_number(1)
        o = array.array("f", bytes(16))
        assert s.get_1d_array(4, out=o) is o
        put(mode + "_a1_s1", o, n=4)
        o = array.array("f", bytes(64))
        assert s.pixel_2d(1, out=o) is o
        put(mode + "_p2_out", o, n=16)
        # flattened without numpy: 2 points are 4 floats
        assert len(s.get_2d_array(2)) == (4 if NO_NUMPY else 2)
print(json.dumps(r))
'''


def run(no_numpy):
    rc, out, err = run_python(SCRIPT % {"no_numpy": no_numpy}, env={"PYTHONPATH": BINDINGS})
    assert rc == 0, err
    return json.loads(out)


def test_numpy_is_really_blocked():
    rc, out, err = run_python("import sys; sys.modules['numpy'] = None\n"
                              "import zerotwo, array\n"
                              "print(zerotwo.HAVE_NUMPY, type(zerotwo.sobol02(2)).__name__)\n"
                              "import numpy\n", env={"PYTHONPATH": BINDINGS})
    assert out.split() == ["False", "array"]
    assert rc != 0 and ("ModuleNotFoundError" in err or "ImportError" in err)


def test_no_numpy_results_equal_numpy_results():
    without, with_np = run(True), run(False)
    assert sorted(without) == sorted(with_np)
    for k in with_np:
        assert without[k] == with_np[k], k


def test_numpy_results_match_this_process():
    # And the subprocess's numpy results are the ones computed here.
    r = run(False)
    assert r["owen"] == zerotwo.sobol02_owen(100, 9).tobytes().hex()
    assert r["vdc"] == zerotwo.van_der_corput(37, 5).tobytes().hex()
    assert np.frombuffer(bytes.fromhex(r["sobol"]), np.float32).reshape(37, 2).tolist() == \
        zerotwo.sobol02(37, 1, 2).tolist()
