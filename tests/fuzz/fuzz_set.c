/* fuzz_set.c -- libFuzzer target: the `--set KEY=VALUE` path language on
 * its own, applied to one fixed scene that has every section (camera with
 * an orientation, image, lights, textures, environments, materials with
 * effects, each object type, quality), so that every path the fuzzer
 * finds reaches a real node.
 *
 * Input: NUL-separated overrides "key.path=value" (at most
 * SCN_FUZZ_MAX_OVERRIDES; a piece without '=' is a key with an empty
 * value). Each input is applied twice: when parsing, and again after the
 * "draft" preset as `--quality draft --set quality.X=...` does. The
 * contract: 0 with a scene whose counts and indices are in range, or -1
 * with *out untouched and a non-empty one-line message.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"

#define SCN_FUZZ_MAX_OVERRIDES 8

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char base_scene[] =
    "{\"camera\": {\"position\": [0, 1, 8], \"orientation\": [1, 0, 0, 0], \"fov\": 50,"
    " \"near\": 0.1, \"far\": 100},"
    " \"image\": {\"width\": 32, \"height\": 24}, \"ambient\": [0.1, 0.1, 0.1], \"time\": 0.5,"
    " \"background\": {\"effect\": \"background\", \"environment\": \"sky\"},"
    " \"lights\": [{\"position\": [4, 5, 6], \"color\": [1, 1, 1]}],"
    " \"textures\": {\"t\": \"t.png\", \"n\": {\"file\": \"n.png\", \"filter\": \"bilinear\"}},"
    " \"environments\": {\"sky\": {\"generate\": \"sky\", \"size\": 64},"
    "  \"map\": {\"spheremap\": \"s.png\"}},"
    " \"materials\": {\"a\": {\"diffuse\": [1, 0, 0], \"texture\": \"t\", \"shininess\": 8},"
    "  \"b\": {\"effect\": {\"name\": \"bump\", \"normal_map\": \"n\"}},"
    "  \"c\": {\"ior\": 1.33, \"effect\": {\"name\": \"fresnel\", \"environment\": \"sky\"}}},"
    " \"objects\": [{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"material\": \"a\"},"
    "  {\"type\": \"triangle\", \"vertices\": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],"
    "   \"material\": \"b\"},"
    "  {\"type\": \"quad\", \"corner\": [-1, -1, 0], \"edge_u\": [2, 0, 0], \"edge_v\": [0, 2, 0],"
    "   \"material\": \"b\"},"
    "  {\"type\": \"water\", \"position\": [0, -1, 0], \"scale\": [2, 0.2, 2],"
    "   \"resolution\": [8, 8], \"waves\": [{\"origin\": [0, 0], \"falloff\": 1,"
    "   \"amplitude\": 0.1, \"time_rate\": 1, \"frequency\": 3}], \"material\": \"c\"}],"
    " \"quality\": {\"sphere_slices\": 16, \"sphere_stacks\": 8, \"msaa\": 1}}";

static void require(int ok, const char *what, const char *detail)
{
    if (!ok) {
        fprintf(stderr, "fuzz_set: contract broken: %s: %s\n", what, detail ? detail : "");
        abort();
    }
}

static void require_message(const struct scn_error *err)
{
    require(memchr(err->message, '\0', sizeof err->message) != NULL, "message not terminated",
            "");
    require(err->message[0] != '\0', "failure without a message", "");
    require(strchr(err->message, '\n') == NULL && strchr(err->message, '\r') == NULL,
            "message spans lines", err->message);
}

static void require_scene(const struct scene *s)
{
    require(s->width >= 1 && s->width <= SCN_MAX_IMAGE_SIDE && s->height >= 1 &&
                s->height <= SCN_MAX_IMAGE_SIDE,
            "image size out of bounds", "");
    require(s->object_count >= 0 && s->object_count <= SCN_MAX_OBJECTS,
            "object count out of bounds", "");
    for (int i = 0; i < s->object_count; i++)
        require(s->objects[i].material >= 0 && s->objects[i].material < s->material_count,
                "an object's material index out of range", "");
    for (int i = 0; i < s->material_count; i++)
        require(s->materials[i].texture >= -1 && s->materials[i].texture < s->texture_count,
                "a material's texture index out of range", "");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *copy = malloc(size + 1);
    if (!copy)
        return 0;
    memcpy(copy, data, size);
    copy[size] = '\0';
    struct scn_override ov[SCN_FUZZ_MAX_OVERRIDES];
    int ov_count = 0;
    for (size_t at = 0; at < size && ov_count < SCN_FUZZ_MAX_OVERRIDES;) {
        char *piece = copy + at;
        size_t n = strlen(piece);
        char *eq = strchr(piece, '=');
        if (eq)
            *eq = '\0';
        ov[ov_count].key_path = piece;
        ov[ov_count].value = eq ? eq + 1 : "";
        ov_count++;
        at += n + 1;
    }

    static char sentinel_storage;
    struct scene *sentinel = (struct scene *)(void *)&sentinel_storage;
    struct scene *s = sentinel;
    struct scn_error err;
    memset(&err, 0, sizeof err);
    int rc = scn_scene_parse(base_scene, sizeof base_scene - 1, "fuzz.json", "fuzz-set-dir",
                             ov, ov_count, &s, &err);
    if (rc == 0) {
        require(s != NULL && s != sentinel, "success without a scene", "");
        require_scene(s);
        /* The same overrides at a preset (the file, the preset, then the
         * --set quality.* keys): a preset adds no error of its own. */
        struct scene *at_draft = NULL;
        memset(&err, 0, sizeof err);
        if (scn_scene_parse_at_quality(base_scene, sizeof base_scene - 1, "fuzz.json",
                                       "fuzz-set-dir", "draft", ov, ov_count, &at_draft,
                                       &err) == 0) {
            require_scene(at_draft);
            scn_scene_free(at_draft);
        } else {
            require(0, "valid overrides refused at the draft preset", err.message);
        }
        scn_scene_free(s);
    } else {
        require(rc == -1, "return value neither 0 nor -1", "");
        require(s == sentinel, "*out changed on failure", err.message);
        require_message(&err);
    }
    free(copy);
    return 0;
}
