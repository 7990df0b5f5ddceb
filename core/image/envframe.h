/* envframe.h -- which world directions a scene environment's sphere map
 * holds, and the rotation an effect's `<param>_from_eye` uniform carries.
 *
 * A sphere map is looked up with a direction in its own frame (envmap.h).
 * Three cases, by the environment's keys:
 *   SCN_SPHEREMAP_EYE    a file without "spheremap_axes": the map is in eye
 *                        space, as GL_SPHERE_MAP and docs/spec.md §5 read it (a
 *                        mirror ball seen head-on shows the image itself);
 *                        its frame is the viewing camera's rotation.
 *   SCN_SPHEREMAP_BAKED  "generate" without axes: the sky baked for a
 *                        camera; its frame is that camera's rotation at the
 *                        bake (the scene's camera at load, the view's after
 *                        a re-bake), so it shows what an eye-space map of
 *                        the same sky would.
 *   SCN_SPHEREMAP_FIXED  "spheremap_axes": fixed in the world by its axes.
 * Cube maps and the analytic sky are always world space.
 */
#ifndef SCN_ENVFRAME_H
#define SCN_ENVFRAME_H

#include "camera.h"
#include "scene.h"

enum scn_spheremap_mode { SCN_SPHEREMAP_EYE = 0, SCN_SPHEREMAP_BAKED, SCN_SPHEREMAP_FIXED };

enum scn_spheremap_mode scn_env_spheremap_mode(const struct scn_environment *env);

/* The rotation eye -> world of a view (column-major 3x3). */
void scn_view_eye_to_world3(const struct scn_view_matrices *view, double out[9]);

/* The frame (map -> world, column-major 3x3) env's sphere map has when it
 * is drawn, or baked, for a camera whose eye -> world rotation is
 * eye_to_world: the axes for a fixed map, else eye_to_world itself. */
void scn_env_spheremap_frame(const struct scn_environment *env, const double eye_to_world[9],
                             double map_to_world[9]);

/* The rotation eye -> map frame, map_to_world^T eye_to_world: the identity
 * when the map's frame is the camera's (eye space, or baked for this very
 * camera). */
void scn_spheremap_from_eye(const double map_to_world[9], const double eye_to_world[9],
                            double out[9]);

#endif /* SCN_ENVFRAME_H */
