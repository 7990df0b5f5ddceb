/* envframe.c -- the frame of an environment's sphere map (see envframe.h). */
#include "envframe.h"

#include <string.h>

#include "envmap.h"

enum scn_spheremap_mode scn_env_spheremap_mode(const struct scn_environment *env)
{
    if (env->spheremap_fixed)
        return SCN_SPHEREMAP_FIXED;
    return env->spheremap_path ? SCN_SPHEREMAP_EYE : SCN_SPHEREMAP_BAKED;
}

void scn_view_eye_to_world3(const struct scn_view_matrices *view, double out[9])
{
    for (int c = 0; c < 3; c++)
        for (int row = 0; row < 3; row++)
            out[c * 3 + row] = view->view_inverse[c * 4 + row];
}

void scn_env_spheremap_frame(const struct scn_environment *env, const double eye_to_world[9],
                             double map_to_world[9])
{
    /* The scene check made sure the axes give a frame. */
    if (env->spheremap_fixed &&
        scn_spheremap_frame_from_axes(env->spheremap_center, env->spheremap_up,
                                      map_to_world) == 0)
        return;
    memcpy(map_to_world, eye_to_world, 9 * sizeof map_to_world[0]);
}

void scn_spheremap_from_eye(const double map_to_world[9], const double eye_to_world[9],
                            double out[9])
{
    /* Column c of the result is eye axis c in map coordinates: the dot
     * products of eye_to_world's column c with each map axis. */
    for (int c = 0; c < 3; c++)
        for (int row = 0; row < 3; row++) {
            double s = 0.0;
            for (int k = 0; k < 3; k++)
                s += map_to_world[row * 3 + k] * eye_to_world[c * 3 + k];
            out[c * 3 + row] = s;
        }
}
