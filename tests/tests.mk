# tests/tests.mk - the C tests (included by the top Makefile).
# Every tests/test_*.c is one program; the pbrt-v3 streams are one test
# each through tests/pbrt3_stream.c.

TEST_SRC   := $(wildcard tests/test_*.c)
TEST_BIN   := $(patsubst tests/%.c,$(B)/tests/%,$(TEST_SRC))
TEST_DRV   := $(B)/tests/pbrt3_stream
GOLDEN_DRV := $(B)/tests/pixel_golden
VECTORS    := $(sort $(wildcard tests/vectors/pbrt3/*.txt))
TEST_HDR   := tests/check.h tests/bigbuf.h

# Extra libraries of one test: TEST_LIBS_<name>.
TEST_LIBS_test_threads := -pthread

$(B)/tests/%: tests/%.c $(STATIC) $(TEST_HDR) | $(B)/tests
	$(CC) $(ZT_CFLAGS) -Ilib $< -o $@ $(STATIC) -lm $(TEST_LIBS_$*) $(ZT_LDFLAGS)

C_TESTS := $(TEST_BIN) $(foreach v,$(VECTORS),"sh tests/check_vector.sh $(TEST_DRV) $(v)") \
           "sh tests/check_vector.sh $(GOLDEN_DRV) tests/vectors/pixel/golden.txt"

CHECK_DEPS  += $(TEST_BIN) $(TEST_DRV) $(GOLDEN_DRV)
CHECK_TESTS += $(C_TESTS)

.PHONY: check-c
check-c: $(TEST_BIN) $(TEST_DRV) $(GOLDEN_DRV)
	@sh tests/runner.sh $(C_TESTS)

# make check-tsan: the tests that start threads, built with
# ThreadSanitizer in a directory of their own; a data race report is a
# failure (halt_on_error: the test exits non-zero at the first one).
TSAN_B     ?= build-make-tsan
TSAN_TESTS := test_threads
.PHONY: check-tsan check-tsan-run
check-tsan:
	TSAN_OPTIONS=halt_on_error=1 \
	$(MAKE) B=$(TSAN_B) OPT=-O1 \
	  EXTRA_CFLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
	  EXTRA_LDFLAGS="-fsanitize=thread" check-tsan-run
check-tsan-run: $(patsubst %,$(B)/tests/%,$(TSAN_TESTS))
	@sh tests/runner.sh $(patsubst %,$(B)/tests/%,$(TSAN_TESTS))
CLEAN_DIRS += $(TSAN_B)
