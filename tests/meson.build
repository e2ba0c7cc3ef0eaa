# tests/meson.build - the C tests; the same list as tests/tests.mk.
lib_inc = include_directories('../lib')
c_tests = [
  'test_status', 'test_options', 'test_stateless', 'test_pcg32',
  'test_pbrt3', 'test_lifecycle', 'test_kernel', 'test_owen', 'test_pixel',
  'test_hard_cases', 'test_bad_input', 'test_sample', 'test_shuffle', 'test_fake_handle',
  'test_large_n', 'test_status_order',
]
foreach t : c_tests
  exe = executable(t, t + '.c',
    include_directories : lib_inc,
    dependencies : zerotwo_static_dep)
  test(t, exe, timeout : 300)
endforeach

test('test_threads', executable('test_threads', 'test_threads.c',
  dependencies : [zerotwo_static_dep, dependency('threads')]), timeout : 300)

pixel_golden = executable('pixel_golden', 'pixel_golden.c',
  dependencies : zerotwo_static_dep)
test('pixel-golden', find_program('sh'),
  args : [files('check_vector.sh'), pixel_golden, files('vectors/pixel/golden.txt')])

pbrt3_stream = executable('pbrt3_stream', 'pbrt3_stream.c',
  dependencies : zerotwo_static_dep)
sh = find_program('sh')
foreach v : ['01', '02', '03', '04', '05', '06', '07', '08']
  test('pbrt3-vector-' + v, sh,
    args : [files('check_vector.sh'), pbrt3_stream,
            files('vectors/pbrt3/' + v + '.txt')])
endforeach
