# zerotwo - GNU make build.  Same products and tests as meson.build.
#
#   make                 library (shared + static), pkg-config file, tools
#   make test            check/install the test dependencies, then make check
#   make check           every test; ends with "N passed, N failed"
#   make check-sanitize  the C tests under ASan + UBSan
#   make install PREFIX=/usr/local DESTDIR=
#   make clean
#
# Parts of the build live beside what they build (tests/tests.mk, ...);
# each adds to the variables below.

VERSION    := 1.1.0
SOVERSION  := 1
PREFIX     ?= /usr/local
DESTDIR    ?=
LIBDIR     ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
BINDIR     ?= $(PREFIX)/bin
MANDIR     ?= $(PREFIX)/share/man

CC      ?= cc
B       ?= build-make
OPT     ?= -O2
CFLAGS  ?= $(OPT) -g
# C99, warnings as errors, no FMA contraction (same bits everywhere).
WARN     = -std=c99 -Wall -Wextra -Wpedantic -Werror
ZT_CFLAGS = $(WARN) -ffp-contract=off $(CFLAGS) $(EXTRA_CFLAGS) -Iinclude
LDFLAGS ?=
ZT_LDFLAGS = $(LDFLAGS) $(EXTRA_LDFLAGS)

LIB_SRC  := $(wildcard lib/*.c)
LIB_OBJ  := $(patsubst lib/%.c,$(B)/lib/%.o,$(LIB_SRC))
LIB_HDR  := include/zerotwo.h $(wildcard lib/*.h)
SO_REAL  := $(B)/libzerotwo.so.$(VERSION)
SO_NAME  := libzerotwo.so.$(SOVERSION)
STATIC   := $(B)/libzerotwo.a
PC       := $(B)/zerotwo.pc

# Filled in by the fragments.
ALL_TARGETS     := $(SO_REAL) $(B)/$(SO_NAME) $(B)/libzerotwo.so $(STATIC) $(PC)
CHECK_DEPS      :=
CHECK_TESTS     :=
INSTALL_TARGETS := install-lib
CLEAN_DIRS      := $(B) build-make-san

.PHONY: all test check check-sanitize install install-lib clean
all: real-all

$(B)/lib/%.o: lib/%.c $(LIB_HDR) | $(B)/lib
	$(CC) $(ZT_CFLAGS) -fPIC -fvisibility=hidden -DZT_BUILDING -c $< -o $@

$(B)/lib $(B)/tests $(B)/tools $(B)/bench:
	mkdir -p $@

$(SO_REAL): $(LIB_OBJ) lib/zerotwo.map
	$(CC) -shared $(ZT_CFLAGS) -Wl,-soname,$(SO_NAME) \
	  -Wl,--version-script=lib/zerotwo.map -o $@ $(LIB_OBJ) $(ZT_LDFLAGS)

$(B)/$(SO_NAME): $(SO_REAL)
	ln -sf libzerotwo.so.$(VERSION) $@
$(B)/libzerotwo.so: $(B)/$(SO_NAME)
	ln -sf $(SO_NAME) $@

$(STATIC): $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $(LIB_OBJ)

PC_SED = sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' -e 's|@VERSION@|$(VERSION)|g'

$(PC): zerotwo.pc.in Makefile | $(B)/lib
	$(PC_SED) zerotwo.pc.in > $@

include tests/tests.mk
-include tools/tools.mk
-include man/man.mk
-include abi/abi.mk
-include bindings/python/python.mk
-include bench/bench.mk
-include tests/fuzz/fuzz.mk
-include tests/determinism/determinism.mk

real-all: $(ALL_TARGETS)

check: $(ALL_TARGETS) $(CHECK_DEPS)
	@sh tests/runner.sh $(CHECK_TESTS)

# The README's test command: check (and install, as root) what the tests
# need, say so, then build and run every test.  Ends with the runner's
# summary line.
test:
	@sh scripts/deps.sh test
	@$(MAKE) --no-print-directory check

# The C tests again, built with ASan + UBSan; any report is fatal.
# allocator_may_return_null: the limit tests ask for huge blocks on purpose.
check-sanitize:
	ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1 \
	UBSAN_OPTIONS=print_stacktrace=1 \
	$(MAKE) B=build-make-san OPT=-O1 \
	  EXTRA_CFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
	  EXTRA_LDFLAGS="-fsanitize=address,undefined" check-c

install-lib: $(SO_REAL) $(B)/$(SO_NAME) $(B)/libzerotwo.so $(STATIC) $(PC)
	install -d $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR)/pkgconfig
	install -m 644 include/zerotwo.h $(DESTDIR)$(INCLUDEDIR)/
	install -m 755 $(SO_REAL) $(DESTDIR)$(LIBDIR)/
	ln -sf libzerotwo.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SO_NAME)
	ln -sf $(SO_NAME) $(DESTDIR)$(LIBDIR)/libzerotwo.so
	install -m 644 $(STATIC) $(DESTDIR)$(LIBDIR)/
	$(PC_SED) zerotwo.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/zerotwo.pc

install: $(INSTALL_TARGETS)

clean:
	rm -rf $(CLEAN_DIRS)
