/* consumer.c - a C program built by CMake against an installed zerotwo. */
#include <stdio.h>
#include <zerotwo.h>

int main(void)
{
    zt_options o;
    zt_sampler *s;
    zt_float2 p;
    zt_options_init(&o);
    o.samples_per_pixel = 16;
    if (zt_version() != ZT_VERSION_NUMBER || zt_sampler_create(&o, &s) != ZT_OK)
        return 1;
    if (zt_start_pixel(s, 2, 3) != ZT_OK)
        return 2;
    p = zt_get_2d(s);
    zt_sampler_destroy(s);
    printf("cmake consumer (C): zerotwo %s: %g %g\n", zt_version_string(), p.x, p.y);
    return !(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
}
