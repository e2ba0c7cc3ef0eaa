# zerotwo - meson build.  Same products and tests as the Makefile.
#
# As a subproject (dependency('zerotwo', fallback : 'zerotwo'), or
# subproject('zerotwo')) it builds and installs the library, its headers
# and zerotwo.pc only, with the parent's default_library, and adds no
# -Werror; everything else (tests, tools, bench, man pages, ABI checks,
# the CMake package, the docs) belongs to the top-level build.
#
# No werror and no default_library here: a subproject's default_options
# win over the parent's, so they would be forced on every consumer.  The
# top-level build gets -Werror from the `strict` option instead and
# always builds both libraries (the same install tree as make install).
project('zerotwo', 'c',
  version : '1.1.0',
  license : 'MIT',
  meson_version : '>= 0.61',
  default_options : ['c_std=c99', 'warning_level=3',
                     'buildtype=debugoptimized', 'b_ndebug=false',
                     'libdir=lib'])

top_level = not meson.is_subproject()
fs = import('fs')
cc = meson.get_compiler('c')
sh = find_program('sh')
# No FMA contraction: the same bits from every build.
add_project_arguments('-ffp-contract=off', language : 'c')
if top_level and get_option('strict')
  # meson says "consider the built-in werror option": that one would be
  # forced on a parent project (see above).
  add_project_arguments('-Werror', language : 'c')
endif

inc = include_directories('include')
map = files('lib/zerotwo.map')
# Every lib/*.c (the Makefile takes them by wildcard): add new files here.
lib_src = files(
  'lib/graycode.c', 'lib/kernel.c', 'lib/options.c', 'lib/pbrt3.c', 'lib/pcg32.c',
  'lib/pixel.c', 'lib/sample.c', 'lib/sampler.c', 'lib/status.c', 'lib/stream.c')

# The objects, compiled once (PIC, internal functions hidden), as an
# archive that is never installed: the tests, tools and benchmark link it
# to reach the internal helpers.
zerotwo_internal = static_library('zerotwo_internal', lib_src,
  include_directories : inc,
  c_args : ['-DZT_BUILDING'],
  gnu_symbol_visibility : 'hidden',
  pic : true,
  install : false)

# The same objects as one relocatable object with every hidden symbol
# made local (scripts/localize.sh: ld -r, objcopy --localize-hidden):
# both installed libraries are built from it, so libzerotwo.a, like
# libzerotwo.so, defines only the symbols of lib/zerotwo.map.
objcopy = find_program('objcopy')
zerotwo_obj = custom_target('zerotwo-localized',
  input : zerotwo_internal,
  output : 'zerotwo.o',
  command : [sh, files('scripts/localize.sh'), '@OUTPUT@', '@INPUT@'],
  env : {'CC' : ' '.join(cc.cmd_array()), 'OBJCOPY' : objcopy.full_path()})

zerotwo_lib_kwargs = {
  'link_args' : ['-Wl,--version-script=' + meson.current_source_dir() / 'lib/zerotwo.map'],
  'link_depends' : map,
  'version' : meson.project_version(),
  'soversion' : '1',
  'install' : true,
}
if top_level
  zerotwo = both_libraries('zerotwo', zerotwo_obj, kwargs : zerotwo_lib_kwargs)
  zerotwo_public = zerotwo.get_shared_lib()
else
  # default_library decides: shared, static or both (then zerotwo_dep
  # links the shared one, as meson does for both_libraries).
  zerotwo_public = library('zerotwo', zerotwo_obj, kwargs : zerotwo_lib_kwargs)
endif
install_headers('include/zerotwo.h', 'include/zerotwo.hpp')

# The same pkg-config and CMake files as make install writes (one
# template each, the same substitutions): paths relative to the prefix.
prefix = get_option('prefix')
libdir = get_option('libdir')
includedir = get_option('includedir')
rel_libdir = libdir.startswith('/') ? libdir : '${prefix}' / libdir
rel_includedir = includedir.startswith('/') ? includedir : '${prefix}' / includedir
pc_conf = configuration_data({
  'PREFIX' : prefix,
  'PC_LIBDIR' : rel_libdir,
  'PC_INCLUDEDIR' : rel_includedir,
  'VERSION' : meson.project_version(),
})
configure_file(input : 'zerotwo.pc.in', output : 'zerotwo.pc',
  configuration : pc_conf, install_dir : libdir / 'pkgconfig')

libm = cc.find_library('m', required : false)
# Tests (and the tools' internals) link the internal archive: they may
# reach the internal helpers, which the installed libraries hide.
zerotwo_static_dep = declare_dependency(
  link_with : zerotwo_internal, include_directories : inc,
  dependencies : libm)
zerotwo_dep = declare_dependency(
  link_with : zerotwo_public, include_directories : inc,
  version : meson.project_version())
meson.override_dependency('zerotwo', zerotwo_dep)

if not top_level
  subdir_done()
endif

cmake_conf = configuration_data({
  'PREFIX' : prefix,
  'VERSION' : meson.project_version(),
  'SOVERSION' : '1',
  'LIBDIR' : libdir,
  'INCLUDEDIR' : includedir,
  'SIZEOF_VOID_P' : cc.sizeof('void*').to_string(),
})
foreach f : ['zerotwoConfig.cmake', 'zerotwoConfigVersion.cmake']
  configure_file(input : 'cmake' / f + '.in', output : f,
    configuration : cmake_conf, install_dir : libdir / 'cmake' / 'zerotwo')
endforeach
install_data('LICENSE', 'NOTICE',
  install_dir : get_option('datadir') / 'doc' / 'zerotwo')

subdir('tests')
foreach part : ['tools', 'man', 'abi', 'bindings/python', 'bench', 'tests/fuzz',
                'tests/packaging', 'tests/cxx']
  if fs.exists(part / 'meson.build')
    subdir(part)
  endif
endforeach
