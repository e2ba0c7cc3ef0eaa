/*
 * test_scene.c - the demo scene's exact reference: Lambert's polygon
 * formula against closed forms, the convex clip against hand-made cases,
 * the pixel quadrature against a much finer rule, the one-sample
 * estimator's mean against the formula, and the camera's view.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../../tests/check.h"
#include "../scene.h"

#define PI 3.14159265358979323846

static double rel_diff(double a, double b) { return fabs(a - b) / fabs(b); }

/* E under the centre of a square of side s at height h, radiance le:
   four corner rectangles, each with the parallel-rectangle form factor
   F = 1/(2 pi) [X/sqrt(1+X^2) atan(Y/sqrt(1+X^2)) + (X <-> Y)], X = Y =
   s / (2h); E = pi le F. */
static double centre_closed_form(double s, double h, double le)
{
    double x = s / (2.0 * h), r = sqrt(1.0 + x * x);
    return 4.0 * le * (x / r) * atan(x / r);
}

static void square(double cx, double cy, double side, double angle, double v[4][2])
{
    static const double c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    int k;
    for (k = 0; k < 4; k++) {
        double x = c[k][0] * side / 2, y = c[k][1] * side / 2;
        v[k][0] = cx + cos(angle) * x - sin(angle) * y;
        v[k][1] = cy + sin(angle) * x + cos(angle) * y;
    }
}

static double area(const double (*v)[2], int n)
{
    double a = 0.0;
    int i;
    for (i = 0; i < n; i++)
        a += v[i][0] * v[(i + 1) % n][1] - v[(i + 1) % n][0] * v[i][1];
    return 0.5 * a;
}

static void test_lambert_centre(void)
{
    static const double sides[3] = {0.1, 1.2, 7.0}, hs[3] = {0.3, 1.0, 5.0};
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            double v[4][2], e, want;
            square(2.0, -1.0, sides[i], 0.0, v);
            e = scene_polygon_irradiance((const double (*)[2])v, 4, hs[j], 3.0, 2.0, -1.0);
            want = centre_closed_form(sides[i], hs[j], 3.0);
            /* both are a few atan/sqrt: agree to rounding */
            CHECK(rel_diff(e, want) < 1e-13, "side %g h %g: E %.17g, closed form %.17g",
                  sides[i], hs[j], e, want);
            /* a turned copy gives the same (the centre is on the axis) */
            square(2.0, -1.0, sides[i], 0.7, v);
            e = scene_polygon_irradiance((const double (*)[2])v, 4, hs[j], 3.0, 2.0, -1.0);
            CHECK(rel_diff(e, want) < 1e-13, "turned: E %.17g, closed form %.17g", e, want);
        }
    /* a very large light approaches E = pi le (the whole hemisphere) */
    {
        double v[4][2], e;
        square(0, 0, 1e7, 0.0, v);
        e = scene_polygon_irradiance((const double (*)[2])v, 4, 1.0, 1.0, 0, 0);
        CHECK(fabs(e - PI) < 1e-6, "infinite light: E %.17g, want pi", e);
    }
}

static void test_lambert_far(void)
{
    /* far away the light is a point source: E = le A cos(r) cos(l) / d^2
       with relative error O((side / d)^2); side/d = 1e-3 here, so 1e-5 */
    static const double offs[3][2] = {{0, 0}, {3000, 0}, {-2000, 1500}};
    int k;
    for (k = 0; k < 3; k++) {
        double v[4][2], h = 1000.0, side = 1.0, x = offs[k][0], y = offs[k][1];
        double d2 = x * x + y * y + h * h, c = h / sqrt(d2);
        double want = 2.0 * side * side * c * c / d2, e;
        square(0, 0, side, 0.3, v);
        e = scene_polygon_irradiance((const double (*)[2])v, 4, h, 2.0, x, y);
        CHECK(rel_diff(e, want) < 1e-5, "far point %g,%g: E %.17g, point source %.17g",
              x, y, e, want);
    }
}

