# tests/packaging/meson.build - the installed archive's symbols, as
# tests/packaging/packaging.mk checks them.
static_a = zerotwo.get_static_lib()
test('static-symbols', sh,
  args : [files('check_static_symbols.sh'), static_a, map, zerotwo_internal])
test('static-link', sh,
  args : [files('check_static_link.sh'), ' '.join(cc.cmd_array()),
          meson.project_source_root() / 'include', static_a, zerotwo_internal, map,
          meson.current_build_dir() / 'out'])
