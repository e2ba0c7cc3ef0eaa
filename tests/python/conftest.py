"""pytest setup for the Python bindings.

The package under test is bindings/python/zerotwo of this tree, unless
`--installed` is given (or ZEROTWO_TEST_INSTALLED=1): then the one found
on sys.path, e.g. after `pip install .`.  The library comes from
$ZEROTWO_LIBRARY (make check and meson test set it) or the package's own
search.
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINDINGS = os.path.join(ROOT, "bindings", "python")


def pytest_addoption(parser):
    parser.addoption("--installed", action="store_true",
                     help="test the installed zerotwo package, not bindings/python/zerotwo")


def pytest_configure(config):
    if config.getoption("installed"):
        os.environ["ZEROTWO_TEST_INSTALLED"] = "1"  # for the tests that check it
    if os.environ.get("ZEROTWO_TEST_INSTALLED") != "1":
        sys.path.insert(0, BINDINGS)
