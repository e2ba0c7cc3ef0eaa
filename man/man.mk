# man/man.mk - the man pages (included by the top Makefile).
#
#   make man-check     lint, render, names, SYNOPSIS, example, install
#   make install-man   (part of make install) pages + a link per .Nm name
#
# Every page under man/ is linted and installed, man1 included.

MAN_PAGES  := $(sort $(wildcard man/man1/*.1 man/man3/*.3 man/man7/*.7))
MAN3_PAGES := $(sort $(wildcard man/man3/*.3))

MAN_TESTS := \
  "sh man/check_lint.sh $(MAN_PAGES)" \
  "sh man/check_render.sh $(MAN_PAGES)" \
  "sh man/check_names.sh lib/zerotwo.map $(MAN3_PAGES)" \
  "sh man/check_synopsis.sh include/zerotwo.h lib/zerotwo.map $(MAN3_PAGES)" \
  "sh man/check_example.sh man/man3/zerotwo.3 $(B)/man '$(CC)' include $(B)" \
  "sh man/check_install.sh $(B)/man-install $(MAN_PAGES)"

CHECK_DEPS      += $(B)/libzerotwo.so
CHECK_TESTS     += $(MAN_TESTS)
INSTALL_TARGETS += install-man

.PHONY: man-check install-man
man-check: $(B)/libzerotwo.so
	@sh tests/runner.sh $(MAN_TESTS)

install-man:
	sh man/install.sh $(DESTDIR)$(MANDIR) $(MAN_PAGES)
