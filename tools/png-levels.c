/* png-levels.c -- the measurement behind png_encode.c's choice of row
 * filter and zlib strategy per --compression level: encodes one image
 * (a render of scenes/pool.json, say) with each candidate and prints the
 * median encode time of a few runs and the file's size, side by side.
 *
 * usage: png-levels IMAGE.png [RUNS]
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <zlib.h>

#include "error.h"
#include "image.h"
#include "png_encode.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs("usage: png-levels IMAGE.png [RUNS]\n", stderr);
        return 2;
    }
    int runs = argc > 2 ? atoi(argv[2]) : 9;
    if (runs < 1 || runs > 99)
        runs = 9;
    struct scn_image img;
    struct scn_error err;
    if (scn_image_read(argv[1], false, 0, &img, &err) != 0) {
        fprintf(stderr, "png-levels: %s\n", err.message);
        return 1;
    }
    static const struct {
        const char *name;
        int filter, strategy;
    } filters[] = {
        {"none", PNG_FILTER_NONE, Z_DEFAULT_STRATEGY},
        {"sub", PNG_FILTER_SUB, Z_DEFAULT_STRATEGY},
        {"up", PNG_FILTER_UP, Z_DEFAULT_STRATEGY},
        {"sub+rle", PNG_FILTER_SUB, Z_RLE},
        {"up+rle", PNG_FILTER_UP, Z_RLE},
        {"adaptive", PNG_ALL_FILTERS, Z_DEFAULT_STRATEGY},
    };
    static const int levels[] = {0, 1, 2, 3, 6, 9};
    printf("%dx%d, median of %d runs: ms / KiB\n%-6s", img.width, img.height, runs, "level");
    for (size_t f = 0; f < sizeof filters / sizeof filters[0]; f++)
        printf(" %16s", filters[f].name);
    printf("\n");
    for (size_t l = 0; l < sizeof levels / sizeof levels[0]; l++) {
        printf("%-6d", levels[l]);
        for (size_t f = 0; f < sizeof filters / sizeof filters[0]; f++) {
            struct scn_png_choice c = {filters[f].filter, filters[f].strategy, levels[l]};
            double times[99];
            size_t size = 0;
            for (int r = 0; r < runs; r++) {
                void *bytes;
                double t0 = now();
                if (scn_png_encode_with(&img, &c, &bytes, &size, &err) != 0) {
                    fprintf(stderr, "png-levels: %s\n", err.message);
                    return 1;
                }
                times[r] = now() - t0;
                free(bytes);
            }
            qsort(times, (size_t)runs, sizeof times[0], by_value);
            printf(" %7.1f / %6.0f", times[runs / 2] * 1e3, (double)size / 1024);
        }
        printf("\n");
    }
    scn_image_free(&img);
    return 0;
}
