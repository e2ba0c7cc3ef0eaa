"""The package's metadata and build: both pyproject.toml files say the
same, in the current forms (SPDX licence string, requires-python,
classifiers), the version is the header's, and zerotwo_build.py compiles
the library with the Makefile's flags."""
import os
import re
import sys

import pytest

import zerotwo
from helpers import BINDINGS, ROOT

try:
    import tomllib  # Python 3.11
except ImportError:
    tomllib = None


def load(path):
    if tomllib is None:
        pytest.skip("no tomllib (Python < 3.11)")
    with open(path, "rb") as f:
        return tomllib.load(f)


def top():
    return load(os.path.join(ROOT, "pyproject.toml"))


def sub():
    return load(os.path.join(BINDINGS, "pyproject.toml"))


def build_module():
    """bindings/python/zerotwo_build.py (it imports setuptools, which a
    venv of Python >= 3.12 lacks)."""
    pytest.importorskip("setuptools")
    sys.path.insert(0, BINDINGS)
    try:
        import zerotwo_build
    finally:
        sys.path.remove(BINDINGS)
    return zerotwo_build


def test_the_two_files_agree():
    TOP, SUB = top(), sub()
    a, b = dict(TOP["project"]), dict(SUB["project"])
    assert a.pop("readme") == "bindings/python/README.md"
    assert b.pop("readme") == "README.md"
    assert a == b
    assert TOP["build-system"] == SUB["build-system"]
    ta, tb = dict(TOP["tool"]["setuptools"]), dict(SUB["tool"]["setuptools"])
    assert ta.pop("package-dir") == {"": "bindings/python"}
    assert ta == tb


def test_current_metadata_forms():
    TOP = top()
    p = TOP["project"]
    assert p["license"] == "MIT"  # PEP 639 SPDX expression, not the old table
    assert not any(c.startswith("License ::") for c in p["classifiers"])
    assert p["requires-python"] == ">=3.9"
    assert "Programming Language :: Python :: 3" in p["classifiers"]
    assert "Typing :: Typed" in p["classifiers"]
    assert p["dynamic"] == ["version"]
    assert TOP["tool"]["setuptools"]["dynamic"]["version"] == {
        "attr": "zerotwo._version.__version__"}
    assert any(r.startswith("setuptools>=77") for r in TOP["build-system"]["requires"])
    for cmd in ("build", "egg_info", "build_py", "bdist_wheel"):
        assert TOP["tool"]["setuptools"]["cmdclass"][cmd] == "zerotwo_build." + cmd


def test_version_is_the_headers():
    with open(os.path.join(ROOT, "include", "zerotwo.h")) as f:
        h = f.read()
    parts = [re.search(r"#define ZT_VERSION_%s (\d+)" % k, h).group(1)
             for k in ("MAJOR", "MINOR", "PATCH")]
    assert zerotwo.__version__ == ".".join(parts)


def _make_vars():
    with open(os.path.join(ROOT, "Makefile")) as f:
        text = f.read()
    defs = dict(re.findall(r"^([A-Z_]+)\s*[:?]?=\s*(.*)$", text, re.M))
    return text, defs


def _expand(s, defs):
    for _ in range(5):
        s = re.sub(r"\$\(([A-Z_]+)\)", lambda m: defs.get(m.group(1), ""), s)
    return s.split()


def test_compile_flags_are_the_makefiles():
    # The flags of the library's objects in the Makefile, less warnings,
    # the optimisation level and the user's variables (CFLAGS, EXTRA_*),
    # are zerotwo_build's required ones: a flag added there for the
    # library (the bits may depend on it) must be added to the wheel too.
    zerotwo_build = build_module()
    text, defs = _make_vars()
    rule = re.search(r"^\$\(B\)/lib/%\.o:.*\n\t(.*)$", text, re.M).group(1)
    defs.update(CFLAGS="", EXTRA_CFLAGS="", OPT="", CC="")
    flags = [f for f in _expand(rule, defs)
             if not f.startswith(("-W", "-I", "-o", "-c", "$", "-g"))]
    flags = [f for f in flags if f not in ("$<", "$@")]
    assert sorted(flags) == sorted(zerotwo_build.REQUIRED_CFLAGS), rule
    with open(os.path.join(ROOT, "Makefile")) as f:
        assert re.search(r"^OPT\s*\?=\s*-O2\s*$", f.read(), re.M)
    assert zerotwo_build.OPT_DEFAULT == ["-O2"]


def test_link_flags_are_the_makefiles():
    zerotwo_build = build_module()
    text, defs = _make_vars()
    rule = re.search(r"^\$\(SO_REAL\):.*\n\t(.*\\\n.*)$", text, re.M).group(1)
    assert "-Wl,-soname,$(SO_NAME)" in rule
    assert "-Wl,--version-script=lib/zerotwo.map" in rule
    assert defs["SO_NAME"] == "libzerotwo.so.$(SOVERSION)" and defs["SOVERSION"] == "1"
    assert zerotwo_build.SONAME == "libzerotwo.so.1"


def test_build_library_makes_the_same_library(tmp_path):
    # zerotwo_build's compile of lib/*.c exports exactly the symbols of
    # the version script, as versioned.
    zerotwo_build = build_module()
    out = zerotwo_build.build_library(str(tmp_path / "libzerotwo.so.1"), str(tmp_path / "o"),
                                      log=lambda m: None)
    import subprocess
    nm = subprocess.run(["nm", "-D", "--defined-only", out], capture_output=True, text=True)
    if nm.returncode != 0:
        pytest.skip("no nm")
    syms = {l.split()[-1] for l in nm.stdout.splitlines() if " T " in l}
    from helpers import map_symbols
    assert {s.split("@")[0] for s in syms} == map_symbols()
    assert all("@@ZEROTWO_1." in s for s in syms)
