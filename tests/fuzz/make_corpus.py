#!/usr/bin/env python3
"""make_corpus.py - write the seed corpus of tests/fuzz/fuzz_api.c.

The fuzz input is a little program; this file is its assembler, and so
the reference for the byte encoding (keep it in step with fuzz_api.c):

  input   := options op*
  options := 0x00                      (zt_sampler_create(NULL, ...))
           | form(!=0) present:u16 field*   (fields whose bit is set, in order)
     bit 0 mode:gi32  1 scramble+1:gi32  2 sampled_dimensions:gi32
         3 flags:gi32 4 reserved:gi32    5 spp:gi64  6 seed:gi64
         7 log callback (no bytes)       8 struct_size: c:u8 (index into
           size_choices, else odd c: u16, even c: u32)
         9 spp = 2^(u8 % 32)            10 mode = PBRT3 (no bytes)
        11 one nonzero byte past sizeof: pos:u16 value:u8
  gi32    := u8 < 0x80: that value | 0x80+k: 2^k | 0xa0+k: 2^k+1 |
             0xc0+k: 2^k-1 | 0xe0 INT32_MIN | 0xe1 INT32_MAX | 0xe2 -1 |
             0xe3 n:u8 -> -n | 0xe4.. : raw u32 (little-endian)
  gi64    := u8 < 0x80: value | 0x80+k: 2^k (k < 64) | 0xc0+k: 2^(k+1)-1 |
             0xe0 INT64_MIN | 0xe1 INT64_MAX | 0xe2 -1 | 0xe3 2^(s&63)+1 |
             0xe4 k:u8 -> 2^k+1 | 0xe5 k:u8 -> 2^k-1 | 0xe6.. raw u64
  op      := u8 % 20: 0 req1d n:gi32, 1 req2d n:gi32, 2 start x:gi32 y:gi32,
             3 next, 4 set i:gi64 inside:u8, 5/6 get1d verify:u8,
             7/8 get2d verify:u8, 9/10 get1d/2d array how:u8 [n:gi32 when
             how&3 == 0], 11/12 pixel_1d/2d sel:u8 (dim:gi32 | dim:u8)
             give:u8, 13 clone seed:gi64 how:u8 hi:u8 (how: 1 out NULL,
             2 source NULL, 4 keep the originals (twin walk of 1 + how>>5
             steps), 8 check the clone at once; hi: PBRT3's twin gets
             seed ^ hi << 32), 14 query n:gi32 st:u32, 15 walk g1:u8 g2:u8,
             16 destroy+create options, 17 call on NULL n:gi32 which:u8,
             18 stateless how:u8 n:u12 sx:gi32 sy:gi32 seed:gi64,
             19 more: sub:u8 % 4:
               0/1 sample_1d/2d how:u8 query (how: 1 2D, 2 the next
                   sequential value, 0x1c all set: out NULL, 0x60 clear:
                   compared with a fresh sampler)
               2   sample_*_many how:u8 n:u8 (% 41) query*n (how: 1 2D,
                   (how >> 1) & 7 = 1..5: x, y, index, dim or out NULL)
               3   stateless at huge n (one per input) how:u8 (% 5: vdc,
                   sobol, vdc_u32, sobol_u32, owen) k:u8 (n = 2^32-1-(k&15))
                   sx:gi32 sy:gi32 seed:gi64
  query   := sel:u8 x (sel&1: gi32, else u8 % 8 - 4) y (sel&2: the same)
             index (sel&4: gi64, else u32 % spp) dim (sel&8: gi32, else u8 % 40)
  Reading past the end gives zero bytes.

Run: python3 tests/fuzz/make_corpus.py tests/fuzz/corpus
"""
import os
import struct
import sys

SIZE_CHOICES = [0, 1, 4, 7, 8, 11, 12, 16, 20, 24, 28, 32, 36, 40, 48, 56, 63,
                64, 65, 72, 80, 128, 4095, 4096, 4097, 65536, 0x80000000,
                0xffffffff]
I32_MIN, I32_MAX = -2**31, 2**31 - 1


