/* options.c - defaults, size-tagged reading of older and newer layouts,
 * and validation of zt_options. */
#include <string.h>

#include "internal.h"

void zt_options_init(zt_options *o)
{
    if (!o)
        return;
    memset(o, 0, sizeof *o);
    o->struct_size = (uint32_t)sizeof *o;
    o->mode = ZT_MODE_PIXEL;
    o->scramble = ZT_SCRAMBLE_DEFAULT;
    o->sampled_dimensions = 4;
    o->samples_per_pixel = 16;
}

/* Copy field f from the caller's bytes when struct_size covers it whole. */
#define ZT_READ_FIELD(f)                                                   \
    do {                                                                   \
        if (offsetof(zt_options, f) + sizeof(out->f) <= size)              \
            memcpy(&out->f, (const unsigned char *)in + offsetof(zt_options, f), \
                   sizeof(out->f));                                        \
    } while (0)

#define ZT_KNOWN_FLAGS \
    (ZT_FLAG_EXACT_SPP | ZT_FLAG_NO_SHUFFLE | ZT_FLAG_FALLBACK_X_FIRST | ZT_FLAG_BLUE_NOISE)

zt_status zt_options_read(const zt_options *in, zt_options *out,
                          int64_t *rounded_from)
{
    size_t size;
    uint32_t struct_size;
    int64_t spp, rounded;

    zt_options_init(out);
    *rounded_from = 0;
    if (in) {
        memcpy(&struct_size, in, sizeof struct_size);
        if (struct_size < 8u || struct_size > 4096u)
            return ZT_ERR_INVALID_ARGUMENT;
        size = struct_size;
        if (size > sizeof(zt_options)) {
            /* A newer caller: we accept what we do not know only if it
             * is zero, that is, the newer fields' "off" value. */
            const unsigned char *extra = (const unsigned char *)in;
            size_t i;
            for (i = sizeof(zt_options); i < size; ++i)
                if (extra[i] != 0)
                    return ZT_ERR_UNSUPPORTED;
        }
        ZT_READ_FIELD(mode);
        ZT_READ_FIELD(scramble);
        ZT_READ_FIELD(sampled_dimensions);
        ZT_READ_FIELD(flags);
        ZT_READ_FIELD(reserved);
        ZT_READ_FIELD(samples_per_pixel);
        ZT_READ_FIELD(seed);
        ZT_READ_FIELD(log);
        ZT_READ_FIELD(log_user);
        out->struct_size = (uint32_t)sizeof *out;
    }

    if (out->mode != ZT_MODE_PIXEL && out->mode != ZT_MODE_PBRT3)
        return ZT_ERR_INVALID_ARGUMENT;
    if (out->scramble < ZT_SCRAMBLE_DEFAULT || out->scramble > ZT_SCRAMBLE_NONE)
        return ZT_ERR_INVALID_ARGUMENT;
    if ((out->flags & ~(uint32_t)ZT_KNOWN_FLAGS) != 0 || out->reserved != 0)
        return ZT_ERR_INVALID_ARGUMENT;
    if (out->mode == ZT_MODE_PBRT3 && out->sampled_dimensions < 0)
        return ZT_ERR_INVALID_ARGUMENT;

    spp = out->samples_per_pixel;
    if (spp <= 0)
        return ZT_ERR_INVALID_ARGUMENT;
    /* The largest spp of both modes is 2^31 (PBRT3: spp * 1 <= 2^31). */
    if (spp > ZT_PIXEL_MAX_SPP)
        return ZT_ERR_TOO_LARGE;
    rounded = 1;
    while (rounded < spp)
        rounded <<= 1;
    if (rounded != spp) {
        if (out->flags & ZT_FLAG_EXACT_SPP)
            return ZT_ERR_INVALID_ARGUMENT;
        *rounded_from = spp;
        out->samples_per_pixel = rounded;
    }

    if (out->mode == ZT_MODE_PBRT3) {
        if (out->scramble == ZT_SCRAMBLE_DEFAULT)
            out->scramble = ZT_SCRAMBLE_XOR;
        if (out->scramble != ZT_SCRAMBLE_XOR || out->seed != 0 ||
            (out->flags & ZT_FLAG_BLUE_NOISE))
            return ZT_ERR_UNSUPPORTED;
    } else if (out->scramble == ZT_SCRAMBLE_DEFAULT) {
        out->scramble = ZT_SCRAMBLE_OWEN;
    }
    return ZT_OK;
}
