# zerotwo - meson build.  Same products and tests as the Makefile.
project('zerotwo', 'c',
  version : '1.1.0',
  license : 'MIT',
  meson_version : '>= 0.61',
  default_options : ['c_std=c99', 'warning_level=3', 'werror=true',
                     'buildtype=debugoptimized', 'b_ndebug=false',
                     'libdir=lib'])

fs = import('fs')
cc = meson.get_compiler('c')
# No FMA contraction: the same bits from every build.
add_project_arguments('-ffp-contract=off', language : 'c')

inc = include_directories('include')
map = files('lib/zerotwo.map')
lib_src = files(
  'lib/graycode.c', 'lib/kernel.c', 'lib/options.c', 'lib/pbrt3.c', 'lib/pcg32.c',
  'lib/pixel.c', 'lib/sample.c', 'lib/sampler.c', 'lib/status.c', 'lib/stream.c')

zerotwo = both_libraries('zerotwo', lib_src,
  include_directories : inc,
  c_args : ['-DZT_BUILDING'],
  gnu_symbol_visibility : 'hidden',
  link_args : ['-Wl,--version-script=' + meson.current_source_dir() / 'lib/zerotwo.map'],
  link_depends : map,
  version : meson.project_version(),
  soversion : '1',
  install : true)
install_headers('include/zerotwo.h')

pkg = import('pkgconfig')
pkg.generate(zerotwo.get_shared_lib(),
  name : 'zerotwo',
  filebase : 'zerotwo',
  description : '(0,2)-sequence samples for renderers, pixel by pixel')

libm = cc.find_library('m', required : false)
# Tests (and the tools' internals) link the static library: they may
# reach the internal helpers, which the shared one hides.
zerotwo_static_dep = declare_dependency(
  link_with : zerotwo.get_static_lib(), include_directories : inc,
  dependencies : libm)
zerotwo_dep = declare_dependency(
  link_with : zerotwo.get_shared_lib(), include_directories : inc)

subdir('tests')
foreach part : ['tools', 'man', 'abi', 'bindings/python', 'bench', 'tests/fuzz']
  if fs.exists(part / 'meson.build')
    subdir(part)
  endif
endforeach
