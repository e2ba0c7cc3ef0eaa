# bindings/python/python.mk - the Python bindings' tests (included by the
# top Makefile).  `make check` runs the whole pytest suite as ONE entry of
# its runner, against the shared library of this build ($(B)).
#
#   make check-python        the same suite alone, with pytest's own output
#   make check-python-asan   the suite against an ASan + UBSan build of the
#                            library (gcc; its ASan runtime preloaded into
#                            Python; leaks not checked: Python's own)
#   make check-python-wheel  build the wheel with pip in a fresh venv,
#                            install it in another, test it from outside
#                            the tree with no environment variables, and
#                            compare its library's bits with $(B)'s

ZT_PYTHON ?= python3
PY_TEST_ENV = ZEROTWO_LIBRARY=$(B)/$(SO_NAME) PYTHONDONTWRITEBYTECODE=1
PY_TEST_CMD = $(ZT_PYTHON) -m pytest -q -p no:cacheprovider tests/python

CHECK_DEPS  += $(B)/$(SO_NAME)
CHECK_TESTS += "$(PY_TEST_ENV) $(PY_TEST_CMD)"
CLEAN_DIRS  += build-make-asan-py build-python bindings/python/build-python

PY_ASAN_B   = build-make-asan-py
PY_ASAN_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

.PHONY: check-python check-python-asan check-python-wheel
check-python: $(B)/$(SO_NAME)
	$(PY_TEST_ENV) $(PY_TEST_CMD)

check-python-asan:
	@$(MAKE) --no-print-directory -s CC=gcc B=$(PY_ASAN_B) OPT=-O1 \
	  EXTRA_CFLAGS="$(PY_ASAN_FLAGS)" EXTRA_LDFLAGS="-fsanitize=address,undefined" \
	  $(PY_ASAN_B)/$(SO_NAME)
	asan=$$(gcc -print-file-name=libasan.so) && \
	LD_PRELOAD=$$asan ZEROTWO_ASAN_PRELOAD=$$asan ASAN_OPTIONS=detect_leaks=0 \
	UBSAN_OPTIONS=print_stacktrace=1 ZEROTWO_LIBRARY=$(PY_ASAN_B)/$(SO_NAME) \
	PYTHONDONTWRITEBYTECODE=1 $(PY_TEST_CMD)

check-python-wheel: $(B)/$(SO_NAME)
	ZT_PYTHON=$(ZT_PYTHON) sh bindings/python/check_wheel.sh $(B)/$(SO_NAME)
