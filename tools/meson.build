# tools/meson.build - zt-pattern and zt-render (when OpenEXR and libpng
# are found) and their tests; the same as tools/tools.mk.
tools_scene = static_library('zt_tools_scene', 'scene.c', 'render.c',
  dependencies : zerotwo_static_dep)
tools_scene_dep = declare_dependency(link_with : tools_scene,
  dependencies : zerotwo_static_dep)

test('tools-scene', executable('test_scene', 'tests/test_scene.c',
  dependencies : tools_scene_dep), timeout : 300)
test('tools-render', executable('test_render', 'tests/test_render.c',
  dependencies : tools_scene_dep), timeout : 300)

# OpenEXR's C core library only (not the C++ ones the .pc file lists);
# its headers as system headers (anonymous unions vs -Wpedantic).
exr_pc = dependency('OpenEXR', required : false, include_type : 'system')
png_dep = dependency('libpng', required : false)
if exr_pc.found() and png_dep.found()
  exr_core = cc.find_library(
    'OpenEXRCore' + exr_pc.get_variable(pkgconfig : 'libsuffix', default_value : ''),
    dirs : [exr_pc.get_variable(pkgconfig : 'libdir')], required : false)
  if exr_core.found()
    exr_dep = [exr_pc.partial_dependency(compile_args : true, includes : true), exr_core]
    imageio = static_library('zt_tools_imageio', 'imageio.c',
      dependencies : [exr_dep, png_dep])
    imageio_dep = declare_dependency(link_with : imageio,
      dependencies : [exr_dep, png_dep, libm])
    zt_render = executable('zt-render', 'zt-render.c',
      dependencies : [tools_scene_dep, imageio_dep], install : true)
    zt_pattern = executable('zt-pattern', 'zt-pattern.c',
      dependencies : [imageio_dep, zerotwo_static_dep], install : true)
    test('tools-imageio', executable('test_imageio', 'tests/test_imageio.c',
      dependencies : imageio_dep), args : [meson.current_build_dir()])
    test('tools-cli', find_program('sh'),
      args : [files('tests/cli.sh'), meson.current_build_dir()],
      depends : [zt_render, zt_pattern], timeout : 120)
  endif
endif
if not (exr_pc.found() and png_dep.found())
  message('zt-pattern and zt-render not built: OpenEXR or libpng not found (sh scripts/deps.sh demo)')
endif
