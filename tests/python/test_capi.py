"""The declaration table, typed handles, ZeroTwoError, and how the library
is found."""
import ctypes
import ctypes.util
import os
import shutil

import pytest

import zerotwo
from zerotwo import _capi

from helpers import BINDINGS, ROOT, map_symbols, run_python


def test_table_covers_every_exported_symbol():
    syms = map_symbols()
    assert len(syms) >= 26, "lib/zerotwo.map parsed to %r" % sorted(syms)
    table = set(_capi.DECLARATIONS)
    assert table == syms, ("declared but not exported: %s; exported but not declared: %s"
                           % (sorted(table - syms), sorted(syms - table)))


def test_table_is_applied():
    for name, (restype, argtypes, errcheck) in _capi.DECLARATIONS.items():
        f = getattr(_capi.lib, name)
        assert f.restype is restype, name
        assert list(f.argtypes) == list(argtypes), name
        assert f.errcheck is errcheck, name
        assert callable(errcheck), name


def test_options_layout_matches_header():
    # zerotwo.h: 4+4+4+4+4+4 + 8 + 8 + pointer + pointer, no holes.
    p = ctypes.sizeof(ctypes.c_void_p)
    assert ctypes.sizeof(_capi.ZtOptions) == 40 + 2 * p
    o = _capi.ZtOptions()
    _capi.lib.zt_options_init(ctypes.byref(o))
    assert o.struct_size == ctypes.sizeof(_capi.ZtOptions)
    assert (o.mode, o.scramble, o.sampled_dimensions, o.flags, o.reserved,
            o.samples_per_pixel, o.seed) == (0, -1, 4, 0, 0, 16, 0)
    assert ctypes.sizeof(_capi.ZtFloat2) == 8


def test_typed_handles_refuse_other_pointers():
    lib = _capi.lib
    with pytest.raises(ctypes.ArgumentError):
        lib.zt_start_pixel(ctypes.c_void_p(16), 0, 0)
    with pytest.raises(ctypes.ArgumentError):
        lib.zt_get_1d(ctypes.pointer(_capi.ZtOptions()))
    with pytest.raises(ctypes.ArgumentError):  # not a buffer of float32
        lib.zt_van_der_corput(4, 0, [0.0] * 4)
    with pytest.raises(ctypes.ArgumentError):  # uint32 output, float buffer
        lib.zt_van_der_corput_u32(4, 0, zerotwo.van_der_corput(4))


def test_raw_calls_raise_statuses():
    lib = _capi.lib
    # A NULL handle is the library's INVALID_ARGUMENT, through the table.
    with pytest.raises(zerotwo.ZeroTwoError) as e:
        lib.zt_start_pixel(None, 0, 0)
    assert e.value.status == zerotwo.ERR_INVALID_ARGUMENT
    assert e.value.function == "zt_start_pixel"
    with pytest.raises(zerotwo.ZeroTwoError) as e:
        lib.zt_samples_per_pixel(None)
    assert e.value.status == zerotwo.ERR_INVALID_ARGUMENT
    with pytest.raises(zerotwo.ZeroTwoError):
        lib.zt_get_1d(None)
    with pytest.raises(zerotwo.ZeroTwoError):
        lib.zt_get_2d(None)
    with pytest.raises(zerotwo.ZeroTwoError):
        lib.zt_get_1d_array(None, 1)
    assert lib.zt_sampler_last_error(None) == zerotwo.ERR_INVALID_ARGUMENT
    lib.zt_sampler_destroy(None)  # a no-op


def test_error_carries_status_and_library_message():
    for st in range(0, 8):
        e = zerotwo.ZeroTwoError(st, "f")
        assert e.status == st
        assert e.message == _capi.lib.zt_status_string(st).decode()
        assert e.message and e.message in str(e)
        assert str(e).startswith("f: ")
    assert zerotwo.ZeroTwoError(99).message == zerotwo.status_string(99)
    assert zerotwo.ZeroTwoError(zerotwo.ERR_TOO_LARGE).name == "ZT_ERR_TOO_LARGE"
    assert zerotwo.status_string(0) != zerotwo.status_string(1)
    with pytest.raises(zerotwo.ZeroTwoError):
        zerotwo.status_string(1 << 40)


def test_status_numbers_are_the_headers():
    with open(os.path.join(ROOT, "include", "zerotwo.h")) as f:
        header = f.read()
    for name in ("OK", "ERR_INVALID_ARGUMENT", "ERR_OUT_OF_MEMORY", "ERR_TOO_LARGE",
                 "ERR_BAD_STATE", "ERR_ARRAY_MISMATCH", "ERR_UNSUPPORTED"):
        line = [l for l in header.splitlines() if l.startswith("#define ZT_%s " % name)]
        assert len(line) == 1, name
        assert int(line[0].split()[2]) == getattr(zerotwo, name), name


