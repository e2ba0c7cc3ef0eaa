/*
 * tools/imageio.c - EXR through OpenEXR's C core API, PNG through
 * libpng's simplified API.
 */
#include "imageio.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <openexr.h>
#include <png.h>

static int fail(char *err, size_t n, const char *fmt, ...)
{
    va_list ap;
    if (err != NULL && n > 0) {
        va_start(ap, fmt);
        vsnprintf(err, n, fmt, ap);
        va_end(ap);
    }
    return 1;
}

/* The OpenEXR core prints its own message on stderr unless the context
 * has an error handler: this one keeps the first message of the current
 * call instead, and exr_fail puts it into the tool's one line.  The tools
 * are single-threaded: one static buffer is enough. */
static char exr_message[512];

static void exr_keep_message(exr_const_context_t ctx, exr_result_t code,
                             const char *msg)
{
    (void)ctx;
    (void)code;
    if (exr_message[0] == '\0' && msg != NULL)
        snprintf(exr_message, sizeof exr_message, "%s", msg);
}

static void exr_quiet_init(exr_context_initializer_t *init)
{
    exr_message[0] = '\0';
    init->error_handler_fn = exr_keep_message;
}

static int exr_fail(char *err, size_t n, const char *path, const char *what,
                    exr_result_t rv)
{
    if (exr_message[0] != '\0')
        return fail(err, n, "%s: %s failed: %s (%s)", path, what,
                    exr_get_default_error_message(rv), exr_message);
    return fail(err, n, "%s: %s failed: %s", path, what,
                exr_get_default_error_message(rv));
}

int exr_write_float(const char *path, int width, int height, int nch,
                    const char *const *names, const float *const *data,
                    char *err, size_t err_size)
{
    exr_context_t ctx = NULL;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    exr_result_t rv;
    int part = 0, lines = 0, y, k, c, started = 0, rc = 1;
    size_t stride = (size_t)width * sizeof(float);

    if (width < 1 || height < 1 || nch < 1)
        return fail(err, err_size, "%s: empty image", path);
    exr_quiet_init(&init);
    rv = exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rv != EXR_ERR_SUCCESS)
        return exr_fail(err, err_size, path, "exr_start_write", rv);
    rv = exr_add_part(ctx, "zt-render", EXR_STORAGE_SCANLINE, &part);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_initialize_required_attr_simple(ctx, part, width, height,
                                                 EXR_COMPRESSION_ZIP);
    for (k = 0; k < nch && rv == EXR_ERR_SUCCESS; k++)
        rv = exr_add_channel(ctx, part, names[k], EXR_PIXEL_FLOAT,
                             EXR_PERCEPTUALLY_LINEAR, 1, 1);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_write_header(ctx);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_scanlines_per_chunk(ctx, part, &lines);
    if (rv != EXR_ERR_SUCCESS) {
        exr_fail(err, err_size, path, "writing the header", rv);
        goto done;
    }
    for (y = 0; y < height; y += lines) {
        exr_chunk_info_t ci;
        rv = exr_write_scanline_chunk_info(ctx, part, y, &ci);
        if (rv == EXR_ERR_SUCCESS)
            rv = started ? exr_encoding_update(ctx, part, &ci, &enc)
                         : exr_encoding_initialize(ctx, part, &ci, &enc);
        if (rv != EXR_ERR_SUCCESS) {
            exr_fail(err, err_size, path, "exr_encoding_initialize", rv);
            goto done;
        }
        /* the file lists channels sorted by name: match them by name */
        for (c = 0; c < enc.channel_count; c++) {
            exr_coding_channel_info_t *ch = &enc.channels[c];
            for (k = 0; k < nch; k++)
                if (strcmp(ch->channel_name, names[k]) == 0)
                    break;
            if (k == nch) {
                fail(err, err_size, "%s: channel %s lost", path, ch->channel_name);
                goto done;
            }
            ch->user_pixel_stride = (int32_t)sizeof(float);
            ch->user_line_stride = (int32_t)stride;
            ch->user_bytes_per_element = (int16_t)sizeof(float);
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->encode_from_ptr = (const uint8_t *)(data[k] + (size_t)ci.start_y * (size_t)width);
        }
        if (!started) {
            rv = exr_encoding_choose_default_routines(ctx, part, &enc);
            if (rv != EXR_ERR_SUCCESS) {
                exr_fail(err, err_size, path, "exr_encoding_choose_default_routines", rv);
                goto done;
            }
            started = 1;
        }
        rv = exr_encoding_run(ctx, part, &enc);
        if (rv != EXR_ERR_SUCCESS) {
            exr_fail(err, err_size, path, "exr_encoding_run", rv);
            goto done;
        }
    }
    rc = 0;
done:
    if (started || enc.channels != NULL)
        exr_encoding_destroy(ctx, &enc);
    rv = exr_finish(&ctx);
    if (rc == 0 && rv != EXR_ERR_SUCCESS)
        rc = exr_fail(err, err_size, path, "exr_finish", rv);
    return rc;
}

