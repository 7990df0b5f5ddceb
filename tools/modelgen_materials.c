/* modelgen_materials.c -- `modelgen materials-gltf|materials-glb OUT
 * [split]`: six 2x2 quads in a row at z = 0, each facing +z (wound
 * counter-clockwise seen from +z), quad k centred at x = 2.5 (k - 2.5),
 * with uvs (0,0)..(1,1) and normals +z, each drawn with a material of its
 * own. Without split they are the six primitives of one mesh (glTF 2.0
 * §3.7.2: one material per primitive) placed by one node "panels"; with
 * split, six meshes, each placed by a node named as its material. The
 * materials (glTF 2.0 §3.9), in order:
 *
 *   0 paint   baseColorFactor (0.8, 0.2, 0.1, 1), metallic 0, roughness 0.5
 *   1 gold    (1, 0.766, 0.336, 1), metallic 1, roughness 0.3
 *   2 cutout  (1, 1, 1, 1) times a 4x4 RGBA baseColorTexture whose left two
 *             columns have alpha 0 and right two alpha 255 (all white),
 *             alphaMode MASK, alphaCutoff 0.5, metallic 0, roughness 1,
 *             sampler wrap CLAMP_TO_EDGE in s, MIRRORED_REPEAT in t
 *   3 leaf    (0.2, 0.7, 0.2, 1), metallic 0, roughness 0.6, doubleSided
 *   4 lamp    (0, 0, 0, 1), metallic 0, roughness 1, emissiveFactor
 *             (0.5, 0.25, 0.125) with KHR_materials_emissive_strength 2
 *             (so (1, 0.5, 0.25)); with the variant occlusion also an
 *             occlusionTexture (the cut-out's image), which phong cannot
 *             draw (a note, never silence)
 *   5 glass   (0.2, 0.4, 1, 0.4), metallic 0, roughness 0.1, alphaMode BLEND
 *
 * The image is a data: URI in a .gltf and a bufferView in a .glb's BIN
 * chunk (§3.9.2, §4.4). Variants: occlusion (above); colors (.gltf only):
 * the paint quad's four vertices have COLOR_0 (0.2, 0.4, 0.8, 1) (51, 102,
 * 204 of 255), float VEC4; colortexture (.gltf only): instead the paint
 * material has a 1x1 base colour texture of that colour. glTF 2.0 §3.9.2
 * multiplies factor, texture and COLOR_0 alike, so the two draw the same.
 * transform: the cut-out's texture has KHR_texture_transform offset (0.2,
 * -0.1), rotation 0.3, scale (1.5, 0.8); transformbaked: none, its uvs put
 * through that transform instead (by the extension's formula, in glTF's uv
 * space). uv1 (.gltf only): the cut-out's uvs as TEXCOORD_1, its
 * TEXCOORD_0 all (0.9, 0.1), its texture's texCoord 1. Values a test needs
 * are in tests/cli/model_materials.sh too,
 * written out independently. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modelgen.h"

#define QUADS 6
/* Bytes of one quad's data: 4 positions and 4 normals (vec3 float), 4 uvs
 * (vec2 float), 6 indices (uint32). */
#define QUAD_BYTES (48 + 48 + 32 + 24)

static void put_f32(unsigned char *p, float v)
{
    uint32_t u;
    memcpy(&u, &v, sizeof u);
    for (int k = 0; k < 4; k++)
        p[k] = (unsigned char)(u >> (8 * k));
}

static void put_u32(unsigned char *p, uint32_t v)
{
    for (int k = 0; k < 4; k++)
        p[k] = (unsigned char)(v >> (8 * k));
}

/* The transform variants' KHR_texture_transform on the cut-out's texture,
 * and the same applied to its uvs by the extension's own formula (its
 * README's GLSL: translation * rotation * scale, in glTF's uv space). */
static const double tt_offset[2] = {0.2, -0.1}, tt_rotation = 0.3, tt_scale[2] = {1.5, 0.8};
static void tt_apply(double *u, double *v)
{
    double x = tt_scale[0] * *u, y = tt_scale[1] * *v;
    double c = cos(tt_rotation), s = sin(tt_rotation);
    *u = c * x - s * y + tt_offset[0];
    *v = s * x + c * y + tt_offset[1];
}

