"""Shared by the Python tests: paths, pure-Python references, and a way to
run a snippet in a fresh interpreter."""
import os
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINDINGS = os.path.join(ROOT, "bindings", "python")
VECTORS = os.path.join(ROOT, "tests", "vectors", "pbrt3")
MAP = os.path.join(ROOT, "lib", "zerotwo.map")


def map_symbols():
    """The global symbols of lib/zerotwo.map."""
    syms, in_global = set(), False
    with open(MAP) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line.startswith("global:"):
                in_global = True
                line = line[len("global:"):].strip()
            elif line.startswith(("local:", "}")):  # a node ends: "} ZEROTWO_1.0;"
                in_global = False
            if in_global and line.endswith(";") and line[:-1].strip():
                syms.add(line[:-1].strip())
    return syms


def f32(v):
    """v rounded to binary32, as a Python float."""
    return struct.unpack("<f", struct.pack("<f", v))[0]


def f32_bits(v):
    return struct.unpack("<I", struct.pack("<f", v))[0]


def pbrt_float(u):
    """pbrt-v3's min((float)u * 0x1p-32f, OneMinusEpsilon)."""
    return min(f32(float(u)) * 2.0 ** -32, f32(1.0 - 2.0 ** -24))


# Generator matrices, column j = image of index bit j (MSB-first output).
VDC = [1 << (31 - j) for j in range(32)]
SOBOL1 = [sum(1 << (31 - i) for i in range(j + 1) if (i & j) == i) for j in range(32)]


def gray_code_u32(matrix, n, scramble):
    """Point i = scramble XOR C * gray(i): pbrt-v3's GrayCodeSample order,
    computed directly (not with the CTZ loop)."""
    out = []
    for i in range(n):
        g, v, j = i ^ (i >> 1), scramble, 0
        while g:
            if g & 1:
                v ^= matrix[j]
            g >>= 1
            j += 1
        out.append(v)
    return out


def run_python(code, env=None, cwd=None):
    """Run `code` in a fresh interpreter; return (returncode, stdout, stderr)."""
    e = dict(os.environ)
    e["PYTHONDONTWRITEBYTECODE"] = "1"
    if env:
        for k, v in env.items():
            if v is None:
                e.pop(k, None)
            else:
                e[k] = v
    p = subprocess.run([sys.executable, "-c", code], env=e, cwd=cwd or ROOT,
                       capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr
