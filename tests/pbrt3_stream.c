/* pbrt3_stream.c - drive ZT_MODE_PBRT3 the way the pbrt-v3 harness drove
 * ZeroTwoSequenceSampler, and print the same stream format, so that the
 * eight golden files in tests/vectors/pbrt3/ become tests
 * (tests/check_vector.sh compares byte for byte).  The arguments are the
 * harness's (tests/vectors/pbrt3/README.md), plus --fallback-x-first for
 * the stream of the clang build.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "zerotwo.h"

#define MAX_ARRAYS 64

static void usage(void)
{
    fprintf(stderr,
            "usage: pbrt3_stream [--spp N] [--dims D] [--seed S] [--a1 n,n] "
            "[--a2 n,n] [--ops OPS] [--pixels P] [--no-final-next] "
            "[--order rev] [--fallback-x-first]\n");
    exit(2);
}

static int parse_list(const char *s, int32_t *out)
{
    int k = 0;
    char *end;
    while (*s && k < MAX_ARRAYS) {
        out[k++] = (int32_t)strtol(s, &end, 10);
        if (end == s)
            usage();
        s = *end == ',' ? end + 1 : end;
    }
    return k;
}

static void put_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    printf(" %08x", u);
}

static void check(zt_status st, const char *what)
{
    if (st != ZT_OK) {
        fprintf(stderr, "pbrt3_stream: %s: %s\n", what, zt_status_string(st));
        exit(1);
    }
}

int main(int argc, char **argv)
{
    zt_options o;
    zt_sampler *proto, *s;
    int32_t a1[MAX_ARRAYS], a2[MAX_ARRAYS];
    int n1 = 0, n2 = 0, i, pixels = 1, have_seed = 0, final_next = 1, rev = 0;
    long seed = 0;
    const char *ops = "c";
    int64_t spp, k;

    zt_options_init(&o);
    o.mode = ZT_MODE_PBRT3;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--no-final-next")) {
            final_next = 0;
            continue;
        }
        if (!strcmp(a, "--fallback-x-first")) {
            o.flags |= ZT_FLAG_FALLBACK_X_FIRST;
            continue;
        }
        if (!v)
            usage();
        ++i;
        if (!strcmp(a, "--spp"))
            o.samples_per_pixel = atoll(v);
        else if (!strcmp(a, "--dims"))
            o.sampled_dimensions = atoi(v);
        else if (!strcmp(a, "--seed"))
            have_seed = 1, seed = atol(v);
        else if (!strcmp(a, "--a1"))
            n1 = parse_list(v, a1);
        else if (!strcmp(a, "--a2"))
            n2 = parse_list(v, a2);
        else if (!strcmp(a, "--ops"))
            ops = v;
        else if (!strcmp(a, "--pixels"))
            pixels = atoi(v);
        else if (!strcmp(a, "--order") && !strcmp(v, "rev"))
            rev = 1;
        else
            usage();
    }

    check(zt_sampler_create(&o, &proto), "create");
    for (i = 0; i < n1; ++i)
        check(zt_request_1d_array(proto, zt_round_count(proto, a1[i])), "request 1D array");
    for (i = 0; i < n2; ++i)
        check(zt_request_2d_array(proto, zt_round_count(proto, a2[i])), "request 2D array");
    for (i = 0; i < n1; ++i)
        a1[i] = zt_round_count(proto, a1[i]);
    for (i = 0; i < n2; ++i)
        a2[i] = zt_round_count(proto, a2[i]);
    s = proto;
    if (have_seed)
        check(zt_sampler_clone(proto, (uint64_t)(int64_t)seed, &s), "clone");

    spp = zt_samples_per_pixel(s);
    printf("spp %lld\n", (long long)spp);
    for (i = 0; i < pixels; ++i) {
        int32_t px = i % 16, py = i / 16;
        check(zt_start_pixel(s, px, py), "start_pixel");
        for (k = 0; k < spp; ++k) {
            int64_t index = rev ? spp - 1 - k : k;
            int c1 = 0, c2 = 0;
            const char *op;
            if (rev)
                zt_set_sample_number(s, index);
            printf("%d %d %lld", px, py, (long long)index);
            for (op = ops; *op; ++op) {
                zt_float2 p;
                int32_t n, j;
                switch (*op) {
                case '1':
                    put_bits(zt_get_1d(s));
                    break;
                case '2':
                    p = zt_get_2d(s);
                    put_bits(p.x);
                    put_bits(p.y);
                    break;
                case 'c': /* pFilm = pixel + Get2D() in float, time, pLens */
                    p = zt_get_2d(s);
                    put_bits((float)px + p.x);
                    put_bits((float)py + p.y);
                    put_bits(zt_get_1d(s));
                    p = zt_get_2d(s);
                    put_bits(p.x);
                    put_bits(p.y);
                    break;
                case 'a': {
                    const float *v;
                    n = c1 < n1 ? a1[c1] : 0;
                    ++c1;
                    v = zt_get_1d_array(s, n);
                    if (!v || n == 0) {
                        printf(" null");
                        break;
                    }
                    printf(" [");
                    for (j = 0; j < n; ++j)
                        put_bits(v[j]);
                    printf(" ]");
                    break;
                }
                case 'b': {
                    const zt_float2 *v;
                    n = c2 < n2 ? a2[c2] : 0;
                    ++c2;
                    v = zt_get_2d_array(s, n);
                    if (!v || n == 0) {
                        printf(" null");
                        break;
                    }
                    printf(" [");
                    for (j = 0; j < n; ++j) {
                        put_bits(v[j].x);
                        put_bits(v[j].y);
                    }
                    printf(" ]");
                    break;
                }
                default:
                    usage();
                }
            }
            printf("\n");
            if (!rev && (final_next || k + 1 < spp))
                zt_start_next_sample(s);
        }
    }
    if (s != proto)
        zt_sampler_destroy(s);
    zt_sampler_destroy(proto);
    return 0;
}
