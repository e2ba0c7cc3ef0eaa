// consumer.cpp - a C++11 program built by CMake against an installed
// zerotwo, through zerotwo.hpp.
#include <zerotwo.hpp>

#include <cstdio>
#include <vector>

int main()
{
    zt::options o;
    o.samples_per_pixel = 16;
    zt::sampler s(o);
    s.start_pixel(2, 3);
    std::vector<zt::float2> film(16);
    s.pixel_2d(0, film);
    zt::float2 p = s.get_2d();
    try {
        s.request_1d_array(4); // after start_pixel: bad_state
        return 1;
    } catch (const zt::error &e) {
        if (e.code() != zt::errc::bad_state)
            return 2;
    }
    std::printf("cmake consumer (C++): zerotwo %s: %g %g\n", zt::version_string(), p.x, p.y);
    return !(p.x == film[0].x && p.y == film[0].y);
}
