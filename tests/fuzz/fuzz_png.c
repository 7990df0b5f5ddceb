/* fuzz_png.c -- libFuzzer target: the core's own PNG decoder
 * (core/image/png_decode.c, libpng), which reads every PNG texture, with no
 * OpenImageIO module involved.
 *
 * Input: the first byte's low bit picks 8-bit or float; the rest is the
 * file, read from memory (fmemopen). Besides "no crash, no leak, no
 * undefined behaviour", every call must keep png_decode.h's contract: 0 with an image of a size within the bound, or
 * -1 with the image untouched and a non-empty one-line message that names
 * the file.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_memory.h"
#include "png_decode.h"

/* Small enough that a header claiming a huge image costs little time. */
#define FUZZ_MAX_SIDE 1024
#define FUZZ_NAME "fuzz.png"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void require(int ok, const char *what, const char *detail)
{
    if (!ok) {
        fprintf(stderr, "fuzz_png: contract broken: %s: %s\n", what, detail ? detail : "");
        abort();
    }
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
    int rc = scn_png_decode(f, FUZZ_NAME, as_float, FUZZ_MAX_SIDE, &img, &err);
    fuzz_memory_close(f, copy);
    if (rc == 0) {
        require(img.width >= 1 && img.width <= FUZZ_MAX_SIDE && img.height >= 1 &&
                    img.height <= FUZZ_MAX_SIDE,
                "image size out of bounds", NULL);
        require(img.is_float == as_float, "wrong pixel type", NULL);
        require(as_float ? img.pixelsf != NULL : img.pixels8 != NULL, "no pixels", NULL);
        scn_image_free(&img);
    } else {
        require(rc == -1, "return value neither 0 nor -1", NULL);
        require(img.width == -7 && !img.pixels8 && !img.pixelsf, "image changed on failure",
                err.message);
        require(memchr(err.message, '\0', sizeof err.message) != NULL, "message not terminated",
                NULL);
        require(strncmp(err.message, FUZZ_NAME ": ", strlen(FUZZ_NAME) + 2) == 0,
                "message does not start with the file's name", err.message);
        require(err.message[strlen(FUZZ_NAME) + 2] != '\0', "failure without a reason",
                err.message);
        require(strchr(err.message, '\n') == NULL && strchr(err.message, '\r') == NULL,
                "message spans lines", err.message);
    }
    return 0;
}
