/* envmap.h -- the analytic sky and the sphere-map and cube-map mappings, in
 * double precision: the reference every environment lookup is measured
 * against, and the function the texture tool bakes.
 *
 * Frames. The sky is a function of a world-space direction (y up). A sphere
 * map is a picture of a mirror ball seen from its +z axis (docs/spec.md §5, and
 * GL_SPHERE_MAP): the map centre is direction +z of the map's frame (toward
 * the viewer who took the picture), the rim is -z (straight away from him,
 * the one singular direction). Which world directions the map's axes are is
 * a property of the environment, a rotation map -> world (a column-major
 * 3x3, columns the map's x, y, z in world space):
 *   - by default a sphere map is in EYE SPACE, as GL_SPHERE_MAP reads it:
 *     its frame is the camera's eye -> world rotation, so the map turns with
 *     the camera (core/image/envframe.h);
 *   - a generated sphere map is baked for a camera, so its frame is that
 *     camera's rotation at the bake;
 *   - a scene may fix a map in the world by naming its axes
 *     (scn_spheremap_frame_from_axes).
 * Cube maps are in world space with the GL face conventions (GL 3.3 spec,
 * table 3.19): they have no view dependence.
 */
#ifndef SCN_ENVMAP_H
#define SCN_ENVMAP_H

#include "image.h"

/* The analytic sky: a gradient from horizon haze (0.75, 0.8, 0.85) to
 * zenith blue (0.15, 0.35, 0.75), distant blocks (buildings) standing on the
 * horizon, a sun disc of colour (1, 0.95, 0.8) with a soft halo, and below
 * the horizon a ground plane with radial lines every 10 degrees of azimuth
 * and rings at ground distances 2^k, fading into haze toward the horizon,
 * so reflections show structure. Smooth except at those deliberate edges
 * (each softened over a fraction of a degree). The sun is the brightest
 * point: everything else blends sky and sun colour, or is darker. dir need
 * not be unit length; a zero or non-finite vector gives the horizon haze.
 * Linear RGB in [0, 1], never NaN.
 * The sun is up and toward +z, where the pool's water reflects it toward
 * the pool's camera. */
#define SCN_SKY_SUN_DIR {0.2, 0.35, 1.0} /* not unit length */
#define SCN_SKY_SUN_RADIUS_DEG 3.0
void scn_sky_radiance(const double dir_world[3], double rgb[3]);

/* Sphere-map coordinates of a direction in the map's frame (docs/spec.md §5):
 * p = 2 sqrt(x^2 + y^2 + (z+1)^2), u = x/p + 0.5, v = y/p + 0.5. The input is
 * normalised first, so non-unit inputs give the same uv. The only singular
 * direction is z = -1 exactly (p = 0); when p < 1e-12 (|xy| < 5e-13 after
 * normalising) the result is the limit, the rim point along the input's own
 * xy, (u, v) = (0.5 + 0.5 x/|xy|, 0.5 + 0.5 y/|xy|), and (1, 0.5) when xy is
 * exactly zero too. A zero or non-finite input gives the centre (0.5, 0.5).
 * Always finite, always within the disc of radius 0.5 about (0.5, 0.5). */
void scn_spheremap_uv(const double dir_map[3], double uv[2]);

/* The inverse: the unit direction whose sphere-map coordinates are (u, v):
 * with (a, b) = (2u - 1, 2v - 1) the mirror ball's normal is
 * n = (a, b, sqrt(1 - a^2 - b^2)) and the direction is n reflecting the
 * view vector +z: (2 n_z a, 2 n_z b, 2 n_z^2 - 1). Points on or outside the
 * rim give -z (the whole rim is that one direction); non-finite (u, v) give
 * +z. Used for baking. */
void scn_spheremap_direction(double u, double v, double dir_map[3]);

/* Between world space and a sphere map's frame, map_to_world a rotation
 * (column-major 3x3, columns the map's axes in world space). */
void scn_spheremap_from_world(const double map_to_world[9], const double world[3],
                              double map[3]);
void scn_spheremap_to_world(const double map_to_world[9], const double map[3],
                            double world[3]);

/* The frame of a map fixed in the world: map +z along `center` (the world
 * direction the middle of the image shows) and map +y, the image's up
 * (v growing), along `up` made orthogonal to center; map +x = y cross z.
 * Neither need be unit length. Returns -1 (map_to_world untouched) when
 * either is zero or not finite, or when they are within 1e-3 radians of
 * parallel. */
#define SCN_SPHEREMAP_AXES_MIN_ANGLE 1e-3
int scn_spheremap_frame_from_axes(const double center[3], const double up[3],
                                  double map_to_world[9]);

/* The world-fixed frame of the project's baked file
 * scenes/textures/sky_spheremap.png (texgen "sky_spheremap"): centre the
 * zenith (world +y), image up toward world -z, so map x = world x. */
#define SCN_SPHEREMAP_ZENITH_CENTER {0.0, 1.0, 0.0}
#define SCN_SPHEREMAP_ZENITH_UP {0.0, 0.0, -1.0}
void scn_spheremap_frame_zenith(double map_to_world[9]);

/* Bilinear lookup of a sphere-map image at a direction in the map's frame:
 * the software reference for tests (docs/spec.md §5.2).
 * GL's rules: texel centres at ((i + 0.5)/W, (j + 0.5)/H) with row j counted
 * from the bottom (v = 0 is the bottom row), clamp to edge. 8-bit images
 * give texel/255, float images their values; RGB only. A NULL or empty
 * image gives black. */
void scn_spheremap_sample(const struct scn_image *map, const double dir_map[3],
                          double rgb[3]);

/* Cube-map face and face coordinates of a world direction, GL conventions
 * (GL 3.3 table 3.19): face 0..5 = +x -x +y -y +z -z, the major axis the
 * largest |component| (ties go to x, then y), and
 *   +x: sc = -z, tc = -y    -x: sc = +z, tc = -y
 *   +y: sc = +x, tc = +z    -y: sc = +x, tc = -z
 *   +z: sc = +x, tc = -y    -z: sc = -x, tc = -y
 * s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2, both in [0, 1]. GL's t = 0 is the
 * first row given to glTexImage2D, and these faces are drawn as seen from
 * inside the cube with t = 0 at the top: upload a face image (rows top
 * first, in memory as in its PNG) as it is, with NO vertical flip (unlike 2D
 * textures, whose v = 0 is the bottom row). A zero or non-finite direction
 * gives face 0, s = t = 0.5. scn_cube_direction is the inverse (unit
 * length; s, t clamped to [0, 1]; a face outside 0..5 gives the zero
 * vector), for baking: texel (i, row j) of a W x H face is at
 * s = (i + 0.5)/W, t = (j + 0.5)/H. */
void scn_cube_face_uv(const double dir[3], int *face, double *s, double *t);
void scn_cube_direction(int face, double s, double t, double dir[3]);

#endif /* SCN_ENVMAP_H */