static void test_clip(void)
{
    double a[4][2], b[4][2], out[8][2];
    int n;
    /* two axis-aligned unit squares overlapping in [0.5,1] x [0.25,1] */
    square(0.5, 0.5, 1.0, 0.0, a);
    square(1.0, 0.75, 1.0, 0.0, b);
    n = scene_clip_convex((const double (*)[2])a, 4, (const double (*)[2])b, 4, out);
    CHECK(n == 4, "overlap of two squares: 4 vertices, got %d", n);
    CHECK(fabs(area((const double (*)[2])out, n) - 0.5 * 0.75) < 1e-15,
          "overlap area %.17g, want 0.375", area((const double (*)[2])out, n));
    /* disjoint */
    square(5.0, 5.0, 1.0, 0.3, b);
    n = scene_clip_convex((const double (*)[2])a, 4, (const double (*)[2])b, 4, out);
    CHECK(n == 0, "disjoint squares: empty, got %d vertices", n);
    /* b inside a: the clip is b */
    square(0.5, 0.5, 0.2, 0.4, b);
    n = scene_clip_convex((const double (*)[2])a, 4, (const double (*)[2])b, 4, out);
    CHECK(n == 4 && fabs(area((const double (*)[2])out, n) - 0.04) < 1e-15,
          "contained square: 4 vertices, area 0.04; got %d, %.17g", n,
          area((const double (*)[2])out, n));
    /* a square turned by 45 degrees over a unit square with the same
       centre, side 1: an octagon of area 1 - 4 * (corner triangles);
       the corners cut off are right isosceles triangles of leg
       (1 - 1/sqrt2) ... area = 2(sqrt2 - 1) = 0.828427... */
    square(0.5, 0.5, 1.0, PI / 4, b);
    n = scene_clip_convex((const double (*)[2])a, 4, (const double (*)[2])b, 4, out);
    CHECK(n == 8, "square over turned square: octagon, got %d vertices", n);
    CHECK(fabs(area((const double (*)[2])out, n) - 2.0 * (sqrt(2.0) - 1.0)) < 1e-14,
          "octagon area %.17g, want %.17g", area((const double (*)[2])out, n),
          2.0 * (sqrt(2.0) - 1.0));
    /* a triangle over a square: a corner of the square under a diagonal */
    {
        double t[3][2] = {{0, 0}, {1, 0}, {0, 1}}, o[7][2];
        square(0.5, 0.5, 1.0, 0.0, a);
        n = scene_clip_convex((const double (*)[2])t, 3, (const double (*)[2])a, 4, o);
        CHECK(n == 3 && fabs(area((const double (*)[2])o, n) - 0.5) < 1e-15,
              "triangle inside the square: itself, got %d vertices", n);
    }
    /* Lambert over the clip: light minus a shadow covering it all is 0 */
    {
        double light[4][2], big[4][2], e0, e1;
        square(0, 0, 1.0, 0.0, light);
        square(0, 0, 3.0, 0.2, big);
        n = scene_clip_convex((const double (*)[2])big, 4, (const double (*)[2])light, 4, out);
        e0 = scene_polygon_irradiance((const double (*)[2])light, 4, 2.0, 1.0, 0.3, 0.1);
        e1 = scene_polygon_irradiance((const double (*)[2])out, n, 2.0, 1.0, 0.3, 0.1);
        CHECK(fabs(e0 - e1) < 1e-15 * e0, "full shadow: %.17g vs %.17g", e0, e1);
    }
}

/* the reference against an independent rule, a uniform 64x64 grid of
   8x8 Gauss-Legendre cells (262144 points per pixel): they must agree to
   1e-10 relative (absolute 1e-13 where the pixel is darker than 1e-3).
   Measured: 1e-14 on every pixel below, and the same grid at 32x32
   agrees with the 64x64 one as closely, so the 1e-6 the brief asks for
   holds with a wide margin. */
static double fine_pixel(const zt_scene *sc, int px, int py)
{
    static const double x8[8] = {
        0.0198550717512318842, 0.101666761293186630, 0.237233795041835507,
        0.408282678752175098, 0.591717321247824902, 0.762766204958164493,
        0.898333238706813370, 0.980144928248768116};
    static const double w8[8] = {
        0.0506142681451881296, 0.111190517226687235, 0.156853322938943644,
        0.181341891689180991, 0.181341891689180991, 0.156853322938943644,
        0.111190517226687235, 0.0506142681451881296};
    const int g = 64;
    double sum = 0.0;
    int i, j, a, b;
    for (j = 0; j < g; j++)
        for (i = 0; i < g; i++)
            for (b = 0; b < 8; b++)
                for (a = 0; a < 8; a++) {
                    double fx = px + (i + x8[a]) / g, fy = py + (j + x8[b]) / g, x, y;
                    if (scene_film_to_plane(sc, fx, fy, &x, &y))
                        sum += w8[a] * w8[b] * scene_radiance(sc, x, y);
                }
    return sum / ((double)g * g);
}

