# tests/fuzz/fuzz.mk - the libFuzzer target, the corpus replay, and the
# C tests under valgrind (included by the top Makefile).
#
#   make fuzz FUZZ_SECONDS=600   fuzz for that long (new inputs go to
#                                $(FUZZ_B)/corpus, findings to $(FUZZ_B)/)
#   make fuzz-ci                 a fixed number of executions (FUZZ_RUNS,
#                                at least 10^6, over FUZZ_CI_PROCS processes)
#                                from the committed corpus; fails on any
#                                finding; the first stateless call at n
#                                near 2^32 runs to the end (FUZZ_FULL_N of
#                                them; 10-40 s each)
#   make check-valgrind          every C test of tests/tests.mk and the
#                                corpus replay under valgrind: no error,
#                                no definite or indirect leak
#
# The target needs clang with libFuzzer (Debian: clang, libclang-rt-14-dev).
# The corpus replay (make check) needs only $(CC).

FUZZ_CC      ?= clang
FUZZ_B       ?= $(B)/fuzz
FUZZ_SECONDS ?= 60
FUZZ_RUNS    ?= 1000000
FUZZ_SEED    ?= 1
FUZZ_CORPUS  := tests/fuzz/corpus
FUZZ_SRC     := tests/fuzz/fuzz_api.c
FUZZ_BIN     := $(FUZZ_B)/fuzz_api
FUZZ_REPLAY  := $(B)/tests/fuzz_replay
FUZZ_CFLAGS   = -std=c99 -Wall -Wextra -Wpedantic -Werror -ffp-contract=off \
  -O2 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=all -Iinclude -Ilib
# libFuzzer: bounded input, memory and time per input; stop on the first
# finding and leave the reproducer in $(FUZZ_B)/.
FUZZ_ARGS     = -rss_limit_mb=2048 \
  -artifact_prefix=$(FUZZ_B)/ -print_final_stats=1
FUZZ_TIMEOUT    ?= 10
# fuzz-ci's inputs take milliseconds, but for the FUZZ_FULL_N calls of
# 2^32 points (ZT_FUZZ_FULL_N, tests/fuzz/fuzz_api.c).
FUZZ_FULL_N     ?= 1
FUZZ_CI_TIMEOUT ?= 120
# Longer programs when fuzzing by hand; CI keeps them short to run 10^6
# executions in a few minutes.
FUZZ_MAX_LEN    ?= 2048
FUZZ_CI_MAX_LEN ?= 512
VALGRIND      = valgrind -q --error-exitcode=1 --leak-check=full \
  --errors-for-leak-kinds=definite,indirect
VG_DRV        := $(B)/tests/vg-pbrt3_stream

.PHONY: fuzz fuzz-ci check-valgrind

$(FUZZ_B):
	mkdir -p $@

# The library is compiled in (instrumented), not linked from $(STATIC).
$(FUZZ_BIN): $(FUZZ_SRC) tests/bigbuf.h $(LIB_SRC) $(LIB_HDR) | $(FUZZ_B)
	$(FUZZ_CC) $(FUZZ_CFLAGS) $(FUZZ_SRC) $(LIB_SRC) -lm -o $@

fuzz: $(FUZZ_BIN)
	mkdir -p $(FUZZ_B)/corpus
	$(FUZZ_BIN) $(FUZZ_ARGS) -timeout=$(FUZZ_TIMEOUT) -max_len=$(FUZZ_MAX_LEN) \
	  -max_total_time=$(FUZZ_SECONDS) $(FUZZ_B)/corpus $(FUZZ_CORPUS)

# FUZZ_RUNS executions in FUZZ_CI_PROCS processes at once (one per core),
# each from the committed corpus (only read) into a scratch one.
FUZZ_CI_PROCS ?= $(shell n=$$(nproc 2>/dev/null || echo 1); [ $$n -gt 2 ] && n=2; echo $$n)
fuzz-ci: $(FUZZ_BIN)
	@sh tests/fuzz/fuzz_ci.sh $(FUZZ_BIN) $(FUZZ_CORPUS) $(FUZZ_B) $(FUZZ_RUNS) \
	  $(FUZZ_CI_PROCS) $(FUZZ_SEED) $(FUZZ_FULL_N) -rss_limit_mb=2048 -print_final_stats=1 \
	  -timeout=$(FUZZ_CI_TIMEOUT) -max_len=$(FUZZ_CI_MAX_LEN)

# The corpus replayed by a plain build: one test of make check.
$(FUZZ_REPLAY): $(FUZZ_SRC) tests/fuzz/replay.c tests/bigbuf.h $(STATIC) | $(B)/tests
	$(CC) $(ZT_CFLAGS) $(FUZZ_SRC) tests/fuzz/replay.c -o $@ $(STATIC) -lm $(ZT_LDFLAGS)

CHECK_DEPS  += $(FUZZ_REPLAY)
CHECK_TESTS += "$(FUZZ_REPLAY) $(FUZZ_CORPUS)/*"

# check_vector.sh runs its driver as one word: a wrapper puts valgrind
# in front of it.
$(VG_DRV): $(TEST_DRV) tests/fuzz/fuzz.mk
	printf '#!/bin/sh\nexec $(VALGRIND) %s "$$@"\n' "$(abspath $(TEST_DRV))" > $@
	chmod +x $@

# The same programs as tests/tests.mk's C_TESTS, each run by valgrind, but
# test_shuffle, a statistics test (~2 s of arithmetic, minutes under
# valgrind) whose memory use is the other tests' (zt_pixel_2d into a
# buffer), and test_large_n (2^32-point calls: hours); the replay without
# its calls at n near 2^32, whose guarded buffer memcheck reports (a write
# to PROT_NONE pages, before the fault that moves the window).
VG_TESTS := $(foreach t,$(filter-out $(B)/tests/test_shuffle $(B)/tests/test_large_n,$(TEST_BIN)),"$(VALGRIND) $(t)") \
  $(foreach v,$(VECTORS),"sh tests/check_vector.sh $(VG_DRV) $(v)") \
  "ZT_FUZZ_HUGE=0 $(VALGRIND) $(FUZZ_REPLAY) $(FUZZ_CORPUS)/*"

check-valgrind: $(TEST_BIN) $(TEST_DRV) $(VG_DRV) $(FUZZ_REPLAY)
	@sh tests/runner.sh $(VG_TESTS)

# The C tests under ASan + UBSan built by clang, in a directory of their
# own (check-sanitize's is fixed to build-make-san, so a second run there
# with CC=clang would only rerun the gcc objects).
SAN_CLANG_B ?= build-make-san-clang
.PHONY: check-sanitize-clang
check-sanitize-clang:
	ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1 \
	UBSAN_OPTIONS=print_stacktrace=1 \
	$(MAKE) B=$(SAN_CLANG_B) CC=clang OPT=-O1 \
	  EXTRA_CFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
	  EXTRA_LDFLAGS="-fsanitize=address,undefined" check-c
CLEAN_DIRS += $(SAN_CLANG_B)
