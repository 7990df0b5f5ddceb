/* fuzz_image.c -- libFuzzer target: the image decoders (PNG, JPEG, TIFF,
 * OpenEXR, Radiance HDR, and whatever else OpenImageIO knows) through the
 * image module, as a texture or `scene compare` reads them.
 *
 * Input: the first byte picks the file extension (and so the decoder
 * OpenImageIO tries first) and whether to read as float; the rest is the
 * file, written to a temporary file that scn_image_read() then reads.
 * The image module is found through SCENE_MODULE_DIR (tools/fuzz.sh builds
 * one with the sanitizers). Besides "no crash, no leak, no undefined
 * behaviour", every call must keep image.h's contract: 0 with an image of
 * a size within the bound, or -1 with the image untouched and a non-empty
 * one-line message.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_file.h"
#include "image.h"

/* Small enough that a header claiming a huge image costs little time. */
#define FUZZ_MAX_SIDE 1024

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void require(int ok, const char *what, const char *detail)
{
    if (!ok) {
        fprintf(stderr, "fuzz_image: contract broken: %s: %s\n", what, detail ? detail : "");
        abort();
    }
}

static const char *const extensions[] = {".png", ".jpg", ".tif", ".exr", ".hdr", ".tga",
                                         ".bmp", ".ppm"};
#define EXTENSION_COUNT (sizeof extensions / sizeof extensions[0])

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    const char *ext = extensions[(data[0] >> 1) % EXTENSION_COUNT];
    bool as_float = data[0] & 1;
    char path[512];
    if (fuzz_write_file(data + 1, size - 1, "fuzz_image", ext, path, sizeof path) == 0) {
        struct scn_image img = {.width = -7};
        struct scn_error err;
        memset(&err, 0, sizeof err);
        int rc = scn_image_read(path, as_float, FUZZ_MAX_SIDE, &img, &err);
        if (rc == 0) {
            require(img.width >= 1 && img.width <= FUZZ_MAX_SIDE && img.height >= 1 &&
                        img.height <= FUZZ_MAX_SIDE,
                    "image size out of bounds", path);
            require(img.is_float == as_float, "wrong pixel type", path);
            require(as_float ? img.pixelsf != NULL : img.pixels8 != NULL, "no pixels", path);
            scn_image_free(&img);
        } else {
            require(rc == -1, "return value neither 0 nor -1", path);
            require(img.width == -7 && !img.pixels8 && !img.pixelsf, "image changed on failure",
                    err.message);
            require(memchr(err.message, '\0', sizeof err.message) != NULL,
                    "message not terminated", path);
            require(err.message[0] != '\0', "failure without a message", path);
            /* A module that does not load would turn every input into the
             * same refusal and the run into a test of nothing. Its
             * messages start so after "PATH: " (image.c); the words alone
             * may be the file's own, quoted by a decoder (an EXR header's
             * attribute type read as "bimage module" once did). */
            const char *rest = err.message;
            size_t path_len = strlen(path);
            if (strncmp(rest, path, path_len) == 0 && strncmp(rest + path_len, ": ", 2) == 0)
                rest += path_len + 2;
            require(strncmp(rest, "cannot load the image module", 28) != 0 &&
                        strncmp(rest, "image module ", 13) != 0,
                    "the image module did not load", err.message);
            require(strchr(err.message, '\n') == NULL && strchr(err.message, '\r') == NULL,
                    "message spans lines", err.message);
        }
        unlink(path);
    }
    return 0;
}