int exr_read_float(const char *path, const char *name, float **out,
                   int *width, int *height, char *err, size_t err_size)
{
    exr_context_t ctx = NULL;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    exr_attr_box2i_t dw;
    const exr_attr_chlist_t *chl = NULL;
    exr_storage_t storage;
    exr_result_t rv;
    int lines = 0, w, h, y, c, k, found = -1, started = 0, rc = 1;
    float *buf = NULL;

    exr_quiet_init(&init);
    rv = exr_start_read(&ctx, path, &init);
    if (rv != EXR_ERR_SUCCESS)
        return exr_fail(err, err_size, path, "exr_start_read", rv);
    rv = exr_get_storage(ctx, 0, &storage);
    if (rv == EXR_ERR_SUCCESS && storage != EXR_STORAGE_SCANLINE) {
        fail(err, err_size, "%s: not a scanline image", path);
        goto done;
    }
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_data_window(ctx, 0, &dw);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_channels(ctx, 0, &chl);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_scanlines_per_chunk(ctx, 0, &lines);
    if (rv != EXR_ERR_SUCCESS) {
        exr_fail(err, err_size, path, "reading the header", rv);
        goto done;
    }
    for (k = 0; k < chl->num_channels; k++)
        if (strcmp(chl->entries[k].name.str, name) == 0)
            found = k;
    if (found < 0) {
        fail(err, err_size, "%s: no channel named %s", path, name);
        goto done;
    }
    w = dw.max.x - dw.min.x + 1;
    h = dw.max.y - dw.min.y + 1;
    if (w < 1 || h < 1 || (size_t)w > ((size_t)-1) / sizeof(float) / (size_t)h) {
        fail(err, err_size, "%s: bad data window", path);
        goto done;
    }
    buf = malloc((size_t)w * (size_t)h * sizeof(float));
    if (buf == NULL) {
        fail(err, err_size, "%s: out of memory", path);
        goto done;
    }
    for (y = dw.min.y; y <= dw.max.y; y += lines) {
        exr_chunk_info_t ci;
        rv = exr_read_scanline_chunk_info(ctx, 0, y, &ci);
        if (rv == EXR_ERR_SUCCESS)
            rv = started ? exr_decoding_update(ctx, 0, &ci, &dec)
                         : exr_decoding_initialize(ctx, 0, &ci, &dec);
        if (rv != EXR_ERR_SUCCESS) {
            exr_fail(err, err_size, path, "exr_decoding_initialize", rv);
            goto done;
        }
        for (c = 0; c < dec.channel_count; c++) {
            exr_coding_channel_info_t *ch = &dec.channels[c];
            if (strcmp(ch->channel_name, name) != 0) {
                ch->decode_to_ptr = NULL; /* skipped */
                continue;
            }
            ch->user_pixel_stride = (int32_t)sizeof(float);
            ch->user_line_stride = (int32_t)((size_t)w * sizeof(float));
            ch->user_bytes_per_element = (int16_t)sizeof(float);
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->decode_to_ptr = (uint8_t *)(buf + (size_t)(ci.start_y - dw.min.y) * (size_t)w);
        }
        if (!started) {
            rv = exr_decoding_choose_default_routines(ctx, 0, &dec);
            if (rv != EXR_ERR_SUCCESS) {
                exr_fail(err, err_size, path, "exr_decoding_choose_default_routines", rv);
                goto done;
            }
            started = 1;
        }
        rv = exr_decoding_run(ctx, 0, &dec);
        if (rv != EXR_ERR_SUCCESS) {
            exr_fail(err, err_size, path, "exr_decoding_run", rv);
            goto done;
        }
    }
    *out = buf;
    buf = NULL;
    *width = w;
    *height = h;
    rc = 0;
done:
    free(buf);
    if (started || dec.channels != NULL)
        exr_decoding_destroy(ctx, &dec);
    exr_finish(&ctx);
    return rc;
}

int png_write_rgb(const char *path, int width, int height,
                  const unsigned char *rgb, char *err, size_t err_size)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = (png_uint_32)width;
    img.height = (png_uint_32)height;
    img.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&img, path, 0, rgb, 3 * width, NULL))
        return fail(err, err_size, "%s: %s", path, img.message);
    return 0;
}

int png_read_rgb(const char *path, unsigned char **rgb, int *width,
                 int *height, char *err, size_t err_size)
{
    png_image img;
    unsigned char *buf;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path))
        return fail(err, err_size, "%s: %s", path, img.message);
    img.format = PNG_FORMAT_RGB;
    buf = malloc(PNG_IMAGE_SIZE(img));
    if (buf == NULL) {
        png_image_free(&img);
        return fail(err, err_size, "%s: out of memory", path);
    }
    if (!png_image_finish_read(&img, NULL, buf, 0, NULL)) {
        free(buf);
        return fail(err, err_size, "%s: %s", path, img.message);
    }
    *rgb = buf;
    *width = (int)img.width;
    *height = (int)img.height;
    return 0;
}
