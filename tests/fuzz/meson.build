# tests/fuzz/meson.build - the fuzz target's committed corpus replayed by a
# plain build (the same test as make check's).  The libFuzzer build itself
# is `make fuzz` / `make fuzz-ci` (tests/fuzz/fuzz.mk).
fuzz_replay = executable('fuzz_replay', 'fuzz_api.c', 'replay.c',
  dependencies : zerotwo_static_dep)
test('fuzz-replay', find_program('sh'),
  args : ['-c', '"$0" "$1"/*', fuzz_replay, meson.current_source_dir() / 'corpus'],
  timeout : 300)
