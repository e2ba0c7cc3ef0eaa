/*
 * tools/scene.c - the demo scene: geometry, the one-sample estimator and
 * the exact reference (Lambert's polygon formula, convex clipping and
 * adaptive Gauss-Legendre quadrature over each pixel's footprint).
 * libc and libm only.
 */
#include "scene.h"

#include <math.h>
#include <stddef.h>

#define SCENE_PI 3.14159265358979323846

/* Sutherland-Hodgman buffers: na + nb vertices at most */
#define CLIP_MAX 32

static zt_vec3 v3(double x, double y, double z)
{
    zt_vec3 r;
    r.x = x;
    r.y = y;
    r.z = z;
    return r;
}

static zt_vec3 v3_sub(zt_vec3 a, zt_vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static double v3_dot(zt_vec3 a, zt_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static zt_vec3 v3_cross(zt_vec3 a, zt_vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static zt_vec3 v3_norm(zt_vec3 a)
{
    double l = sqrt(v3_dot(a, a));
    return v3(a.x / l, a.y / l, a.z / l);
}

void scene_update(zt_scene *sc)
{
    double h = 0.5 * sc->light_side, o = 0.5 * sc->occ_side;
    static const double corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    int k;

    sc->occ_cos = cos(sc->occ_angle);
    sc->occ_sin = sin(sc->occ_angle);
    for (k = 0; k < 4; k++) {
        double cx = corner[k][0] * o, cy = corner[k][1] * o;
        sc->light_v[k][0] = sc->light_cx + corner[k][0] * h;
        sc->light_v[k][1] = sc->light_cy + corner[k][1] * h;
        sc->occ_v[k][0] = sc->occ_cx + sc->occ_cos * cx - sc->occ_sin * cy;
        sc->occ_v[k][1] = sc->occ_cy + sc->occ_sin * cx + sc->occ_cos * cy;
    }
}

void scene_default(zt_scene *sc, int width, int height)
{
    zt_vec3 target, world_up = v3(0, 0, 1);
    double fov_y = 40.0 * SCENE_PI / 180.0;

    sc->width = width;
    sc->height = height;
    /* Below the occluder's height, so camera rays (which all go down)
       never reach the occluder or the light; looking at the shadow. */
    sc->cam_pos = v3(0.9, -2.2, 0.95);
    target = v3(0.3, 0.15, 0.0);
    sc->cam_forward = v3_norm(v3_sub(target, sc->cam_pos));
    sc->cam_right = v3_norm(v3_cross(sc->cam_forward, world_up));
    sc->cam_up = v3_cross(sc->cam_right, sc->cam_forward);
    sc->tan_half_fov_y = tan(0.5 * fov_y);

    sc->albedo = 0.8;
    sc->light_cx = 0.0;
    sc->light_cy = 0.0;
    sc->light_z = 5.0;
    sc->light_side = 1.2;
    sc->light_le = 60.0;
    sc->occ_cx = 0.2;
    sc->occ_cy = 0.1;
    sc->occ_z = 1.0;
    sc->occ_side = 0.5;
    sc->occ_angle = 30.0 * SCENE_PI / 180.0;
    scene_update(sc);
}

int scene_film_to_plane(const zt_scene *sc, double fx, double fy,
                        double *x, double *y)
{
    double aspect = (double)sc->width / (double)sc->height;
    double sx = (2.0 * fx / sc->width - 1.0) * sc->tan_half_fov_y * aspect;
    double sy = (1.0 - 2.0 * fy / sc->height) * sc->tan_half_fov_y;
    zt_vec3 d;
    double t;

    d.x = sc->cam_forward.x + sx * sc->cam_right.x + sy * sc->cam_up.x;
    d.y = sc->cam_forward.y + sx * sc->cam_right.y + sy * sc->cam_up.y;
    d.z = sc->cam_forward.z + sx * sc->cam_right.z + sy * sc->cam_up.z;
    if (!(d.z < 0.0))
        return 0;
    t = -sc->cam_pos.z / d.z;
    *x = sc->cam_pos.x + t * d.x;
    *y = sc->cam_pos.y + t * d.y;
    return 1;
}

double scene_polygon_irradiance(const double (*v)[2], int n, double h,
                                double le, double x, double y)
{
    double sum = 0.0;
    int i;

    for (i = 0; i < n; i++) {
        int j = (i + 1 == n) ? 0 : i + 1;
        zt_vec3 a = v3(v[i][0] - x, v[i][1] - y, h);
        zt_vec3 b = v3(v[j][0] - x, v[j][1] - y, h);
        zt_vec3 c = v3_cross(a, b);
        double cl = sqrt(v3_dot(c, c));
        /* the edge's angle times the cosine of its plane's normal with
           the receiver's normal (+z); a zero-length edge adds nothing */
        if (cl > 0.0)
            sum += atan2(cl, v3_dot(a, b)) * (c.z / cl);
    }
    return 0.5 * le * fabs(sum);
}

int scene_clip_convex(const double (*a)[2], int na, const double (*b)[2],
                      int nb, double (*out)[2])
{
    double buf[2][CLIP_MAX][2];
    int n = na, e, i, cur = 0;

    if (na < 3 || nb < 3 || na + nb > CLIP_MAX)
        return 0;
    for (i = 0; i < na; i++) {
        buf[0][i][0] = a[i][0];
        buf[0][i][1] = a[i][1];
    }
    for (e = 0; e < nb && n > 0; e++) {
        const double *p = b[e], *q = b[(e + 1) % nb];
        double ex = q[0] - p[0], ey = q[1] - p[1];
        int m = 0;
        for (i = 0; i < n; i++) {
            const double *s = buf[cur][i], *t = buf[cur][(i + 1) % n];
            /* > 0: left of the edge, inside a counter-clockwise polygon */
            double ds = ex * (s[1] - p[1]) - ey * (s[0] - p[0]);
            double dt = ex * (t[1] - p[1]) - ey * (t[0] - p[0]);
            if (ds >= 0.0) {
                buf[!cur][m][0] = s[0];
                buf[!cur][m][1] = s[1];
                m++;
            }
            if ((ds >= 0.0) != (dt >= 0.0)) {
                double f = ds / (ds - dt);
                buf[!cur][m][0] = s[0] + f * (t[0] - s[0]);
                buf[!cur][m][1] = s[1] + f * (t[1] - s[1]);
                m++;
            }
        }
        cur = !cur;
        n = m < 3 ? 0 : m;
    }
    for (i = 0; i < n; i++) {
        out[i][0] = buf[cur][i][0];
        out[i][1] = buf[cur][i][1];
    }
    return n;
}

double scene_radiance(const zt_scene *sc, double x, double y)
{
    double shadow[4][2], vis[CLIP_MAX][2];
    double k = sc->light_z / sc->occ_z, e;
    int i, n;

    e = scene_polygon_irradiance((const double (*)[2])sc->light_v, 4,
                                 sc->light_z, sc->light_le, x, y);
    /* the occluder seen from (x, y, 0), projected onto the light's plane */
    for (i = 0; i < 4; i++) {
        shadow[i][0] = x + (sc->occ_v[i][0] - x) * k;
        shadow[i][1] = y + (sc->occ_v[i][1] - y) * k;
    }
    n = scene_clip_convex((const double (*)[2])shadow, 4,
                          (const double (*)[2])sc->light_v, 4, vis);
    if (n > 0)
        e -= scene_polygon_irradiance((const double (*)[2])vis, n,
                                      sc->light_z, sc->light_le, x, y);
    if (e < 0.0)
        e = 0.0; /* rounding when the shadow covers the whole light */
    return sc->albedo / SCENE_PI * e;
}

double scene_estimate(const zt_scene *sc, double fx, double fy, double u, double v)
{
    double x, y, lx, ly, t, qx, qy, rx, ry, dx, dy, h, d2, o;

    if (!scene_film_to_plane(sc, fx, fy, &x, &y))
        return 0.0;
    lx = sc->light_cx + (u - 0.5) * sc->light_side;
    ly = sc->light_cy + (v - 0.5) * sc->light_side;
    /* the shadow ray crosses the occluder's plane here */
    t = sc->occ_z / sc->light_z;
    qx = x + (lx - x) * t - sc->occ_cx;
    qy = y + (ly - y) * t - sc->occ_cy;
    rx = sc->occ_cos * qx + sc->occ_sin * qy;
    ry = -sc->occ_sin * qx + sc->occ_cos * qy;
    o = 0.5 * sc->occ_side;
    if (fabs(rx) < o && fabs(ry) < o)
        return 0.0;
    dx = lx - x;
    dy = ly - y;
    h = sc->light_z;
    d2 = dx * dx + dy * dy + h * h;
    /* Le * cos(receiver) * cos(light) / d^2 / pdf, pdf = 1 / area */
    return sc->albedo / SCENE_PI * sc->light_le * (h * h) / (d2 * d2) *
           (sc->light_side * sc->light_side);
}

/* ---------------------------------------------------------- quadrature */

/* 4-point Gauss-Legendre on [0, 1] */
static const double gl_x[4] = {
    0.0694318442029737123880267555536, 0.330009478207571867598667120448,
    0.669990521792428132401332879552, 0.930568155797026287611973244446};
static const double gl_w[4] = {
    0.173927422568726928686531974611, 0.326072577431273071313468025389,
    0.326072577431273071313468025389, 0.173927422568726928686531974611};

static double cell_rule(const zt_scene *sc, double x0, double y0, double s)
{
    double sum = 0.0;
    int i, j;
    for (j = 0; j < 4; j++) {
        double wsum = 0.0;
        for (i = 0; i < 4; i++) {
            double px, py, r = 0.0;
            if (scene_film_to_plane(sc, x0 + s * gl_x[i], y0 + s * gl_x[j], &px, &py))
                r = scene_radiance(sc, px, py);
            wsum += gl_w[i] * r;
        }
        sum += gl_w[j] * wsum;
    }
    return sum * s * s;
}

/* `whole` is the 4x4 rule over the cell; refine until the four children
   agree with it to tol (the children's sum is returned: it is the more
   accurate of the two). */
static double adapt(const zt_scene *sc, double x0, double y0, double s,
                    double whole, double tol, int depth)
{
    double h = 0.5 * s, c[4], sum;
    c[0] = cell_rule(sc, x0, y0, h);
    c[1] = cell_rule(sc, x0 + h, y0, h);
    c[2] = cell_rule(sc, x0, y0 + h, h);
    c[3] = cell_rule(sc, x0 + h, y0 + h, h);
    sum = c[0] + c[1] + c[2] + c[3];
    if (depth >= 14 || fabs(sum - whole) <= tol)
        return sum;
    return adapt(sc, x0, y0, h, c[0], 0.5 * tol, depth + 1) +
           adapt(sc, x0 + h, y0, h, c[1], 0.5 * tol, depth + 1) +
           adapt(sc, x0, y0 + h, h, c[2], 0.5 * tol, depth + 1) +
           adapt(sc, x0 + h, y0 + h, h, c[3], 0.5 * tol, depth + 1);
}

double scene_pixel_reference(const zt_scene *sc, int px, int py)
{
    double whole = cell_rule(sc, px, py, 1.0);
    /* relative 1e-9 of the pixel, with an absolute floor of 1e-12 (the
       image's radiance is of order 1) */
    double tol = 1e-9 * (fabs(whole) > 1e-3 ? fabs(whole) : 1e-3);
    return adapt(sc, px, py, 1.0, whole, tol, 0);
}
