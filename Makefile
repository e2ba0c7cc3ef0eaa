# zerotwo - GNU make build.  Same products and tests as meson.build.
#
#   make                 library (shared + static), pkg-config file, tools
#   make test            install what the tests need (as root), then make check's
#                        tests and meson's (meson test -C build) in one run
#   make check           every test of this build; ends with "N passed, N failed"
#   make check-sanitize  the C tests under ASan + UBSan
#   make install PREFIX=/usr/local DESTDIR=
#   make uninstall       (the same PREFIX and DESTDIR) removes what install put there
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
DOCDIR     ?= $(PREFIX)/share/doc/zerotwo
CMAKEDIR    = $(LIBDIR)/cmake/zerotwo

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
# STATIC: every object, the internal helpers global; what the tests,
# tools and benchmark link (never installed).  LIB_OBJ_LOCAL: the same
# objects as one object with the internal symbols local; both installed
# libraries are built from it, so libzerotwo.a hides what the .so hides.
STATIC   := $(B)/libzerotwo_internal.a
LIB_OBJ_LOCAL := $(B)/lib/zerotwo.o
LIB_A    := $(B)/libzerotwo.a
PC       := $(B)/zerotwo.pc

# Filled in by the fragments.
ALL_TARGETS     := $(SO_REAL) $(B)/$(SO_NAME) $(B)/libzerotwo.so $(LIB_A) $(PC)
CHECK_DEPS      :=
CHECK_TESTS     :=
INSTALL_TARGETS := install-lib install-cmake install-doc
CLEAN_DIRS      := $(B) build-make-san

.PHONY: all test check check-sanitize install install-lib install-cmake install-doc \
        uninstall clean
all: real-all

$(B)/lib/%.o: lib/%.c $(LIB_HDR) | $(B)/lib
	$(CC) $(ZT_CFLAGS) -fPIC -fvisibility=hidden -DZT_BUILDING -c $< -o $@

$(B)/lib $(B)/tests $(B)/tools $(B)/bench:
	mkdir -p $@

$(STATIC): $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $(LIB_OBJ)

$(LIB_OBJ_LOCAL): $(STATIC) scripts/localize.sh
	CC="$(CC)" sh scripts/localize.sh $@ $(STATIC)

$(SO_REAL): $(LIB_OBJ_LOCAL) lib/zerotwo.map
	$(CC) -shared $(ZT_CFLAGS) -Wl,-soname,$(SO_NAME) \
	  -Wl,--version-script=lib/zerotwo.map -o $@ $(LIB_OBJ_LOCAL) $(ZT_LDFLAGS)

$(B)/$(SO_NAME): $(SO_REAL)
	ln -sf libzerotwo.so.$(VERSION) $@
$(B)/libzerotwo.so: $(B)/$(SO_NAME)
	ln -sf $(SO_NAME) $@

$(LIB_A): $(LIB_OBJ_LOCAL)
	rm -f $@
	ar rcs $@ $(LIB_OBJ_LOCAL)

# The pkg-config and CMake files, as meson writes them (the same
# templates): paths relative to the prefix where they are under it, so an
# installed tree can move.  Written at install time, for that PREFIX.
REL_LIBDIR     = $(patsubst $(PREFIX)/%,%,$(LIBDIR))
REL_INCLUDEDIR = $(patsubst $(PREFIX)/%,%,$(INCLUDEDIR))
PC_SED = sed -e 's|@PREFIX@|$(PREFIX)|g' \
	    -e 's|@PC_LIBDIR@|$(patsubst $(PREFIX)/%,$${prefix}/%,$(LIBDIR))|g' \
	    -e 's|@PC_INCLUDEDIR@|$(patsubst $(PREFIX)/%,$${prefix}/%,$(INCLUDEDIR))|g' \
	    -e 's|@VERSION@|$(VERSION)|g'
