/* fuzz_exr.c -- libFuzzer target: the core's own OpenEXR decoder
 * (core/image/exr_decode.c, OpenEXRCore), which reads every EXR texture and
 * every EXR `scene compare` is given, with no OpenImageIO module involved.
 *
 * Input: the first byte's low bit picks 8-bit or float; the rest is the
 * file, read from memory (fmemopen). Besides "no crash, no leak, no
 * undefined behaviour", every call must keep exr_decode.h's contract: 0
 * with an image of a size within the bound, 1 (a kind left to the module)
 * with the image untouched, or -1 with the image untouched and a
 * non-empty one-line message that names the file. The header-only size
 * query and the header-only "decoded here?" answer run on the same bytes
 * and must agree with the decode.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exr_decode.h"
#include "fuzz_memory.h"

/* Small enough that a header claiming a huge image costs little time. */
#define FUZZ_MAX_SIDE 1024
#define FUZZ_NAME "fuzz.exr"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void require(int ok, const char *what, const char *detail)
{
    if (!ok) {
        fprintf(stderr, "fuzz_exr: contract broken: %s: %s\n", what, detail ? detail : "");
        abort();
    }
}

static void require_message(const struct scn_error *err)
{
    require(memchr(err->message, '\0', sizeof err->message) != NULL, "message not terminated",
            NULL);
    require(strncmp(err->message, FUZZ_NAME ": ", strlen(FUZZ_NAME) + 2) == 0,
            "message does not start with the file's name", err->message);
    require(err->message[strlen(FUZZ_NAME) + 2] != '\0', "failure without a reason",
            err->message);
    require(strchr(err->message, '\n') == NULL && strchr(err->message, '\r') == NULL,
            "message spans lines", err->message);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2)
        return 0;
    bool as_float = data[0] & 1;
    unsigned char *copy;
    FILE *f = fuzz_memory_open(data + 1, size - 1, &copy);
    if (!f)
        return 0;
    struct scn_image img = {.width = -7};
    struct scn_error err;
    memset(&err, 0, sizeof err);
    int rc = scn_exr_decode(f, FUZZ_NAME, as_float, FUZZ_MAX_SIDE, &img, &err);
    int w = -1, h = -1;
    struct scn_error size_err;
    memset(&size_err, 0, sizeof size_err);
    rewind(f);
    int size_rc = scn_exr_header_size(f, FUZZ_NAME, &w, &h, &size_err);
    rewind(f);
    bool here = scn_exr_decodes(f, FUZZ_NAME);
    fuzz_memory_close(f, copy);
    require(here == (rc != 1), "scn_exr_decodes disagrees with scn_exr_decode", NULL);
    if (size_rc != 0) {
        require(size_rc == -1, "size query neither 0 nor -1", NULL);
        require(w == -1 && h == -1, "size changed on failure", size_err.message);
        require_message(&size_err);
    }
    if (rc == 0) {
        require(img.width >= 1 && img.width <= FUZZ_MAX_SIDE && img.height >= 1 &&
                    img.height <= FUZZ_MAX_SIDE,
                "image size out of bounds", NULL);
        require(img.is_float == as_float, "wrong pixel type", NULL);
        require(as_float ? img.pixelsf != NULL : img.pixels8 != NULL, "no pixels", NULL);
        require(size_rc == 0 && w == img.width && h == img.height,
                "the header's size is not the decoded image's", size_err.message);
        scn_image_free(&img);
    } else if (rc == 1) {
        require(img.width == -7 && !img.pixels8 && !img.pixelsf, "image changed when left",
                NULL);
        require(err.message[0] == '\0', "a message for a file left to the module", err.message);
    } else {
        require(rc == -1, "return value neither 0, 1 nor -1", NULL);
        require(img.width == -7 && !img.pixels8 && !img.pixelsf, "image changed on failure",
                err.message);
        require_message(&err);
    }
    return 0;
}
