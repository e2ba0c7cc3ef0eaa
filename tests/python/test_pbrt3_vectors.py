"""PBRT3 mode from Python reproduces the eight pbrt-v3 streams of
tests/vectors/pbrt3/ exactly (the format and the driving loop are those of
tests/vectors/pbrt3/README.md and tests/pbrt3_stream.c)."""
import glob
import os

import pytest

import zerotwo
from zerotwo import ZeroTwoError

from helpers import VECTORS, f32, f32_bits

FILES = sorted(glob.glob(os.path.join(VECTORS, "*.txt")))


def parse_args(argv):
    a = {"spp": 16, "dims": 4, "seed": None, "a1": [], "a2": [], "ops": "c",
         "pixels": 1, "final_next": True, "rev": False}
    i = 0
    while i < len(argv):
        k = argv[i]
        if k == "--no-final-next":
            a["final_next"] = False
            i += 1
            continue
        v = argv[i + 1]
        i += 2
        if k in ("--spp", "--dims", "--seed", "--pixels"):
            a[k[2:]] = int(v)
        elif k in ("--a1", "--a2"):
            a[k[2:]] = [int(x) for x in v.split(",")]
        elif k == "--ops":
            a["ops"] = v
        elif k == "--order":
            assert v == "rev"
            a["rev"] = True
        else:
            raise AssertionError("unknown argument %s" % k)
    return a


def hexs(v):
    return "%08x" % f32_bits(v)


def array_text(get, n, width):
    """pbrt3_stream's output for one array op: `null` when no array is
    left (ARRAY_MISMATCH) or for a zero-length one."""
    try:
        v = get(n)
    except ZeroTwoError as e:
        assert e.status == zerotwo.ERR_ARRAY_MISMATCH, e
        return " null"
    if n == 0:
        assert len(v) == 0
        return " null"
    flat = v.reshape(-1).tolist() if hasattr(v, "reshape") else list(v)
    assert len(flat) == n * width
    return " [" + "".join(" " + hexs(x) for x in flat) + " ]"


def drive(a, fallback_x_first):
    def make():
        return zerotwo.Sampler(spp=a["spp"], mode="pbrt3", sampled_dimensions=a["dims"],
                               fallback_x_first=fallback_x_first)
    if a["spp"] & (a["spp"] - 1):  # file 04: spp 6, rounded up with a warning
        with pytest.warns(zerotwo.ZeroTwoWarning, match="rounded up to"):
            proto = make()
    else:
        proto = make()
    for n in a["a1"]:
        proto.request_1d_array(proto.round_count(n))
    for n in a["a2"]:
        proto.request_2d_array(proto.round_count(n))
    a1 = [proto.round_count(n) for n in a["a1"]]
    a2 = [proto.round_count(n) for n in a["a2"]]
    s = proto.clone(a["seed"]) if a["seed"] is not None else proto
    spp = s.samples_per_pixel
    lines = ["spp %d" % spp]
    for i in range(a["pixels"]):
        px, py = i % 16, i // 16
        s.start_pixel(px, py)
        for k in range(spp):
            index = spp - 1 - k if a["rev"] else k
            if a["rev"]:
                assert s.set_sample_number(index) is True
            line = "%d %d %d" % (px, py, index)
            c1 = c2 = 0
            for op in a["ops"]:
                if op == "1":
                    line += " " + hexs(s.get_1d())
                elif op == "2":
                    x, y = s.get_2d()
                    line += " %s %s" % (hexs(x), hexs(y))
                elif op == "c":
                    x, y = s.get_2d()
                    # pFilm = float(pixel) + Get2D(), added in float
                    line += " %s %s" % (hexs(f32(px + x)), hexs(f32(py + y)))
                    line += " " + hexs(s.get_1d())
                    x, y = s.get_2d()
                    line += " %s %s" % (hexs(x), hexs(y))
                elif op == "a":
                    line += array_text(s.get_1d_array, a1[c1] if c1 < len(a1) else 0, 1)
                    c1 += 1
                elif op == "b":
                    line += array_text(s.get_2d_array, a2[c2] if c2 < len(a2) else 0, 2)
                    c2 += 1
                else:
                    raise AssertionError(op)
            lines.append(line)
            if not a["rev"] and (a["final_next"] or k + 1 < spp):
                assert s.start_next_sample() is (k + 1 < spp)
    s.close()
    proto.close()
    return lines


def test_all_eight_streams_are_here():
    assert [os.path.basename(f) for f in FILES] == ["%02d.txt" % i for i in range(1, 9)]


@pytest.mark.parametrize("path", FILES, ids=os.path.basename)
def test_stream(path):
    with open(path) as f:
        head, *body = f.read().splitlines()
    args = head.split("args: ", 1)[1].split()
    clang = "harness_clang" in head
    got = drive(parse_args(args), fallback_x_first=clang)
    assert len(got) == len(body)
    for n, (g, w) in enumerate(zip(got, body), start=2):
        assert g == w, "%s line %d" % (os.path.basename(path), n)


def test_stream_08_needs_the_clang_fallback():
    path = os.path.join(VECTORS, "08.txt")
    with open(path) as f:
        head, *body = f.read().splitlines()
    got = drive(parse_args(head.split("args: ", 1)[1].split()), fallback_x_first=False)
    assert got != body
