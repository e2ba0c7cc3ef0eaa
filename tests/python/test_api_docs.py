"""The public API documents itself: a docstring on every public function,
class, method and property, type hints on every parameter and return,
the py.typed marker (PEP 561), and help(zerotwo) naming what it offers."""
import inspect
import os
import pydoc

import pytest

import zerotwo
from zerotwo import qmc

CONSTANTS = {"OK", "ERR_INVALID_ARGUMENT", "ERR_OUT_OF_MEMORY", "ERR_TOO_LARGE",
             "ERR_BAD_STATE", "ERR_ARRAY_MISMATCH", "ERR_UNSUPPORTED", "HAVE_NUMPY",
             "library_path"}


def public_objects():
    """(qualified name, object) of everything public: the names in
    zerotwo.__all__ and zerotwo.qmc.__all__, and the public methods and
    properties of their classes."""
    out = []
    for mod in (zerotwo, qmc):
        for name in mod.__all__:
            if name in CONSTANTS or name in ("qmc", "HAVE_SCIPY"):
                continue
            obj = getattr(mod, name)
            out.append(("%s.%s" % (mod.__name__, name), obj))
            if inspect.isclass(obj):
                for k, v in vars(obj).items():
                    if k.startswith("_") and k not in ("__init__",):
                        continue
                    out.append(("%s.%s.%s" % (mod.__name__, name, k), v))
    return out


OBJECTS = public_objects()


@pytest.mark.parametrize("name,obj", OBJECTS, ids=[n for n, _ in OBJECTS])
def test_docstring(name, obj):
    if name.endswith(".__init__"):
        return  # the class's docstring documents the constructor
    target = obj.fget if isinstance(obj, property) else obj
    if not (callable(target) or isinstance(obj, property)):
        return  # class attributes (e.g. exception annotations)
    doc = inspect.getdoc(target)
    assert doc and len(doc) > 20, "%s has no docstring" % name


@pytest.mark.parametrize("name,obj", OBJECTS, ids=[n for n, _ in OBJECTS])
def test_type_hints(name, obj):
    fn = obj.fget if isinstance(obj, property) else obj
    if inspect.isclass(fn) or not callable(fn):
        return
    sig = inspect.signature(fn)
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        assert p.annotation is not inspect.Parameter.empty, \
            "%s: parameter %s has no type hint" % (name, p.name)
    assert sig.return_annotation is not inspect.Signature.empty, "%s: no return type" % name


def test_py_typed_marker():
    assert os.path.isfile(os.path.join(os.path.dirname(zerotwo.__file__), "py.typed"))


def test_help_reads_as_a_manual():
    text = pydoc.render_doc(zerotwo, renderer=pydoc.plaintext)
    for word in ("Three ways to use it", "class Sampler", "sample_2d(", "start_pixel(",
                 "ZEROTWO_LIBRARY", "InvalidArgumentError", "sobol02_owen(", "get_2d_array("):
        assert word in text, word
    text = pydoc.render_doc(qmc, renderer=pydoc.plaintext)
    for word in ("class ZeroTwo", "random_base2(", "fast_forward(", "padded"):
        assert word in text, word


def test_mypy_strict_finds_nothing():
    # The hints are checked, not only present (when mypy is installed:
    # pip install mypy).  scipy ships no stubs: its imports are Any.
    api = pytest.importorskip("mypy.api")
    out, err, status = api.run(["--strict", "--ignore-missing-imports", "--no-incremental",
                                os.path.dirname(zerotwo.__file__)])
    assert status == 0, out + err
