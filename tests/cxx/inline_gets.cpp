// inline_gets.cpp - compiled at -O2 by tests/cxx/check_hpp.sh, which reads
// the object code: each hpp_NAME below may call nothing but zt_NAME;
// hpp_get_1d, hpp_get_2d and hpp_sample_number must be a load of the
// handle and a tail call, the others one call in a few instructions (the
// span's size, the int-to-bool test): the per-sample calls of
// zerotwo.hpp cost what the C calls cost.
#include <zerotwo.hpp>

float hpp_get_1d(zt::sampler &s) { return s.get_1d(); }
zt::float2 hpp_get_2d(zt::sampler &s) { return s.get_2d(); }
zt::span<const float> hpp_get_1d_array(zt::sampler &s, std::int32_t n) { return s.get_1d_array(n); }
zt::span<const zt::float2> hpp_get_2d_array(zt::sampler &s, std::int32_t n) { return s.get_2d_array(n); }
bool hpp_start_next_sample(zt::sampler &s) { return s.start_next_sample(); }
bool hpp_set_sample_number(zt::sampler &s, std::int64_t i) { return s.set_sample_number(i); }
std::int64_t hpp_sample_number(const zt::sampler &s) { return s.sample_number(); }
