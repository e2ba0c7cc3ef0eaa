# tests/packaging/packaging.mk - the installed archive's symbols (included
# by the top Makefile); tests/packaging/meson.build runs the same.
#
#   make check-subproject   zerotwo as a meson subproject of a small parent,
#                           default_library static and shared (CI)
# (the CMake and pkg-config consumers, the make/meson install trees and
# make uninstall: scripts/check_install.sh)

PACKAGING_TESTS := \
  "sh tests/packaging/check_static_symbols.sh $(LIB_A) lib/zerotwo.map $(STATIC)" \
  "sh tests/packaging/check_static_link.sh '$(CC)' include $(LIB_A) $(STATIC) lib/zerotwo.map $(B)/packaging"

CHECK_DEPS  += $(LIB_A) $(STATIC)
CHECK_TESTS += $(PACKAGING_TESTS)

.PHONY: check-subproject
check-subproject:
	sh tests/packaging/check_subproject.sh
