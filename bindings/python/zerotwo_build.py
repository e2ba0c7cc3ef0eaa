"""zerotwo_build - the setuptools commands that put libzerotwo inside the
wheel (named in [tool.setuptools.cmdclass] of both pyproject.toml files:
the repository's top one and bindings/python/pyproject.toml).

build_py compiles lib/*.c of the source tree this file sits in into
zerotwo/libzerotwo.so.1 of the build, with the flags the Makefile gives
the library (C99, -fPIC -fvisibility=hidden -DZT_BUILDING, no FMA
contraction, the version script lib/zerotwo.map, soname libzerotwo.so.1):
so the wheel's library has the symbols and the bits of the make build.
CC, CFLAGS and LDFLAGS are honoured as a make build honours them (CFLAGS
replaces -O2; the flags the bits depend on come last and stay).  No
Python headers are needed: the package is ctypes only.

bdist_wheel tags the wheel for the platform (it holds a native library)
but not for a Python version or ABI: py3-none-<platform>.

build and egg_info work in build-python/, not in build/ (meson's
directory).  The sdist's C sources come from MANIFEST.in at the top.

bindings/python copied out of its source tree (no ../../lib) still
builds, with a warning, as a pure wheel without the library: the package
then uses an installed libzerotwo (scripts/check_install.sh tests the
package that way, against `make install`'s library).
"""
import glob
import os
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

try:
    from setuptools.command.build import build as _build
except ImportError:  # setuptools < 62.4 (never in a build; the tests import
    from distutils.command.build import build as _build  # this file)
from setuptools.command.build_py import build_py as _build_py
from setuptools.command.egg_info import egg_info as _egg_info

try:
    from setuptools.command.bdist_wheel import bdist_wheel as _bdist_wheel
except ImportError:  # setuptools < 70.1 (never in a build: >= 77 is required;
    _bdist_wheel = object  # the tests import this file for build_library)

HERE = os.path.dirname(os.path.abspath(__file__))
SONAME = "libzerotwo.so.1"

# What the Makefile gives every library object and the link (Makefile:
# ZT_CFLAGS and the $(B)/lib/%.o and $(SO_REAL) rules).
OPT_DEFAULT = ["-O2"]
REQUIRED_CFLAGS = ["-std=c99", "-ffp-contract=off", "-fPIC", "-fvisibility=hidden",
                   "-DZT_BUILDING"]
WARNINGS = ["-Wall", "-Wextra", "-Wpedantic"]  # not -Werror: a user's newer compiler


def find_source_root():
    """The source tree: the directory holding lib/ and include/, two levels
    above this file (bindings/python/ of the repository or of an sdist),
    or None (bindings/python copied out of its tree)."""
    root = os.path.dirname(os.path.dirname(HERE))
    for need in ("lib/zerotwo.map", "include/zerotwo.h"):
        if not os.path.isfile(os.path.join(root, need)):
            return None
    return root


def source_root():
    """find_source_root(), or RuntimeError."""
    root = find_source_root()
    if root is None:
        raise RuntimeError("zerotwo_build: no lib/zerotwo.map and include/zerotwo.h two "
                           "directories above %s: the library is built from the zerotwo "
                           "source tree" % HERE)
    return root


NO_SOURCES = ("zerotwo_build: WARNING: bindings/python is not inside the zerotwo source tree "
              "(no ../../lib): this wheel carries NO libzerotwo; the package will look for an "
              "installed one ($ZEROTWO_LIBRARY, then the system's loader path)")


def _run(cmd, log):
    log(" ".join(shlex.quote(c) for c in cmd))
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.stdout:
        sys.stderr.write(p.stdout)
    if p.returncode != 0:
        raise RuntimeError("zerotwo_build: command failed (status %d): %s"
                           % (p.returncode, " ".join(cmd)))


def build_library(out_path, tmp_dir, log=print, jobs=None):
    """Compile lib/*.c into the shared library `out_path` (objects in
    tmp_dir).  Returns out_path."""
    root = source_root()
    cc = shlex.split(os.environ.get("CC") or "cc")
    cflags = shlex.split(os.environ["CFLAGS"]) if os.environ.get("CFLAGS") else OPT_DEFAULT
    ldflags = shlex.split(os.environ.get("LDFLAGS") or "")
    include = ["-I" + os.path.join(root, "include")]
    sources = sorted(glob.glob(os.path.join(root, "lib", "*.c")))
    if not sources:
        raise RuntimeError("zerotwo_build: no lib/*.c in %s" % root)
    os.makedirs(tmp_dir, exist_ok=True)
    objects = [os.path.join(tmp_dir, os.path.basename(s)[:-2] + ".o") for s in sources]
    compile_cmds = [cc + WARNINGS + cflags + REQUIRED_CFLAGS + include + ["-c", s, "-o", o]
                    for s, o in zip(sources, objects)]
    with ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 1) as pool:
        for f in [pool.submit(_run, c, log) for c in compile_cmds]:
            f.result()
    os.makedirs(os.path.dirname(out_path) or ".", exist_ok=True)
    _run(cc + ["-shared"] + cflags + REQUIRED_CFLAGS + ["-Wl,-soname," + SONAME,
          "-Wl,--version-script=" + os.path.join(root, "lib", "zerotwo.map"),
          "-o", out_path] + objects + ldflags, log)
    return out_path


# setuptools' scratch directories: not build/ (meson's build directory in
# the source tree) but build-python/ (ignored by git, as build-*/ is).
BUILD_BASE = "build-python"


class build(_build):
    """build, in build-python/."""

    def initialize_options(self):
        super().initialize_options()
        self.build_base = BUILD_BASE


class egg_info(_egg_info):
    """egg_info, in build-python/ (not beside the package)."""

    def initialize_options(self):
        super().initialize_options()
        os.makedirs(BUILD_BASE, exist_ok=True)
        self.egg_base = BUILD_BASE


class build_py(_build_py):
    """build_py, and libzerotwo.so.1 compiled into the package."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            self.announce("zerotwo_build: editable install: no bundled library (the "
                          "package finds the build tree's or $ZEROTWO_LIBRARY)", 2)
            return
        if find_source_root() is None:
            self.warn(NO_SOURCES)
            return
        out = os.path.join(self.build_lib, "zerotwo", SONAME)
        tmp = os.path.join(self.get_finalized_command("build").build_temp, "zerotwo-lib")
        build_library(out, tmp, log=lambda m: self.announce(m, 2))

    def get_outputs(self, include_bytecode=True):
        outs = super().get_outputs(include_bytecode)
        if not getattr(self, "editable_mode", False) and find_source_root():
            outs.append(os.path.join(self.build_lib, "zerotwo", SONAME))
        return outs


class bdist_wheel(_bdist_wheel):
    """A platform wheel (it holds libzerotwo.so.1) for any Python 3."""

    def finalize_options(self):
        # Like a distribution with an extension: the package goes to the
        # wheel's root as platlib (not .data/purelib), Root-Is-Purelib false.
        # (Without the C sources, a pure wheel: see NO_SOURCES.)
        if find_source_root() is not None:
            self.distribution.has_ext_modules = lambda: True
        super().finalize_options()

    def get_tag(self):
        tag = super().get_tag()
        return ("py3", "none", tag[2]) if find_source_root() is not None else tag
