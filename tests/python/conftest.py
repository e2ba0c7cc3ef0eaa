"""pytest setup for the Python bindings.

The package under test is bindings/python/zerotwo of this tree, unless
ZEROTWO_TEST_INSTALLED=1 (then the one found on sys.path, e.g. after
`pip install bindings/python`).  The library comes from $ZEROTWO_LIBRARY
(make check and meson test set it) or the package's own search.
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINDINGS = os.path.join(ROOT, "bindings", "python")

if os.environ.get("ZEROTWO_TEST_INSTALLED") != "1":
    sys.path.insert(0, BINDINGS)