/* Quad k's data at p (glTF's little-endian layout, §3.6.2.1). glTF's uv
 * origin is the image's top-left, so v is written as 1 - v (the bottom
 * row of the quad samples the bottom of the image). baked: the cut-out's
 * uvs through tt_apply. */
static void quad_data(int k, unsigned char *p, bool baked, bool uv1)
{
    float cx = 2.5f * ((float)k - 2.5f);
    static const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; i++) {
        put_f32(p + 12 * i, cx + corner[i][0]);
        put_f32(p + 12 * i + 4, corner[i][1]);
        put_f32(p + 12 * i + 8, 0);
        put_f32(p + 48 + 12 * i, 0);
        put_f32(p + 48 + 12 * i + 4, 0);
        put_f32(p + 48 + 12 * i + 8, 1);
        double u = (corner[i][0] + 1) / 2, v = 1 - (corner[i][1] + 1) / 2;
        if (baked && k == 2)
            tt_apply(&u, &v);
        if (uv1 && k == 2) { /* the real uvs go to TEXCOORD_1 */
            u = 0.9;
            v = 0.1;
        }
        put_f32(p + 96 + 8 * i, (float)u);
        put_f32(p + 96 + 8 * i + 4, (float)v);
    }
    static const uint32_t index[6] = {0, 1, 2, 0, 2, 3};
    for (int i = 0; i < 6; i++)
        put_u32(p + 128 + 4 * i, index[i]);
}

/* The cut-out's image: 4x4 white, alpha 0 in the left two columns. */
static unsigned char *cutout_png(size_t *size)
{
    unsigned char px[4 * 4 * 4];
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++) {
            unsigned char *q = px + 4 * (4 * y + x);
            q[0] = q[1] = q[2] = 255;
            q[3] = x < 2 ? 0 : 255;
        }
    return modelgen_png(4, 4, 4, px, size);
}

/* A format: %s is the lamp's occlusionTexture member, or "". */
static const char *const materials_json =
    "\"materials\":["
    "{\"name\":\"paint\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.8,0.2,0.1,1],"
    "\"metallicFactor\":0,\"roughnessFactor\":0.5}},"
    "{\"name\":\"gold\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,0.766,0.336,1],"
    "\"metallicFactor\":1,\"roughnessFactor\":0.3}},"
    "{\"name\":\"cutout\",\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0},"
    "\"metallicFactor\":0,\"roughnessFactor\":1},\"alphaMode\":\"MASK\",\"alphaCutoff\":0.5},"
    "{\"name\":\"leaf\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.2,0.7,0.2,1],"
    "\"metallicFactor\":0,\"roughnessFactor\":0.6},\"doubleSided\":true},"
    "{\"name\":\"lamp\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[0,0,0,1],"
    "\"metallicFactor\":0,\"roughnessFactor\":1},\"emissiveFactor\":[0.5,0.25,0.125],"
    "%s"
    "\"extensions\":{\"KHR_materials_emissive_strength\":{\"emissiveStrength\":2}}},"
    "{\"name\":\"glass\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.2,0.4,1,0.4],"
    "\"metallicFactor\":0,\"roughnessFactor\":0.1},\"alphaMode\":\"BLEND\"}],"
    /* 33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT (§5.26). */
    "\"samplers\":[{\"wrapS\":33071,\"wrapT\":33648}],";

static const char *const names[QUADS] = {"paint", "gold", "cutout", "leaf", "lamp", "glass"};

/* The paint quad's constant colour, as a 1x1 PNG. */
static unsigned char *color_png(size_t *size)
{
    static const unsigned char px[3] = {51, 102, 204};
    return modelgen_png(1, 1, 3, px, size);
}

/* text with its first `anchor` replaced by `with`, malloc'd; NULL when
 * out of memory or the anchor is not there. */
static char *replaced_once(const char *text, const char *anchor, const char *with)
{
    const char *at = strstr(text, anchor);
    size_t n = strlen(text) + strlen(with) + 1;
    char *out = at ? malloc(n) : NULL;
    if (out)
        snprintf(out, n, "%.*s%s%s", (int)(at - text), text, with, at + strlen(anchor));
    return out;
}

