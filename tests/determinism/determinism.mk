# tests/determinism/determinism.mk - make check-determinism: the fixed
# call set of tests/determinism/digest.c gives the same bits from the make
# and meson builds, with gcc and clang, at -O0 and -O2 (8 builds in
# scratch directories under /tmp; about a minute).
.PHONY: check-determinism
check-determinism:
	sh tests/determinism/run.sh