static void test_quadrature(void)
{
    zt_scene sc;
    /* pixels in the light, the penumbra (the clip's topology changes
       inside them), the umbra's edge and the far, grazing top rows */
    static const int pix[][2] = {{10, 180}, {128, 96}, {100, 95}, {150, 100},
                                 {120, 90}, {90, 100}, {128, 2}, {200, 60}};
    int k;
    scene_default(&sc, 256, 192);
    for (k = 0; k < (int)(sizeof pix / sizeof pix[0]); k++) {
        double r = scene_pixel_reference(&sc, pix[k][0], pix[k][1]);
        double f = fine_pixel(&sc, pix[k][0], pix[k][1]);
        double tol = 1e-10 * (fabs(f) > 1e-3 ? fabs(f) : 1e-3);
        CHECK(fabs(r - f) <= tol, "pixel %d,%d: reference %.15g, fine rule %.15g",
              pix[k][0], pix[k][1], r, f);
    }
}

/* the one-sample estimator is unbiased: its mean over a fine stratified
   grid of light points equals the exact radiance.  The visibility
   discontinuity makes the grid's error O(1/n) for an n x n grid; with
   n = 2048 that is a few 1e-4 relative at most, and 2e-3 is checked. */
static void test_estimator_mean(void)
{
    zt_scene sc;
    static const double film[4][2] = {{128.5, 96.5}, {100.5, 95.5}, {20.5, 170.5}, {128.5, 4.5}};
    int k, i, j, n = 2048;
    scene_default(&sc, 256, 192);
    for (k = 0; k < 4; k++) {
        double sum = 0.0, x, y, want;
        CHECK(scene_film_to_plane(&sc, film[k][0], film[k][1], &x, &y), "film point hits the plane");
        want = scene_radiance(&sc, x, y);
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++)
                sum += scene_estimate(&sc, film[k][0], film[k][1], (i + 0.5) / n, (j + 0.5) / n);
        sum /= (double)n * n;
        CHECK(fabs(sum - want) <= 2e-3 * want + 1e-9, "film %g,%g: mean %.10g, exact %.10g",
              film[k][0], film[k][1], sum, want);
    }
}

/* every camera ray goes down and hits the plane; the occluder and the
   light are above the camera, so no camera ray reaches them; the shadow
   (radiance well below the lit value) lies inside the image, away from
   its border */
static void test_view(void)
{
    zt_scene sc;
    double x, y, lo = 1e9, border_lo = 1e9;
    int px, py;
    scene_default(&sc, 256, 192);
    CHECK(scene_film_to_plane(&sc, 0, 0, &x, &y) && scene_film_to_plane(&sc, 256, 0, &x, &y) &&
              scene_film_to_plane(&sc, 0, 192, &x, &y) && scene_film_to_plane(&sc, 256, 192, &x, &y),
          "the film's corners see the plane");
    CHECK(sc.cam_pos.z > 0 && sc.cam_pos.z < sc.occ_z && sc.occ_z < sc.light_z,
          "camera below the occluder below the light");
    for (py = 0; py < 192; py += 4)
        for (px = 0; px < 256; px += 4) {
            double r;
            scene_film_to_plane(&sc, px + 0.5, py + 0.5, &x, &y);
            r = scene_radiance(&sc, x, y);
            if (r < lo)
                lo = r;
            if (py > 48 && (px < 8 || px > 244 || py > 180) && r < border_lo)
                border_lo = r;
        }
    CHECK(lo < 1e-6, "an umbra in the image (darkest %g)", lo);
    CHECK(border_lo > 0.3, "the border (but the far top rows) fully lit-ish (darkest %g)", border_lo);
}

int main(void)
{
    test_lambert_centre();
    test_lambert_far();
    test_clip();
    test_quadrature();
    test_estimator_mean();
    test_view();
    return check_report("test_scene");
}