int modelgen_write_materials(const char *out, int glb, const char *variant)
{
    bool split = variant && strcmp(variant, "split") == 0;
    bool occlusion = variant && strcmp(variant, "occlusion") == 0;
    bool colors = variant && strcmp(variant, "colors") == 0;
    bool colortexture = variant && strcmp(variant, "colortexture") == 0;
    bool transform = variant && strcmp(variant, "transform") == 0;
    bool baked = variant && strcmp(variant, "transformbaked") == 0;
    bool uv1 = variant && strcmp(variant, "uv1") == 0;
    if ((variant && !split && !occlusion && !colors && !colortexture && !transform && !baked &&
         !uv1) ||
        (glb && (colors || colortexture || uv1)))
        return -2;
    size_t png_size;
    unsigned char *png = cutout_png(&png_size);
    /* colors: 4 RGBA floats after the quads (64 bytes, bufferView 24). */
    size_t quads = (size_t)QUADS * QUAD_BYTES + (colors ? 64 : 0) + (uv1 ? 32 : 0),
           total = quads + png_size;
    unsigned char *bin = png ? malloc(total) : NULL;
    char *json = NULL;
    size_t json_len = 0;
    FILE *f = bin ? open_memstream(&json, &json_len) : NULL;
    if (!f) {
        free(png);
        free(bin);
        return -1;
    }
    for (int k = 0; k < QUADS; k++)
        quad_data(k, bin + (size_t)k * QUAD_BYTES, baked, uv1);
    /* uv1: the cut-out's own uvs as TEXCOORD_1 (bufferView 24). */
    for (int i = 0; uv1 && i < 4; i++) {
        static const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        put_f32(bin + (size_t)QUADS * QUAD_BYTES + 8 * i, (corner[i][0] + 1) / 2);
        put_f32(bin + (size_t)QUADS * QUAD_BYTES + 8 * i + 4, 1 - (corner[i][1] + 1) / 2);
    }
    for (int i = 0; colors && i < 4; i++) {
        static const float rgba[4] = {51.0f / 255, 102.0f / 255, 204.0f / 255, 1};
        for (int c = 0; c < 4; c++)
            put_f32(bin + (size_t)QUADS * QUAD_BYTES + 16 * i + 4 * c, rgba[c]);
    }
    memcpy(bin + quads, png, png_size);
    fprintf(f, "{\"asset\":{\"version\":\"2.0\",\"generator\":\"tools/modelgen_materials.c\"},"
               "\"extensionsUsed\":[\"KHR_materials_emissive_strength\"%s],\"scene\":0,",
            transform ? ",\"KHR_texture_transform\"" : "");
    if (split) {
        fprintf(f, "\"scenes\":[{\"nodes\":[0,1,2,3,4,5]}],\"nodes\":[");
        for (int k = 0; k < QUADS; k++)
            fprintf(f, "%s{\"name\":\"%s\",\"mesh\":%d}", k ? "," : "", names[k], k);
        fprintf(f, "],\"meshes\":[");
        for (int k = 0; k < QUADS; k++)
            fprintf(f, "%s{\"name\":\"%s\",\"primitives\":[{\"attributes\":{\"POSITION\":%d,"
                       "\"NORMAL\":%d,\"TEXCOORD_0\":%d},\"indices\":%d,\"material\":%d}]}",
                    k ? "," : "", names[k], 4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 3, k);
        fprintf(f, "],");
    } else {
        fprintf(f, "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"name\":\"panels\",\"mesh\":0}],"
                   "\"meshes\":[{\"name\":\"panels\",\"primitives\":[");
        for (int k = 0; k < QUADS; k++)
            fprintf(f, "%s{\"attributes\":{\"POSITION\":%d,\"NORMAL\":%d,\"TEXCOORD_0\":%d%s},"
                       "\"indices\":%d,\"material\":%d}",
                    k ? "," : "", 4 * k, 4 * k + 1, 4 * k + 2,
                    colors && k == 0 ? ",\"COLOR_0\":24" : uv1 && k == 2 ? ",\"TEXCOORD_1\":24" : "",
                    4 * k + 3, k);
        fprintf(f, "]}],");
    }
    const char *materials = materials_json;
    /* The variants change one member of the materials: the cut-out's
     * texture reference, or the paint's factor followed by a texture. */
    char insert[512] = "";
    const char *anchor = "\"baseColorTexture\":{\"index\":0}";
    if (uv1)
        snprintf(insert, sizeof insert, "\"baseColorTexture\":{\"index\":0,\"texCoord\":1}");
    else if (transform)
        snprintf(insert, sizeof insert, "\"baseColorTexture\":{\"index\":0,\"extensions\":"
                 "{\"KHR_texture_transform\":{\"offset\":[%.17g,%.17g],\"rotation\":%.17g,"
                 "\"scale\":[%.17g,%.17g]}}}",
                 tt_offset[0], tt_offset[1], tt_rotation, tt_scale[0], tt_scale[1]);
    else if (colortexture) {
        anchor = "\"baseColorFactor\":[0.8,0.2,0.1,1],";
        snprintf(insert, sizeof insert, "\"baseColorFactor\":[0.8,0.2,0.1,1],"
                 "\"baseColorTexture\":{\"index\":1},");
    }
    char *swapped = insert[0] ? replaced_once(materials_json, anchor, insert) : NULL;
    if (swapped)
        materials = swapped;
    fprintf(f, materials, occlusion ? "\"occlusionTexture\":{\"index\":0}," : "");
    free(swapped);
    if (colortexture)
        fprintf(f, "\"textures\":[{\"sampler\":0,\"source\":0},{\"source\":1}],");
    else
        fprintf(f, "\"textures\":[{\"sampler\":0,\"source\":0}],");
    if (glb)
        fprintf(f, "\"images\":[{\"bufferView\":%d,\"mimeType\":\"image/png\"}],", 4 * QUADS);
    else {
        fprintf(f, "\"images\":[{\"uri\":\"data:image/png;base64,");
        modelgen_base64(f, png, png_size);
        if (colortexture) {
            size_t cs;
            unsigned char *cp = color_png(&cs);
            if (cp) {
                fprintf(f, "\"},{\"uri\":\"data:image/png;base64,");
                modelgen_base64(f, cp, cs);
                free(cp);
            }
        }
        fprintf(f, "\"}],");
    }
    fprintf(f, "\"accessors\":[");
    for (int k = 0; k < QUADS; k++) {
        float cx = 2.5f * ((float)k - 2.5f);
        fprintf(f, "%s{\"bufferView\":%d,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\","
                   "\"min\":[%g,-1,0],\"max\":[%g,1,0]},"
                   "{\"bufferView\":%d,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\"},"
                   "{\"bufferView\":%d,\"componentType\":5126,\"count\":4,\"type\":\"VEC2\"},"
                   "{\"bufferView\":%d,\"componentType\":5125,\"count\":6,\"type\":\"SCALAR\"}",
                k ? "," : "", 4 * k, (double)(cx - 1), (double)(cx + 1), 4 * k + 1,
                4 * k + 2, 4 * k + 3);
    }
    if (colors)
        fprintf(f, ",{\"bufferView\":24,\"componentType\":5126,\"count\":4,\"type\":\"VEC4\"}");
    if (uv1)
        fprintf(f, ",{\"bufferView\":24,\"componentType\":5126,\"count\":4,\"type\":\"VEC2\"}");
    fprintf(f, "],\"bufferViews\":[");
    static const int view_size[4] = {48, 48, 32, 24};
    for (int k = 0, at = 0; k < QUADS; k++)
        for (int v = 0; v < 4; v++) {
            fprintf(f, "%s{\"buffer\":0,\"byteOffset\":%d,\"byteLength\":%d%s}",
                    k || v ? "," : "", at, view_size[v],
                    v == 3 ? ",\"target\":34963" : ",\"target\":34962");
            at += view_size[v];
        }
    if (colors || uv1)
        fprintf(f, ",{\"buffer\":0,\"byteOffset\":%d,\"byteLength\":%d,\"target\":34962}",
                QUADS * QUAD_BYTES, colors ? 64 : 32);
    if (glb)
        fprintf(f, ",{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu}", quads, png_size);
    fprintf(f, "],\"buffers\":[{\"byteLength\":%zu", glb ? total : quads);
    if (!glb) {
        fprintf(f, ",\"uri\":\"data:application/octet-stream;base64,");
        modelgen_base64(f, bin, quads);
        fputc('"', f);
    }
    fprintf(f, "}]}\n");
    int rc = ferror(f) ? -1 : 0;
    if (fclose(f) != 0)
        rc = -1;
    if (rc == 0 && glb)
        rc = modelgen_write_glb(out, json, json_len, bin, total);
    else if (rc == 0) {
        FILE *o = fopen(out, "w");
        rc = o && fwrite(json, 1, json_len, o) == json_len ? 0 : -1;
        if (o && fclose(o) != 0)
            rc = -1;
    }
    free(json);
    free(bin);
    free(png);
    return rc;
}
