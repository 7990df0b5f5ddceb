// background.vert -- one triangle that covers the whole screen, and the
// eye-space view direction at its corners.
//
// The core draws glDrawArrays(GL_TRIANGLES, 0, 3) with no vertex attributes
// (an empty vertex array), so the corners come from gl_VertexID:
//   0 -> (-1, -1), 1 -> (3, -1), 2 -> (-1, 3)   (normalised device coords)
// The triangle's inside contains the square [-1, 1]^2, the whole viewport;
// the rest is clipped away. One triangle, not two, so no diagonal seam
// runs through the picture and no pixel is shaded twice.
//
// Inputs: none (no attributes).
// Uniforms (core):
//   u_projection  eye -> clip (gluPerspective in this project)
// Outputs:
//   v_dir_eye     eye space: the direction from the camera through this
//                 point of the screen, not unit length. It is an affine
//                 function of the NDC position for a perspective (and an
//                 orthographic) projection, so interpolating it across
//                 the triangle is exact; the fragment stage normalises it.

uniform mat4 u_projection;

out vec3 v_dir_eye;

void main()
{
    // Bits of gl_VertexID: 0 -> (0,0), 1 -> (1,0), 2 -> (0,1); times 4,
    // minus 1: (-1,-1), (3,-1), (-1,3).
    vec2 ndc = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;

    // The points of the near (z = -1) and far (z = +1) planes under this
    // pixel, back in eye space; the camera looks from the first toward the
    // second. inverse(): GLSL 1.40+, three times per frame.
    mat4 clip_to_eye = inverse(u_projection);
    vec4 near_eye = clip_to_eye * vec4(ndc, -1.0, 1.0);
    vec4 far_eye = clip_to_eye * vec4(ndc, 1.0, 1.0);
    v_dir_eye = far_eye.xyz / far_eye.w - near_eye.xyz / near_eye.w;

    // z = 0: inside the clip volume, so nothing is clipped. The core draws
    // the background after the objects with glDepthRange(1, 1), which puts
    // every fragment at the far plane whatever z says, and depth test
    // GL_LEQUAL without depth writes: only the pixels no object covers are
    // shaded.
    gl_Position = vec4(ndc, 0.0, 1.0);
}
