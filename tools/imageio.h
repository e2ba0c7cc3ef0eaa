/*
 * tools/imageio.h - the tools' image files: float OpenEXR (OpenEXR's C
 * core API) and 8-bit RGB PNG (libpng's simplified API); the colour
 * maps are in preview.h.  On failure every function returns
 * non-zero and writes a sentence to err (err_size bytes, may be 0).
 */
#ifndef ZT_TOOLS_IMAGEIO_H
#define ZT_TOOLS_IMAGEIO_H

#include <stddef.h>

/* Write a scanline EXR (ZIP compressed) of width x height with nch FLOAT
   channels names[k], data[k] row-major (y down). */
int exr_write_float(const char *path, int width, int height, int nch,
                    const char *const *names, const float *const *data,
                    char *err, size_t err_size);

/* Read channel `name` of the EXR at path as floats: *out (malloc'ed,
   width*height, the caller frees it), *width, *height. */
int exr_read_float(const char *path, const char *name, float **out,
                   int *width, int *height, char *err, size_t err_size);

/* Write / read an 8-bit RGB PNG (rgb row-major, 3 bytes a pixel).  The
   reader returns a malloc'ed buffer in *rgb. */
int png_write_rgb(const char *path, int width, int height,
                  const unsigned char *rgb, char *err, size_t err_size);
int png_read_rgb(const char *path, unsigned char **rgb, int *width,
                 int *height, char *err, size_t err_size);

#endif /* ZT_TOOLS_IMAGEIO_H */
