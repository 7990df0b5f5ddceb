/* mesh.h -- CPU geometry: lat/long spheres, triangle lists, the water height
 * field, and tangent frames. Only the attributes asked for are built.
 *
 * Layout: separate float arrays per attribute (positions xyz, normals xyz,
 * uvs uv, tangents xyzw), indexed triangles (counter-clockwise). Arrays for
 * attributes not asked for stay NULL. All positions are object space.
 */
#ifndef SCN_MESH_H
#define SCN_MESH_H

#include <stdint.h>

#include "error.h"
#include "scene.h"

/* Bits of effect.h's fx_attribute_bits, repeated so mesh.c needs no plugin
 * header: normal, uv, tangent. Positions are always built. */
#define SCN_MESH_NORMALS (1u << 0)
#define SCN_MESH_UVS (1u << 1)
#define SCN_MESH_TANGENTS (1u << 2)
/* Vertex colours where the mesh has them (a model file's COLOR_0); a mesh
 * without them draws with constant white (render_meshes.c). */
#define SCN_MESH_COLORS (1u << 3)
/* The second uv set where the mesh has one (a model's TEXCOORD_1), for a
 * texture that reads it; a mesh without gets (0, 0) (render_meshes.c). */
#define SCN_MESH_UVS1 (1u << 4)

struct scn_mesh {
    uint32_t vertex_count;
    uint32_t index_count; /* 3 per triangle */
    float *positions;     /* 3 * vertex_count */
    float *normals;       /* 3 * vertex_count or NULL */
    float *uvs;           /* 2 * vertex_count or NULL */
    float *tangents;      /* 4 * vertex_count or NULL: xyz + handedness w */
    float *colors;        /* 4 * vertex_count or NULL: RGBA in [0, 1] */
    float *uvs1;          /* 2 * vertex_count or NULL: the second uv set */
    uint32_t *indices;    /* index_count */
    /* Water only: per vertex and wave, the time-independent factors of the
     * height (amplitude * exp(-falloff r), sin and cos of frequency * r, the
     * direction (x - ox)/r, (z - oz)/r), built by the first
     * scn_mesh_water_update and reused while the waves stay the same. */
    struct scn_water_cache *water_cache;
};

/* Sphere by latitude/longitude (docs/spec.md §2): for longitude theta in [0, 2pi]
 * and latitude phi in [0, pi], n = [sin(phi)cos(theta), -cos(phi),
 * sin(phi)sin(theta)], v = r n, uv = [theta/2pi, phi/pi]. slices columns of
 * longitude (slices+1 vertex columns: the seam column duplicated at u=0 and
 * u=1) and stacks rows of latitude (stacks+1 vertex rows; the pole rows keep
 * one vertex per column so u does not shear). slices >= 3, stacks >= 2.
 * Vertex (i, j) -- column i in [0, slices], row j in [0, stacks] -- is at
 * index j * (slices + 1) + i. */
int scn_mesh_sphere(struct scn_mesh *mesh, int slices, int stacks, double radius,
                    uint32_t attributes, struct scn_error *err);

/* Unindexed triangles (3 * count vertices, each triangle its own). normals
 * and uvs may be NULL when not asked for. */
int scn_mesh_triangles(struct scn_mesh *mesh, int count, const double (*positions)[3],
                       const double (*normals)[3], const double (*uvs)[2],
                       uint32_t attributes, struct scn_error *err);

/* Tangent frames (docs/spec.md §3): per triangle T and B from the uv deltas,
 *   M = [c12u -c12v; c13u -c13v],  [T; B] = M^-1 [v12; v13],
 * then per vertex the average over the triangles sharing it, Gram-Schmidt
 * orthonormalised against the vertex normal, handedness in w. Needs normals
 * and uvs. PER_FACE gives each triangle's vertices that triangle's frame
 * (meaningful for unshared vertices). Never NaN or Inf, whatever the input:
 * a zero or non-finite normal is replaced in mesh->normals, and a vertex
 * with no usable tangent gets a unit vector perpendicular to N with w = +1. */
int scn_mesh_compute_tangents(struct scn_mesh *mesh, enum scn_tangents mode,
                              struct scn_error *err);

/* Per-triangle tangent frame, docs/spec.md §3.1, exposed for tests: from
 * positions p1 p2 p3 and uvs c1 c2 c3 gives unnormalised T and B. Returns 0,
 * or -1 when |M| is (near) zero or T, B would not be finite, in which case T
 * and B are left unchanged. */
int scn_triangle_tangent(const double p1[3], const double p2[3], const double p3[3],
                         const double c1[2], const double c2[2], const double c3[2],
                         double tangent[3], double bitangent[3]);

/* Water height field (docs/spec.md §8) over (x, z) in [-1, 1]^2 (before the object's scale):
 * h = sum amplitude * exp(-falloff r) * sin(frequency r + time_rate t),
 * r = |(x, z) - origin|; the gradient is the exact derivative. */
void scn_water_height(const struct scn_wave *waves, int wave_count, double x, double z,
                      double t, double *height, double *dh_dx, double *dh_dz);

/* A (res_x+1) x (res_z+1) vertex grid over [-1,1]^2 in object space (y is the
 * height), uv = ((x+1)/2, (z+1)/2). Normals are object-space (the normal
 * matrix carries them through the object's scale). Call scn_mesh_water_update
 * for each new time; FINITE_DIFFERENCE takes central differences of the
 * heights at the neighbouring grid vertices (one-sided at the border). */
int scn_mesh_water(struct scn_mesh *mesh, int res_x, int res_z, uint32_t attributes,
                   struct scn_error *err);
void scn_mesh_water_update(struct scn_mesh *mesh, int res_x, int res_z,
                           const struct scn_wave *waves, int wave_count, double t,
                           enum scn_water_normals normals);

/* Unit vertex normals from the triangles (mesh_normals.c): each adds its
 * face normal (counter-clockwise front) weighted by its angle at the
 * vertex. A vertex of no triangle with area gets (0, 0, 1). Indices must be
 * < vertex_count. normals: 3 * vertex_count floats, overwritten. */
void scn_mesh_angle_weighted_normals(const float *positions, uint32_t vertex_count,
                                     const uint32_t *indices, uint32_t index_count,
                                     float *normals);

/* Before scn_mesh_compute_tangents on a model (mesh_seams.c): each vertex
 * used by triangles of both uv windings (a mirror seam) gets a copy, which
 * the negative-winding triangles use, so that each side's frame is averaged
 * apart. Needs uvs and no tangents yet; appends the copies (*split of them)
 * and refuses to pass max_vertices. */
int scn_mesh_split_mirror_seams(struct scn_mesh *mesh, uint32_t max_vertices, uint32_t *split,
                                struct scn_error *err);

/* A deep copy of src with only the attributes asked for (SCN_MESH_* bits;
 * tangents bring normals and uvs; one src lacks stays NULL), mesh_copy.c.
 * The water cache is not copied. */
int scn_mesh_copy(const struct scn_mesh *src, uint32_t attributes, struct scn_mesh *out,
                  struct scn_error *err);

void scn_mesh_free(struct scn_mesh *mesh);

#endif /* SCN_MESH_H */
