# abi/abi.mk - the stable ABI (included by the top Makefile).
#
#   make abi-check     exported symbols == lib/zerotwo.map, and abidiff
#                      against the committed baseline (fails on any change)
#   make abi-baseline  rewrite abi/libzerotwo.abi from the built library
#                      (only for a deliberate, compatible addition: see
#                      man/README.md)
#
# make check runs the same, plus the compatibility callers of
# tests/compat/; where abidiff (abigail-tools) is absent that one test
# passes with a SKIP message.

ABI_BASELINE := abi/libzerotwo.abi
ABIDW_FLAGS  := --no-corpus-path --no-comp-dir-path --headers-dir include \
                --drop-private-types
COMPAT_CXXFLAGS = -std=c++11 -Wall -Wextra -Wpedantic -Werror $(CFLAGS) \
                  $(EXTRA_CFLAGS) -Iinclude
COMPAT_BIN := $(B)/compat/old_layout $(B)/compat/header_cxx

$(B)/compat:
	mkdir -p $@

# Linked against the shared library: the ABI is what they test.
$(B)/compat/old_layout: tests/compat/old_layout.c include/zerotwo.h tests/check.h \
                        $(B)/libzerotwo.so | $(B)/compat
	$(CC) $(ZT_CFLAGS) $< -o $@ -L$(B) -lzerotwo $(ZT_LDFLAGS)

$(B)/compat/header_cxx: tests/compat/header_cxx.cpp include/zerotwo.h \
                        $(B)/libzerotwo.so | $(B)/compat
	$(CXX) $(COMPAT_CXXFLAGS) $< -o $@ -L$(B) -lzerotwo $(ZT_LDFLAGS)

ABI_SYMBOLS_TEST := "sh abi/check_symbols.sh $(SO_REAL) lib/zerotwo.map"
ABI_TESTS := $(ABI_SYMBOLS_TEST) \
  "sh abi/check_abi.sh --skip-missing $(ABI_BASELINE) $(SO_REAL) include" \
  "LD_LIBRARY_PATH=$(B) $(B)/compat/old_layout" \
  "LD_LIBRARY_PATH=$(B) $(B)/compat/header_cxx"

CHECK_DEPS  += $(COMPAT_BIN)
CHECK_TESTS += $(ABI_TESTS)

.PHONY: abi-check abi-baseline
abi-check: $(SO_REAL)
	@sh tests/runner.sh $(ABI_SYMBOLS_TEST) \
	  "sh abi/check_abi.sh $(ABI_BASELINE) $(SO_REAL) include"

abi-baseline: $(SO_REAL)
	abidw $(ABIDW_FLAGS) --out-file $(ABI_BASELINE) $(SO_REAL)
	@echo "wrote $(ABI_BASELINE); review git diff $(ABI_BASELINE) and commit it"
