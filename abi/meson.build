# abi/meson.build - the stable-ABI checks, as abi/abi.mk: exported symbols
# == lib/zerotwo.map, abidiff against the baseline (a SKIP message where
# abigail-tools is absent), and the compatibility callers of tests/compat/.
abi_sh = find_program('sh')
abi_baseline = files('libzerotwo.abi')
abi_inc = meson.project_source_root() / 'include'
shared = zerotwo.get_shared_lib()

test('abi-symbols', abi_sh, args : [files('check_symbols.sh'), shared, map])
test('abi-diff', abi_sh,
  args : [files('check_abi.sh'), '--skip-missing', abi_baseline, shared, abi_inc])

# meson compile -C build abi-check / abi-baseline, as make abi-check /
# make abi-baseline.
run_target('abi-check',
  command : [abi_sh, files('check_abi.sh'), abi_baseline, shared, abi_inc])
abidw = find_program('abidw', required : false)
if abidw.found()
  run_target('abi-baseline',
    command : [abidw, '--no-corpus-path', '--no-comp-dir-path',
               '--headers-dir', abi_inc, '--drop-private-types', '--out-file',
               meson.current_source_dir() / 'libzerotwo.abi', shared])
endif

# Linked against the shared library: the ABI is what they test.
compat_old = executable('compat_old_layout', '../tests/compat/old_layout.c',
  dependencies : zerotwo_dep)
test('compat-old-layout', compat_old)
if add_languages('cpp', required : false, native : false)
  compat_cxx = executable('compat_header_cxx', '../tests/compat/header_cxx.cpp',
    dependencies : zerotwo_dep, override_options : ['cpp_std=c++11'])
  test('compat-header-cxx', compat_cxx)
else
  warning('no C++ compiler: the header is not compiled as C++')
endif
