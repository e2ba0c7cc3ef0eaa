# bindings/python/meson.build - the Python bindings' tests, as python.mk
# runs them: the whole pytest suite as one test, against the shared
# library of this build.
python3 = find_program('python3')
zt_shared = zerotwo.get_shared_lib()
test('python', python3,
  args : ['-m', 'pytest', '-q', '-p', 'no:cacheprovider',
          meson.project_source_root() / 'tests' / 'python'],
  env : {'ZEROTWO_LIBRARY' : zt_shared.full_path(),
         'PYTHONDONTWRITEBYTECODE' : '1'},
  depends : zt_shared,
  workdir : meson.project_source_root(),
  timeout : 600)