def test_version():
    assert zerotwo.version() == "%d.%d.%d" % (
        zerotwo.version_number() // 10000, zerotwo.version_number() // 100 % 100,
        zerotwo.version_number() % 100)
    with open(os.path.join(ROOT, "include", "zerotwo.h")) as f:
        header = f.read()
    parts = [int(l.split()[2]) for l in header.splitlines()
             if l.startswith(("#define ZT_VERSION_MAJOR", "#define ZT_VERSION_MINOR",
                              "#define ZT_VERSION_PATCH"))]
    assert zerotwo.version() == "%d.%d.%d" % tuple(parts)
    assert zerotwo.__version__ == zerotwo.version()


# ------------------------------------------------------------- loading

LOADED = zerotwo.library_path


def test_loaded_library_is_the_one_named():
    env = os.environ.get("ZEROTWO_LIBRARY")
    if env:
        want = os.path.join(env, "libzerotwo.so.1") if os.path.isdir(env) else env
        assert LOADED == os.path.abspath(want)
    assert os.path.exists(LOADED)


def test_env_names_a_file_or_a_directory():
    for value in (LOADED, os.path.dirname(LOADED)):
        rc, out, err = run_python("import zerotwo; print(zerotwo.library_path)",
                                  env={"ZEROTWO_LIBRARY": value, "PYTHONPATH": BINDINGS})
        assert rc == 0, err
        assert os.path.realpath(out.strip()) == os.path.realpath(
            os.path.join(value, "libzerotwo.so.1") if os.path.isdir(value) else value)


def test_env_naming_nothing_is_a_clear_error():
    rc, out, err = run_python("import zerotwo",
                              env={"ZEROTWO_LIBRARY": "/nonexistent/libzerotwo.so.1",
                                   "PYTHONPATH": BINDINGS})
    assert rc != 0
    assert "ImportError" in err
    assert "$ZEROTWO_LIBRARY: /nonexistent/libzerotwo.so.1 (no such file)" in err
    # Named explicitly: nothing else is tried behind the user's back.
    assert "build tree" not in err


def test_env_naming_another_library_is_refused():
    import _ctypes  # a shared object that is not libzerotwo
    rc, out, err = run_python("import zerotwo",
                              env={"ZEROTWO_LIBRARY": _ctypes.__file__, "PYTHONPATH": BINDINGS})
    assert rc != 0 and "ImportError" in err
    assert "(not libzerotwo: no zt_version)" in err


def test_build_trees_searched_from_the_package(tmp_path):
    # Without the variable, a source tree's package finds build-make/ or
    # build/ of that tree (whichever holds libzerotwo.so.1 first).
    rc, out, err = run_python("import zerotwo; print(zerotwo.library_path)",
                              env={"ZEROTWO_LIBRARY": None, "PYTHONPATH": BINDINGS,
                                   "LD_LIBRARY_PATH": None}, cwd=str(tmp_path))
    trees = [os.path.join(ROOT, d, "libzerotwo.so.1") for d in ("build-make", "build")]
    present = [t for t in trees if os.path.exists(t)]
    if not present:
        assert rc != 0 and all(t in err for t in trees)
    else:
        assert rc == 0, err
        assert out.strip() == present[0]


def _copy_package(tmp_path):
    # The package under test (the source tree's, or the installed one),
    # without a bundled library: the search past it is what is tested.
    dst = tmp_path / "site" / "zerotwo"
    shutil.copytree(os.path.dirname(zerotwo.__file__), str(dst),
                    ignore=shutil.ignore_patterns("__pycache__", "libzerotwo.so*"))
    return str(dst.parent)


def test_system_search_through_the_loader_path(tmp_path):
    # A package outside any source tree (as installed by pip) finds the
    # library through the system: here LD_LIBRARY_PATH.
    site = _copy_package(tmp_path)
    rc, out, err = run_python(
        "import zerotwo; print(zerotwo.library_path); print(zerotwo.sobol02(2).tolist()"
        " if zerotwo.HAVE_NUMPY else list(zerotwo.sobol02(2)))",
        env={"ZEROTWO_LIBRARY": None, "PYTHONPATH": site,
             "LD_LIBRARY_PATH": os.path.dirname(LOADED)}, cwd=str(tmp_path))
    assert rc == 0, err
    assert "libzerotwo" in out


def test_empty_env_counts_as_unset(tmp_path):
    # ZEROTWO_LIBRARY="" is not a path: the search goes on as if unset.
    site = _copy_package(tmp_path)
    rc, out, err = run_python("import zerotwo; print(zerotwo.library_path)",
                              env={"ZEROTWO_LIBRARY": "", "PYTHONPATH": site,
                                   "LD_LIBRARY_PATH": os.path.dirname(LOADED)},
                              cwd=str(tmp_path))
    assert rc == 0, err
    assert "libzerotwo" in out


