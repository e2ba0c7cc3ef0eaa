# tests/cxx/cxx.mk - zerotwo.hpp (included by the top Makefile): built as
# C++11 and C++17 with g++ and clang++ and run against the shared library,
# and its per-sample calls checked to compile to the C calls; meson runs
# the same script (tests/cxx/meson.build).

CXX_TESTS := "sh tests/cxx/check_hpp.sh $(B)/cxx $(CURDIR) $(B)"

CHECK_DEPS  += $(B)/libzerotwo.so
CHECK_TESTS += $(CXX_TESTS)

.PHONY: check-cxx
check-cxx: $(B)/libzerotwo.so
	@sh tests/runner.sh $(CXX_TESTS)