def gi32(v):
    if 0 <= v < 0x80:
        return bytes([v])
    u = v & 0xffffffff
    for k in range(32):
        if u == 1 << k:
            return bytes([0x80 + k])
        if u == ((1 << k) + 1) & 0xffffffff:
            return bytes([0xa0 + k])
        if u == ((1 << k) - 1) & 0xffffffff:
            return bytes([0xc0 + k])
    if v == I32_MIN:
        return b"\xe0"
    if v == I32_MAX:
        return b"\xe1"
    if v == -1:
        return b"\xe2"
    return b"\xff" + struct.pack("<I", u)


def gi64(v):
    if 0 <= v < 0x80:
        return bytes([v])
    u = v & (2**64 - 1)
    for k in range(64):
        if u == 1 << k:
            return bytes([0x80 + k])
    for k in range(32):
        if u == (2 << k) - 1:
            return bytes([0xc0 + k])
    if u == 2**63:
        return b"\xe0"
    if v == 2**63 - 1:
        return b"\xe1"
    if v == -1:
        return b"\xe2"
    return b"\xff" + struct.pack("<Q", u)


def options(mode=None, scramble=None, dims=None, flags=None, reserved=None,
            spp=None, seed=None, log=False, size=None, extra=None):
    present, body = 0, b""
    if mode is not None:
        present |= 1; body += gi32(mode)
    if scramble is not None:
        present |= 2; body += gi32(scramble + 1)
    if dims is not None:
        present |= 4; body += gi32(dims)
    if flags is not None:
        present |= 8; body += gi32(flags)
    if reserved is not None:
        present |= 16; body += gi32(reserved)
    if spp is not None:
        present |= 32; body += gi64(spp)
    if seed is not None:
        present |= 64; body += gi64(seed)
    if log:
        present |= 128
    if size is not None:
        present |= 256
        if size in SIZE_CHOICES:
            body += bytes([SIZE_CHOICES.index(size)])
        else:
            body += bytes([0xff]) + struct.pack("<H", size)  # odd: u16
    if extra is not None:
        present |= 2048; body += struct.pack("<HB", extra[0], extra[1])
    return b"\x01" + struct.pack("<H", present) + body


NULL_OPTIONS = b"\x00"
PIXEL, PBRT3 = 0, 1
OWEN, XOR, NONE = 0, 1, 2


def req1(n): return b"\x00" + gi32(n)
def req2(n): return b"\x01" + gi32(n)
def start(x, y): return b"\x02" + gi32(x) + gi32(y)
def nxt(): return b"\x03"
def setn(i, inside=0): return b"\x04" + gi64(i) + bytes([inside])
def get1(verify=True): return b"\x05" + bytes([0 if verify else 1])
def get2(verify=True): return b"\x07" + bytes([0 if verify else 1])
def arr1(n=None): return b"\x09" + (b"\x01" if n is None else b"\x00" + gi32(n))
def arr2(n=None): return b"\x0a" + (b"\x01" if n is None else b"\x00" + gi32(n))
def pix1(d, give=True): return b"\x0b" + b"\x01" + gi32(d) + bytes([1 if give else 0])
def pix2(d, give=True): return b"\x0c" + b"\x01" + gi32(d) + bytes([1 if give else 0])
def clone(seed, how=0, hi=0): return b"\x0d" + gi64(seed) + bytes([how, hi])
def query(n, st): return b"\x0e" + gi32(n) + struct.pack("<i", st)
def walk(g1, g2): return b"\x0f" + bytes([g1, g2])
def create(opts): return b"\x10" + opts
def null(n, which): return b"\x11" + gi32(n) + bytes([which])
def stateless(kind, n, sx, sy, seed, null_out=False):
    return (b"\x12" + bytes([kind | (0x10 if null_out else 0), n & 0xff, n >> 8])
            + gi32(sx) + gi32(sy) + gi64(seed))

