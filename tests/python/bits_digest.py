#!/usr/bin/env python3
"""tests/python/bits_digest.py - one SHA-256 over many outputs of the
loaded libzerotwo (both modes, arrays, the stateless calls and
sequences), for comparing two builds of the library bit for bit:

    ZEROTWO_LIBRARY=build-make/libzerotwo.so.1 python3 tests/python/bits_digest.py
    /venv/bin/python tests/python/bits_digest.py --installed   # a wheel's copy

It prints the digest; stderr says which library it read.  Needs numpy."""
import hashlib
import os
import sys

if "--installed" not in sys.argv:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))), "bindings", "python"))

import numpy as np  # noqa: E402

import zerotwo  # noqa: E402


def main():
    h = hashlib.sha256()

    def put(a):
        h.update(np.ascontiguousarray(a).tobytes())

    for mode, kw in (("pbrt3", {}), ("pixel", {"seed": 5}), ("pixel", {"scramble": "xor"}),
                     ("pixel", {"scramble": "none", "no_shuffle": True})):
        with zerotwo.Sampler(spp=64, mode=mode, **kw) as s:
            s.request_1d_array(4)
            s.request_2d_array(8)
            for px in range(-2, 6):
                s.start_pixel(px, 3 * px)
                for d in range(4):
                    put(s.pixel_1d(d))
                    put(s.pixel_2d(d))
                while True:
                    put(np.array([s.get_1d() for _ in range(6)], np.float32))
                    put(np.array([s.get_2d() for _ in range(6)], np.float32))
                    put(s.get_1d_array(4))
                    put(s.get_2d_array(8))
                    if not s.start_next_sample():
                        break
    y, x, i = np.ogrid[-3:5, -3:5, 0:64]
    for sc in ("owen", "xor", "none"):
        put(zerotwo.sample_2d(x, y, i, np.arange(3)[:, None, None, None], seed=11, scramble=sc))
        put(zerotwo.sample_1d(x, y, i * 1000003, 2, seed=12, scramble=sc))
    for n in (1, 7, 1000, 1 << 16):
        put(zerotwo.van_der_corput_u32(n, 0x12345678))
        put(zerotwo.van_der_corput(n, 0xFFFFFFFF))
        put(zerotwo.sobol02(n, 0x9E3779B9, 0x7F4A7C15))
        put(zerotwo.sobol02_u32(n, 1, 2))
        put(zerotwo.sobol02_owen(n, 2 ** 64 - 1))
    print(h.hexdigest())
    sys.stderr.write("bits_digest: %s\n" % zerotwo.library_path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
