/*
 * tools/scene.h - the demo scene of zt-render and its exact reference.
 *
 * A pinhole camera looks at the diffuse plane z = 0.  One square area
 * light (side light_side, radiance light_le, emitting downwards) hangs
 * horizontally at height light_z; a square occluder (side occ_side,
 * turned by occ_angle about the vertical) hangs horizontally at height
 * occ_z below it, so the plane shows soft shadows.  Camera rays see only
 * the plane (the light and the occluder lie outside the view; a test
 * checks it).  One bounce of direct light: the radiance leaving a plane
 * point x is albedo/pi * E(x), E the irradiance from the visible part of
 * the light.
 *
 * The reference is exact: E(x) is Lambert's polygon formula over the
 * light square minus the same formula over the occluder's shadow (its
 * central projection from x onto the light's plane) clipped to the light
 * square; both are convex, so the clip is exact.  The mean over a pixel's
 * footprint is integrated by adaptive tensor Gauss-Legendre quadrature
 * (4x4 points a cell, cells split in four until the children agree with
 * their parent to 1e-9 of the pixel's value): tools/tests/test_scene.c
 * checks 1e-10 relative against an independent 262144-point rule
 * (measured agreement: 1e-14).
 *
 * Depends on libc and libm only.  Every function is pure (thread-safe).
 */
#ifndef ZT_TOOLS_SCENE_H
#define ZT_TOOLS_SCENE_H

typedef struct zt_vec3 {
    double x, y, z;
} zt_vec3;

typedef struct zt_scene {
    /* camera: pinhole at cam_pos; orthonormal frame right/up/forward */
    zt_vec3 cam_pos, cam_right, cam_up, cam_forward;
    double tan_half_fov_y; /* half the vertical field of view, as tan */
    int width, height;     /* film in pixels; pixel (px,py) is
                              [px,px+1) x [py,py+1), y down */
    /* the plane z = 0 */
    double albedo;
    /* the light: square centred at (light_cx, light_cy, light_z), sides
       along x and y, facing -z */
    double light_cx, light_cy, light_z, light_side, light_le;
    /* the occluder: square centred at (occ_cx, occ_cy, occ_z), turned by
       occ_angle radians about z; 0 < occ_z < light_z */
    double occ_cx, occ_cy, occ_z, occ_side, occ_angle;
    /* derived by scene_default / scene_update: polygon vertices,
       counter-clockwise seen from above */
    double light_v[4][2];
    double occ_v[4][2];
    /* the occluder's frame for the visibility test */
    double occ_cos, occ_sin;
} zt_scene;

void scene_default(zt_scene *sc, int width, int height);
/* recompute the derived fields after changing the parameters above */
void scene_update(zt_scene *sc);

/* exact mean radiance over pixel (px, py)'s footprint (the reference) */
double scene_pixel_reference(const zt_scene *sc, int px, int py);
/* radiance along the camera ray through film point (fx, fy) (pixel units,
   pixel (px,py) covers [px,px+1)x[py,py+1)), estimated with ONE light
   sample (u, v) in [0,1)^2 (uniform over the light's area) */
double scene_estimate(const zt_scene *sc, double fx, double fy, double u, double v);

/* ---- the pieces, exposed for the tests ---- */

/* where the camera ray through film point (fx, fy) meets the plane;
   returns 0 if it does not (then *x, *y are untouched) */
int scene_film_to_plane(const zt_scene *sc, double fx, double fy,
                        double *x, double *y);
/* exact radiance leaving plane point (x, y, 0) */
double scene_radiance(const zt_scene *sc, double x, double y);
/* irradiance at plane point (x, y, 0), normal +z, from the horizontal
   polygon v[0..n-1] (counter-clockwise or clockwise) at height h > 0 with
   radiance le: Lambert's formula */
double scene_polygon_irradiance(const double (*v)[2], int n, double h,
                                double le, double x, double y);
/* clip convex polygon a[0..na-1] against convex polygon b[0..nb-1] (both
   counter-clockwise); writes at most na + nb vertices to out and returns
   their count (0: empty intersection) */
int scene_clip_convex(const double (*a)[2], int na, const double (*b)[2],
                      int nb, double (*out)[2]);

#endif /* ZT_TOOLS_SCENE_H */