def q(x=0, y=0, index=0, dim=0):
    # small values through the u8 / u32 forms, others through gi32 / gi64
    sel, body = 0, b""
    if -4 <= x < 4: body += bytes([x + 4])
    else: sel |= 1; body += gi32(x)
    if -4 <= y < 4: body += bytes([y + 4])
    else: sel |= 2; body += gi32(y)
    if 0 <= index < 2**31: body += struct.pack("<I", index)  # % spp
    else: sel |= 4; body += gi64(index)
    if 0 <= dim < 40: body += bytes([dim])
    else: sel |= 8; body += gi32(dim)
    return bytes([sel]) + body
def sample(kind, query=None, nxt=False, null_out=False):
    how = (1 if kind == 2 else 0) | (2 if nxt else 0) | (0x1c if null_out else 0)
    return b"\x13\x00" + bytes([how]) + (query or q())
def sample_many(kind, queries, null_which=0):
    how = (1 if kind == 2 else 0) | (null_which << 1)
    return b"\x13\x02" + bytes([how, len(queries)]) + b"".join(queries)
def huge(fn, k, sx=0, sy=0, seed=0):
    return b"\x13\x03" + bytes([fn, k]) + gi32(sx) + gi32(sy) + gi64(seed)


SEEDS = {
    "defaults-walk": NULL_OPTIONS + start(0, 0) + walk(3, 3) + pix1(0) + pix2(1),
    "pixel-arrays": options(spp=16, seed=7) + req1(4) + req2(8) + req1(0) + start(3, -5)
        + get1() + get2() + arr1() + arr2() + arr1() + walk(2, 2)
        + pix1(0) + pix2(0) + setn(5) + get1() + get2() + arr1(8) + arr1(4),
    "pbrt3-arrays-clone": options(mode=PBRT3, spp=16, dims=4, log=True) + req1(2) + req2(4)
        + start(1, 2) + walk(5, 5) + clone(3) + start(2, 2) + walk(6, 6) + pix1(3) + pix2(4)
        + clone(-1) + start(-1, -1) + get1() + get2(),
    "pixel-spp-2^31": options(spp=2**31, scramble=XOR) + req2(2) + req2(4) + req1(2)
        + start(I32_MIN, I32_MAX) + setn(2**31 - 1) + get1() + get2() + arr2() + arr1()
        + setn(2**31) + get1() + setn(2**31 - 2) + get2(),
    "bad-order": options(spp=4) + get1() + get2() + arr1(4) + nxt() + setn(0) + pix1(0)
        + req2(2) + start(0, 0) + req2(2) + arr2(4) + arr2(2) + arr2(2) + setn(-1) + get1()
        + setn(3) + nxt() + nxt() + get1() + arr2(2) + setn(2**62) + get2() + setn(0) + get2(),
    "struct-sizes": options(size=8) + create(options(size=24, spp=5, log=True))
        + create(options(size=4097)) + create(options(size=64, extra=(3, 9)))
        + create(options(size=4096, spp=7, log=True)) + start(0, 0) + get1()
        + create(options(size=0)) + create(options(size=0xffffffff)),
    "stateless": stateless(0, 4095, 0xffffffff, 0, 0) + stateless(1, 4095, 0xffffffff, 0xffffffff, 0)
        + stateless(2, 256, 0, 0, 2**64 - 1) + stateless(0, 0, 0, 0, 0, True)
        + stateless(1, 3, 0, 0, 0, True) + stateless(2, 77, 0, 0, 0),
    "pbrt3-fallback": options(mode=PBRT3, spp=3, dims=0, flags=4, log=True) + req1(0) + req2(0)
        + start(0, 0) + get1() + get2() + arr1(0) + arr2(0) + walk(3, 3) + pix1(0),
    "failed-create-null": options(mode=7) + null(4, 0) + null(0, 2) + null(-1, 7) + null(1, 11)
        + create(options(mode=PBRT3, seed=1)) + null(0, 9) + create(options(mode=PBRT3, scramble=OWEN))
        + create(options(spp=0)) + create(options(spp=2**31 + 1)) + create(options(flags=1, spp=6)),
    "pixel-none-noshuffle": options(scramble=NONE, flags=2, spp=64) + req2(16) + start(0, 0)
        + walk(4, 4) + pix1(2) + pix2(2) + create(options(scramble=XOR, flags=3, spp=32, seed=2**64 - 1))
        + start(5, 5) + walk(2, 2),
    "queries": options() + query(0, 0) + query(3, 6) + query(2**30, -1) + query(2**30 + 1, 99)
        + query(-1, 7) + clone(9, 1) + clone(9, 2) + clone(9, 4),
    # 1.1: the stateless sampling calls against the sequential ones
    "sample-pixel": options(spp=16, seed=3) + start(2, -3) + sample(1, nxt=True)
        + sample(2, nxt=True) + get1() + sample(2, nxt=True) + nxt() + sample(1, nxt=True)
        + sample(1, q(-3, 2, 15, 39)) + sample(2, q(I32_MIN, I32_MAX, 7, 64))
        + sample(1, q(0, 0, 16, 0)) + sample(2, q(0, 0, -1, 0)) + sample(1, q(0, 0, 0, -1))
        + sample(2, null_out=True)
        + sample_many(2, [q(i % 8 - 4, i // 8, i % 16, i % 7) for i in range(37)])
        + sample_many(1, [q(1, 1, i, i) for i in range(9)])
        + sample_many(1, [q(1, 1, 3, 3), q(1, 1, 99, 0), q(1, 1, -1, 0)])
        + sample_many(2, [q()] * 8, null_which=3) + sample_many(1, [])
        + setn(9) + sample(2, nxt=True) + get2() + sample(1, nxt=True),
    "sample-blue-noise": options(spp=64, flags=8, seed=2**63) + start(-1, 5) + sample(2, nxt=True)
        + walk(2, 2) + sample_many(2, [q(x, y, 63, 1) for x in range(-4, 4) for y in range(2)])
        + sample(1, q(-4, -4, 0, 0)) + clone(77, 8) + sample(2, nxt=True),
    "sample-pbrt3": options(mode=PBRT3, spp=4, dims=1) + start(0, 0) + sample(1) + sample(2, nxt=True)
        + sample_many(1, []) + sample_many(2, [q()]) + sample_many(2, [q()], null_which=5)
        + create(options(mode=PBRT3, flags=8)) + sample(1) + sample_many(1, [q()]),
    # clones in every state, checked against their twins
    "clone-states": options(spp=8, seed=1) + req1(2) + req2(4) + clone(5, 4) + clone(6, 8)
        + start(3, 3) + get1() + get2() + clone(7, 4 | 64) + arr1() + clone(8, 8) + get1()
        + arr1(3) + setn(-1) + get2() + clone(9, 8) + setn(8) + get1() + clone(10, 4)
        + clone(11, 8) + nxt() + start(0, 1) + walk(2, 2),
    "clone-states-pbrt3": options(mode=PBRT3, spp=8, dims=1) + req1(2) + clone(-1, 4, 3)
        + start(1, 1) + get1() + get1() + get2() + get2() + clone(2**32 + 5, 4 | 32, 255)
        + clone(5, 8, 1) + arr1(4) + get1() + get1() + setn(8) + clone(2**31, 8, 7)
        + start(2, 1) + walk(3, 3),
    # one stateless call at huge n per input (the writer stopped after a
    # few windows; ZT_FUZZ_FULL_N lets it run to the end)
    # three bytes, so that libFuzzer (smallest first) gives fuzz-ci's one
    # full run to it: zt_van_der_corput(2^32 - 1, 0, out), an unrolled loop
    "huge-first": NULL_OPTIONS + b"\x13\x03",
    "huge-vdc": options() + huge(0, 0, 0x9e3779b9),
    "huge-sobol": options() + huge(1, 3, 0xffffffff, 0x12345678),
    "huge-vdc-u32": options() + huge(2, 1, 5),
    "huge-sobol-u32": options() + huge(3, 15, 0, 0xffffffff),
    "huge-owen": options() + huge(4, 7, 0, 0, 2**64 - 1),
}

if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus")
    os.makedirs(out, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(out, "seed-" + name), "wb") as f:
            f.write(data)
    print("wrote %d seeds to %s" % (len(SEEDS), out))
