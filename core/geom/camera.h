/* camera.h -- view and projection matrices from a scene camera (double
 * precision, column-major like GL), and the orbit camera of `scene view`. */
#ifndef SCN_CAMERA_H
#define SCN_CAMERA_H

#include "mat4.h"
#include "scene.h"

struct scn_view_matrices {
    double view[16];       /* world -> eye */
    double view_inverse[16]; /* eye -> world */
    double projection[16]; /* eye -> clip (GL conventions, fov vertical) */
    double eye_world[3];   /* camera position, world space */
};

/* From position + look_at + up, or position + orientation (a unit
 * quaternion w,x,y,z rotating the default view that looks down -z with +y
 * up). aspect = width / height. */
void scn_camera_matrices(const struct scn_camera *camera, double aspect,
                         struct scn_view_matrices *out);

/* Orbit the camera about its look-at point: yaw about world +y and pitch
 * about the camera's right axis (radians), then scale the distance. */
void scn_camera_orbit(struct scn_camera *camera, double yaw, double pitch, double zoom);

#endif /* SCN_CAMERA_H */
