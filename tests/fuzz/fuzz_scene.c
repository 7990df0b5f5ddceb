/* fuzz_scene.c -- libFuzzer target: the scene parser (scn_scene_parse) on
 * arbitrary bytes, as JSON and as YAML, with `--set` overrides taken from
 * the input.
 *
 * Input: the scene text up to the first NUL byte; each further NUL-separated
 * piece (at most SCN_FUZZ_MAX_OVERRIDES) is one override "key.path=value".
 * A plain scene file is therefore a plain input, and the seed corpus is the
 * project's scenes. Besides "no crash, no leak, no undefined behaviour"
 * (the sanitizers), every call must keep the parser's contract: 0 with a
 * scene, or -1 with *out untouched and a non-empty one-line message.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"

#define SCN_FUZZ_MAX_OVERRIDES 4

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* abort() is what libFuzzer reports as a crash, with the input saved. */
static void require(int ok, const char *what, const char *detail)
{
    if (!ok) {
        fprintf(stderr, "fuzz_scene: contract broken: %s: %s\n", what, detail ? detail : "");
        abort();
    }
}

static void check_one(const char *text, size_t length, const char *name,
                      const struct scn_override *ov, int ov_count)
{
    static char sentinel_storage;
    struct scene *sentinel = (struct scene *)(void *)&sentinel_storage;
    struct scene *s = sentinel;
    struct scn_error err;
    memset(&err, 0, sizeof err);
    int rc = scn_scene_parse(text, length, name, "fuzz-scene-dir", ov, ov_count, &s, &err);
    if (rc == 0) {
        require(s != NULL && s != sentinel, "success without a scene", name);
        require(s->width >= 1 && s->width <= SCN_MAX_IMAGE_SIDE && s->height >= 1 &&
                    s->height <= SCN_MAX_IMAGE_SIDE,
                "image size out of bounds", name);
        require(s->object_count >= 0 && s->object_count <= SCN_MAX_OBJECTS,
                "object count out of bounds", name);
        for (int i = 0; i < s->object_count; i++)
            /* -1 only for a mesh drawn with its file's materials (they
             * are read with the file, after the parse). */
            require(s->objects[i].file_materials
                        ? s->objects[i].material == -1 &&
                              s->objects[i].type == SCN_OBJECT_MESH
                        : s->objects[i].material >= 0 &&
                              s->objects[i].material < s->material_count,
                    "an object's material index out of range", name);
        for (int i = 0; i < s->material_count; i++)
            require(s->materials[i].texture >= -1 &&
                        s->materials[i].texture < s->texture_count,
                    "a material's texture index out of range", name);
        scn_scene_free(s);
    } else {
        require(rc == -1, "return value neither 0 nor -1", name);
        require(s == sentinel, "*out changed on failure", err.message);
        require(memchr(err.message, '\0', sizeof err.message) != NULL,
                "message not terminated", name);
        require(err.message[0] != '\0', "failure without a message", name);
        require(strchr(err.message, '\n') == NULL && strchr(err.message, '\r') == NULL,
                "message spans lines", err.message);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* The text (up to the first NUL) and the override pieces, as C strings
     * in one NUL-terminated copy. */
    char *copy = malloc(size + 1);
    if (!copy)
        return 0;
    memcpy(copy, data, size);
    copy[size] = '\0';
    size_t text_len = strnlen(copy, size);

    struct scn_override ov[SCN_FUZZ_MAX_OVERRIDES];
    int ov_count = 0;
    size_t at = text_len + 1;
    while (at < size && ov_count < SCN_FUZZ_MAX_OVERRIDES) {
        char *piece = copy + at;
        size_t n = strlen(piece);
        char *eq = strchr(piece, '=');
        if (eq) {
            *eq = '\0';
            ov[ov_count].key_path = piece;
            ov[ov_count].value = eq + 1;
        } else {
            ov[ov_count].key_path = piece;
            ov[ov_count].value = "";
        }
        ov_count++;
        at += n + 1;
    }

    /* The text in a buffer of exactly its length, without a terminator, so
     * that reading past `length` is an AddressSanitizer error. JSON
     * (libfyaml's JSON mode) and YAML see the same text. */
    char *text = malloc(text_len ? text_len : 1);
    if (text) {
        memcpy(text, data, text_len);
        check_one(text, text_len, "fuzz.json", ov, ov_count);
        check_one(text, text_len, "fuzz.yaml", ov, ov_count);
        free(text);
    }
    /* All the bytes, NULs included: refused, never read past. */
    if (text_len < size) {
        char *all = malloc(size);
        if (all) {
            memcpy(all, data, size);
            check_one(all, size, "fuzz.json", NULL, 0);
            free(all);
        }
    }
    free(copy);
    return 0;
}
