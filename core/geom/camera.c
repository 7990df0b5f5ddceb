/* camera.c -- camera matrices (see camera.h). */
#include "camera.h"
#include "vec3.h"

#include <math.h>
#include <string.h>

/* Rotate v by the unit quaternion (w, x, y, z): v' = v + 2w(q x v) + 2 q x (q x v). */
static void quat_rotate(const double q[4], const double v[3], double out[3])
{
    const double u[3] = {q[1], q[2], q[3]};
    double t[3], t2[3];
    scn_cross3(u, v, t);
    for (int i = 0; i < 3; i++)
        t[i] *= 2.0;
    scn_cross3(u, t, t2);
    for (int i = 0; i < 3; i++)
        out[i] = v[i] + q[0] * t[i] + t2[i];
}

void scn_camera_matrices(const struct scn_camera *camera, double aspect,
                         struct scn_view_matrices *out)
{
    double forward[3], up[3], right[3];
    if (camera->has_orientation) {
        double q[4];
        memcpy(q, camera->orientation, sizeof q);
        double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int i = 0; i < 4; i++)
            q[i] = n > 0 ? q[i] / n : (i == 0);
        const double f0[3] = {0, 0, -1}, u0[3] = {0, 1, 0};
        quat_rotate(q, f0, forward);
        quat_rotate(q, u0, up);
    } else {
        for (int i = 0; i < 3; i++)
            forward[i] = camera->look_at[i] - camera->position[i];
        memcpy(up, camera->up, sizeof up);
    }
    scn_normalize3_in_place(forward);
    scn_cross3(forward, up, right);
    /* An up vector parallel to the view direction leaves right undefined;
     * pick any perpendicular so the matrix stays finite. */
    if (right[0] * right[0] + right[1] * right[1] + right[2] * right[2] < 1e-24) {
        const double alt[3] = {fabs(forward[0]) < 0.9 ? 1.0 : 0.0,
                               fabs(forward[0]) < 0.9 ? 0.0 : 1.0, 0};
        scn_cross3(forward, alt, right);
    }
    scn_normalize3_in_place(right);
    scn_cross3(right, forward, up);

    double *v = out->view;
    scn_mat4_identity(v);
    for (int i = 0; i < 3; i++) {
        v[i * 4 + 0] = right[i];
        v[i * 4 + 1] = up[i];
        v[i * 4 + 2] = -forward[i];
    }
    const double *p = camera->position;
    v[12] = -(right[0] * p[0] + right[1] * p[1] + right[2] * p[2]);
    v[13] = -(up[0] * p[0] + up[1] * p[1] + up[2] * p[2]);
    v[14] = forward[0] * p[0] + forward[1] * p[1] + forward[2] * p[2];
    scn_mat4_invert(v, out->view_inverse);
    memcpy(out->eye_world, p, sizeof out->eye_world);

    /* gluPerspective's matrix. */
    double f = 1.0 / tan(camera->fov_degrees * M_PI / 360.0);
    double n = camera->near_plane, fa = camera->far_plane;
    double *pr = out->projection;
    memset(pr, 0, 16 * sizeof pr[0]);
    pr[0] = f / aspect;
    pr[5] = f;
    pr[10] = (fa + n) / (n - fa);
    pr[11] = -1.0;
    pr[14] = 2.0 * fa * n / (n - fa);
}

void scn_camera_orbit(struct scn_camera *camera, double yaw, double pitch, double zoom)
{
    double target[3];
    if (camera->has_orientation) {
        /* Orbit about the point the camera looks at, at its current distance
         * from the origin's depth: turn the orientation into look_at form. */
        struct scn_view_matrices m;
        scn_camera_matrices(camera, 1.0, &m);
        double dist = sqrt(camera->position[0] * camera->position[0] +
                           camera->position[1] * camera->position[1] +
                           camera->position[2] * camera->position[2]);
        for (int i = 0; i < 3; i++)
            camera->look_at[i] = camera->position[i] - m.view[i * 4 + 2] * dist;
        camera->up[0] = 0;
        camera->up[1] = 1;
        camera->up[2] = 0;
        camera->has_orientation = false;
    }
    memcpy(target, camera->look_at, sizeof target);
    double d[3];
    for (int i = 0; i < 3; i++)
        d[i] = camera->position[i] - target[i];
    double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (r <= 0)
        return;
    double az = atan2(d[0], d[2]) + yaw;
    double el = asin(fmax(-1.0, fmin(1.0, d[1] / r))) + pitch;
    el = fmax(-1.55, fmin(1.55, el));
    r *= zoom;
    camera->position[0] = target[0] + r * cos(el) * sin(az);
    camera->position[1] = target[1] + r * sin(el);
    camera->position[2] = target[2] + r * cos(el) * cos(az);
}