CMAKE_SED = sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(REL_LIBDIR)|g' \
	    -e 's|@INCLUDEDIR@|$(REL_INCLUDEDIR)|g' -e 's|@VERSION@|$(VERSION)|g' \
	    -e 's|@SOVERSION@|$(SOVERSION)|g' \
	    -e "s|@SIZEOF_VOID_P@|$$(echo __SIZEOF_POINTER__ | $(CC) -E -P - | tail -n 1)|g"
CMAKE_IN := cmake/zerotwoConfig.cmake.in cmake/zerotwoConfigVersion.cmake.in
DOC_FILES := LICENSE NOTICE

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
include tests/packaging/packaging.mk
include tests/cxx/cxx.mk

real-all: $(ALL_TARGETS)

check: $(ALL_TARGETS) $(CHECK_DEPS)
	@sh tests/runner.sh $(CHECK_TESTS)

# The README's test command: check (and install, as root) what the tests
# need, say so, then every test of both build systems: make check's, and
# meson's whole suite (meson test -C $(MESON_BUILD), set up there if it
# is not yet) as one more entry.  Ends with the runner's summary line.
MESON_BUILD ?= build
test:
	@sh scripts/deps.sh test
	@$(MAKE) --no-print-directory check-both

.PHONY: check-both
check-both: $(ALL_TARGETS) $(CHECK_DEPS)
	@sh tests/runner.sh $(CHECK_TESTS) "sh scripts/meson_check.sh $(MESON_BUILD)"

# The C tests again, built with ASan + UBSan; any report is fatal.
# allocator_may_return_null: the limit tests ask for huge blocks on purpose.
check-sanitize:
	ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1 \
	UBSAN_OPTIONS=print_stacktrace=1 \
	$(MAKE) B=build-make-san OPT=-O1 \
	  EXTRA_CFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
	  EXTRA_LDFLAGS="-fsanitize=address,undefined" check-c

install-lib: $(SO_REAL) $(B)/$(SO_NAME) $(B)/libzerotwo.so $(LIB_A) $(PC)
	install -d $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR)/pkgconfig
	install -m 644 include/zerotwo.h include/zerotwo.hpp $(DESTDIR)$(INCLUDEDIR)/
	install -m 755 $(SO_REAL) $(DESTDIR)$(LIBDIR)/
	ln -sf libzerotwo.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SO_NAME)
	ln -sf $(SO_NAME) $(DESTDIR)$(LIBDIR)/libzerotwo.so
	install -m 644 $(LIB_A) $(DESTDIR)$(LIBDIR)/
	$(PC_SED) zerotwo.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/zerotwo.pc

install-cmake: $(CMAKE_IN)
	install -d $(DESTDIR)$(CMAKEDIR)
	$(CMAKE_SED) cmake/zerotwoConfig.cmake.in > $(DESTDIR)$(CMAKEDIR)/zerotwoConfig.cmake
	$(CMAKE_SED) cmake/zerotwoConfigVersion.cmake.in > $(DESTDIR)$(CMAKEDIR)/zerotwoConfigVersion.cmake

install-doc: $(DOC_FILES)
	install -d $(DESTDIR)$(DOCDIR)
	install -m 644 $(DOC_FILES) $(DESTDIR)$(DOCDIR)/

install: $(INSTALL_TARGETS)

# What install would put there is found by installing into a scratch
# DESTDIR with the same variables (every fragment's install-* included);
# those files and links are removed, and the directories of zerotwo's own
# (lib/cmake/zerotwo, share/doc/zerotwo) if empty; shared directories
# (bin, lib, share/man/man3, ...) stay.
UNINSTALL_STAGE = $(abspath $(B))/uninstall-stage
uninstall:
	rm -rf $(UNINSTALL_STAGE)
	$(MAKE) --no-print-directory -s install DESTDIR=$(UNINSTALL_STAGE) >/dev/null
	sh scripts/uninstall.sh $(UNINSTALL_STAGE) "$(DESTDIR)" $(CMAKEDIR) $(DOCDIR)
	rm -rf $(UNINSTALL_STAGE)

clean:
	rm -rf $(CLEAN_DIRS)
