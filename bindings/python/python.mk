# bindings/python/python.mk - the Python bindings' tests (included by the
# top Makefile).  `make check` runs the whole pytest suite as ONE entry of
# its runner, against the shared library of this build ($(B)).
#
#   make check-python    the same suite alone, with pytest's own output

ZT_PYTHON ?= python3
PY_TEST_ENV = ZEROTWO_LIBRARY=$(B)/$(SO_NAME) PYTHONDONTWRITEBYTECODE=1
PY_TEST_CMD = $(ZT_PYTHON) -m pytest -q -p no:cacheprovider tests/python

CHECK_DEPS  += $(B)/$(SO_NAME)
CHECK_TESTS += "$(PY_TEST_ENV) $(PY_TEST_CMD)"

.PHONY: check-python
check-python: $(B)/$(SO_NAME)
	$(PY_TEST_ENV) $(PY_TEST_CMD)
