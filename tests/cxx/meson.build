# tests/cxx/meson.build - zerotwo.hpp with g++ and clang++, C++11 and
# C++17, as tests/cxx/cxx.mk runs it (the script compiles: no C++
# language is enabled in this build for it).
test('cxx-hpp', sh,
  args : [files('check_hpp.sh'), meson.current_build_dir() / 'out',
          meson.project_source_root(), meson.project_build_root()],
  depends : zerotwo.get_shared_lib(),
  timeout : 300)
