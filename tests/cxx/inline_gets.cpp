// inline_gets.cpp - compiled at -O2 by tests/cxx/check_hpp.sh, which reads
// the object code: each wrapper below must call nothing but the C
// function it forwards to, in a handful of instructions (a load of the
// handle and a tail call): the per-sample calls of zerotwo.hpp cost what
// the C calls cost.
#include <zerotwo.hpp>

float hpp_get_1d(zt::sampler &s) { return s.get_1d(); }
zt::float2 hpp_get_2d(zt::sampler &s) { return s.get_2d(); }
zt::span<const float> hpp_get_1d_array(zt::sampler &s, std::int32_t n) { return s.get_1d_array(n); }
zt::span<const zt::float2> hpp_get_2d_array(zt::sampler &s, std::int32_t n) { return s.get_2d_array(n); }
bool hpp_start_next_sample(zt::sampler &s) { return s.start_next_sample(); }
bool hpp_set_sample_number(zt::sampler &s, std::int64_t i) { return s.set_sample_number(i); }
std::int64_t hpp_sample_number(const zt::sampler &s) { return s.sample_number(); }