def test_the_packages_own_copy_comes_first_and_the_env_overrides(tmp_path):
    # As a wheel installs it: the library inside the package.  It is
    # loaded before the build trees and the system; ZEROTWO_LIBRARY (set,
    # not empty) still wins.
    site = _copy_package(tmp_path)
    own = os.path.join(site, "zerotwo", "libzerotwo.so.1")
    shutil.copyfile(LOADED, own)
    other = str(tmp_path / "other" / "libzerotwo.so.1")
    os.makedirs(os.path.dirname(other))
    shutil.copyfile(LOADED, other)
    code = "import zerotwo; print(zerotwo.library_path)"
    for env, want in (({"ZEROTWO_LIBRARY": None}, own), ({"ZEROTWO_LIBRARY": ""}, own),
                      ({"ZEROTWO_LIBRARY": other}, other),
                      ({"ZEROTWO_LIBRARY": os.path.dirname(other)}, other)):
        env.update({"PYTHONPATH": site, "LD_LIBRARY_PATH": os.path.dirname(LOADED)})
        rc, out, err = run_python(code, env=env, cwd=str(tmp_path))
        assert rc == 0, err
        assert out.strip() == want, env


def test_nothing_found_names_everything_tried(tmp_path):
    if ctypes.util.find_library("zerotwo"):
        pytest.skip("a libzerotwo is installed on this system")
    site = _copy_package(tmp_path)
    rc, out, err = run_python("import zerotwo",
                              env={"ZEROTWO_LIBRARY": None, "PYTHONPATH": site,
                                   "LD_LIBRARY_PATH": None}, cwd=str(tmp_path))
    assert rc != 0
    assert "cannot load libzerotwo" in err
    assert "dynamic loader: libzerotwo.so.1" in err
    assert "ZEROTWO_LIBRARY" in err


def test_sampler_del_is_quiet_at_interpreter_shutdown():
    # Samplers left open in globals, in a reference cycle and mid-pixel:
    # shutdown must not print "Exception ignored" or crash.
    code = ("import zerotwo\n"
            "a = zerotwo.Sampler(spp=8)\n"
            "a.start_pixel(1, 1)\n"
            "b = zerotwo.Sampler(mode='pbrt3'); b.me = b\n"
            "c = [a.clone(3), b.clone(4)]\n"
            "zerotwo.Sampler.keep = zerotwo.Sampler(spp=2)\n"
            "print('ok')\n")
    rc, out, err = run_python(code, env={"PYTHONPATH": BINDINGS})
    assert rc == 0 and out.strip() == "ok", err
    assert err == ""


def test_the_package_under_test():
    here = os.path.realpath(os.path.dirname(zerotwo.__file__))
    src = os.path.realpath(os.path.join(BINDINGS, "zerotwo"))
    if os.environ.get("ZEROTWO_TEST_INSTALLED") == "1":
        assert here != src, "ZEROTWO_TEST_INSTALLED=1 but the source tree's package was imported"
    else:
        assert here == src


def test_error_pickles():
    import pickle
    for st, cls in ((zerotwo.ERR_BAD_STATE, zerotwo.ZeroTwoError),
                    (zerotwo.ERR_TOO_LARGE, zerotwo.TooLargeError),
                    (zerotwo.ERR_INVALID_ARGUMENT, zerotwo.InvalidArgumentError)):
        e = zerotwo.ZeroTwoError(st, "Sampler.get_1d", "the sampler is closed")
        f = pickle.loads(pickle.dumps(e))
        assert type(f) is type(e) is cls
        assert (f.status, f.function, f.detail, f.message, str(f)) == \
            (e.status, e.function, e.detail, e.message, str(e))


def test_invalid_argument_and_too_large_are_value_errors():
    # ZeroTwoError(status) gives the class of the status; the two argument
    # statuses are also ValueError (caught as Python code catches a bad
    # argument), keeping .status.
    for st in range(-1, 9):
        e = zerotwo.ZeroTwoError(st)
        assert isinstance(e, zerotwo.ZeroTwoError) and e.status == st
        assert isinstance(e, ValueError) == (st in (zerotwo.ERR_INVALID_ARGUMENT,
                                                    zerotwo.ERR_TOO_LARGE))
    assert type(zerotwo.ZeroTwoError(zerotwo.ERR_TOO_LARGE)) is zerotwo.TooLargeError
    assert type(zerotwo.ZeroTwoError(zerotwo.ERR_INVALID_ARGUMENT)) is zerotwo.InvalidArgumentError
    assert type(zerotwo.TooLargeError(zerotwo.ERR_TOO_LARGE)) is zerotwo.TooLargeError
    with pytest.raises(ValueError) as e:
        zerotwo.Sampler(mode="PIXEL")
    assert e.value.status == zerotwo.ERR_INVALID_ARGUMENT
    with pytest.raises(ValueError) as e:
        zerotwo.Sampler(spp=2 ** 40)
    assert e.value.status == zerotwo.ERR_TOO_LARGE
    with pytest.raises(zerotwo.TooLargeError):
        zerotwo.van_der_corput(2 ** 32)
    # Raised by the library through the declaration table too.
    with pytest.raises(zerotwo.InvalidArgumentError):
        _capi.lib.zt_start_pixel(None, 0, 0)
    # The others are not ValueError.
    s = zerotwo.Sampler()
    with pytest.raises(zerotwo.ZeroTwoError) as e:
        s.get_1d()
    assert e.value.status == zerotwo.ERR_BAD_STATE and not isinstance(e.value, ValueError)
