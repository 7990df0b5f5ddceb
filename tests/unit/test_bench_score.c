/* test_bench_score.c -- the sweep's arithmetic (bench/bench_score.h): image
 * error figures, the Pareto front on hand-made and random sets, the chordal
 * and silhouette predictions, Schlick's worst error; and its files
 * (bench/bench_sweep.h): the Markdown splice, the per-scene Pareto marks, the
 * CSV and the targets. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "bench_score.h"
#include "bench_sweep.h"
#include "optics.h"

#define PI 3.14159265358979323846

static void assert_near(double actual, double expected, double tol)
{
    if (!(fabs(actual - expected) <= tol))
        fail_msg("got %.17g, expected %.17g (tolerance %g)", actual, expected, tol);
}

/* An 8-bit w x h image of one colour, alpha 255. */
static void solid8(struct scn_image *img, int w, int h, int r, int g, int b)
{
    assert_int_equal(scn_image_alloc(img, w, h, false, NULL), 0);
    for (int i = 0; i < w * h; i++) {
        img->pixels8[4 * i + 0] = (uint8_t)r;
        img->pixels8[4 * i + 1] = (uint8_t)g;
        img->pixels8[4 * i + 2] = (uint8_t)b;
        img->pixels8[4 * i + 3] = 255;
    }
}

/* --- scores ---------------------------------------------------------------- */

static void test_score_identical(void **state)
{
    struct scn_image a, b;
    solid8(&a, 7, 5, 10, 200, 30);
    solid8(&b, 7, 5, 10, 200, 30);
    struct bench_score s;
    assert_int_equal(bench_score_image(&a, &b, &s, NULL), 0);
    assert_near(s.rmse, 0.0, 0.0);
    assert_true(isinf(s.psnr) && s.psnr > 0);
    assert_near(s.mean_abs, 0.0, 0.0);
    assert_near(s.p99_abs, 0.0, 0.0);
    assert_near(s.pct_over_3, 0.0, 0.0);
    scn_image_free(&a);
    scn_image_free(&b);
}

/* One channel 3 levels off is not "over 3/255"; 4 levels is. */
static void test_score_known_difference(void **state)
{
    struct scn_image ref, img;
    solid8(&ref, 4, 4, 10, 10, 10);
    solid8(&img, 4, 4, 13, 10, 10);
    struct bench_score s;
    assert_int_equal(bench_score_image(&ref, &img, &s, NULL), 0);
    /* Channel errors (3, 0, 0) everywhere: RMS sqrt(9 / 3), mean 1. */
    assert_near(s.rmse, sqrt(3.0), 1e-12);
    assert_near(s.mean_abs, 1.0, 1e-12);
    assert_near(s.p99_abs, 3.0, 1e-6);
    assert_near(s.max_abs, 3.0, 1e-9);
    assert_near(s.pct_over_3, 0.0, 0.0);
    assert_near(s.psnr, 20.0 * log10(255.0 / sqrt(3.0)), 1e-9);
    scn_image_free(&img);
    solid8(&img, 4, 4, 14, 10, 10);
    assert_int_equal(bench_score_image(&ref, &img, &s, NULL), 0);
    assert_near(s.pct_over_3, 100.0, 1e-12);
    /* Alpha is not scored. */
    img.pixels8[3] = 0;
    struct bench_score s2;
    assert_int_equal(bench_score_image(&ref, &img, &s2, NULL), 0);
    assert_near(s2.rmse, s.rmse, 0.0);
    scn_image_free(&ref);
    scn_image_free(&img);
}

/* Nearest-rank percentile over each pixel's largest channel error. */
static void test_score_percentile(void **state)
{
    struct scn_image ref, img;
    solid8(&ref, 100, 1, 0, 0, 0);
    solid8(&img, 100, 1, 0, 0, 0);
    /* Pixel i is i levels off in green, reversed order to exercise the
     * selection: sorted 0..99, the 99th of 100 is 98. */
    for (int i = 0; i < 100; i++)
        img.pixels8[4 * i + 1] = (uint8_t)(99 - i);
    struct bench_score s;
    assert_int_equal(bench_score_image(&ref, &img, &s, NULL), 0);
    assert_near(s.p99_abs, 98.0, 1e-6);
    assert_near(s.max_abs, 99.0, 1e-9);
    scn_image_free(&ref);
    scn_image_free(&img);

    /* 150 pixels 0..149 levels off: 0.99 * 150 = 148.5, so the rank is
     * the 149th, the value 148 (not 147). */
    solid8(&ref, 150, 1, 0, 0, 0);
    solid8(&img, 150, 1, 0, 0, 0);
    for (int i = 0; i < 150; i++)
        img.pixels8[4 * ((i * 7) % 150)] = (uint8_t)i;
    assert_int_equal(bench_score_image(&ref, &img, &s, NULL), 0);
    assert_near(s.p99_abs, 148.0, 1e-6);
    scn_image_free(&ref);
    scn_image_free(&img);

    /* 1000 pixels: 10 bad ones are the top 1% (p99 still 0), 11 are not. */
    for (int bad = 10; bad <= 11; bad++) {
        solid8(&ref, 40, 25, 0, 0, 0);
        solid8(&img, 40, 25, 0, 0, 0);
        for (int i = 0; i < bad; i++)
            img.pixels8[4 * (i * 89 % 1000) + 2] = 50;
        assert_int_equal(bench_score_image(&ref, &img, &s, NULL), 0);
        assert_near(s.p99_abs, bad == 10 ? 0.0 : 50.0, 1e-6);
        assert_near(s.pct_over_3, bad / 10.0, 1e-9);
        scn_image_free(&ref);
        scn_image_free(&img);
    }
}

/* A float reference is taken as displayed: clamped to [0, 1], NaN as 0. */
static void test_score_float_reference(void **state)
{
    struct scn_image ref, img;
    assert_int_equal(scn_image_alloc(&ref, 2, 1, true, NULL), 0);
    float values[8] = {1.7f, 2.0f, -0.5f, 1, NAN, 0.5f, 0.25f, 1};
    memcpy(ref.pixelsf, values, sizeof values);
    solid8(&img, 2, 1, 255, 255, 0);
    img.pixels8[4] = 0;
    img.pixels8[5] = 255; /* 0.5 off */
    img.pixels8[6] = 64;  /* 0.25 + 0.25/255 */
    struct bench_score s;
    assert_int_equal(bench_score_image(&ref, &img, &s, NULL), 0);
    /* Channel errors in 1/255: 0 0 0 | 0 127.5 0.25. */
    assert_near(s.mean_abs, (127.5 + 0.25) / 6.0, 1e-4);
    assert_near(s.max_abs, 127.5, 1e-4);
    assert_near(s.pct_over_3, 50.0, 1e-12);
    scn_image_free(&ref);
    scn_image_free(&img);
}

static void test_score_refuses_mismatch(void **state)
{
    struct scn_image a, b;
    solid8(&a, 4, 3, 0, 0, 0);
    solid8(&b, 3, 4, 0, 0, 0);
    struct bench_score s = {.rmse = 42};
    struct scn_error err = {""};
    assert_int_equal(bench_score_image(&a, &b, &s, &err), -1);
    assert_non_null(strstr(err.message, "3x4"));
    assert_near(s.rmse, 42, 0); /* untouched */
    assert_int_equal(bench_score_image(NULL, &b, &s, &err), -1);
    scn_image_free(&a);
    scn_image_free(&b);
}

/* --- Pareto ------------------------------------------------------------------- */

static void test_pareto_hand_made(void **state)
{
    /*            A    B    C    D    E    F    G    H    I    J   */
    double c[] = {1,   2,   3,   3,   4,   0.5, 2,   NAN, 5,   2.5};
    double e[] = {10,  5,   5,   1,   2,   20,  5,   0,   NAN, 6};
    /* E is dominated by D (slower and worse); J by B; C has B's error and
     * is slower, but not less accurate: a tie, on the front; G equals B and
     * neither dominates the other; H and I (NaN) are never on the front and
     * H's error of 0 dominates nothing. */
    bool expected[] = {true, true, true, true, false, true, true, false, false, false};
    bool front[10];
    assert_int_equal(bench_pareto_mark(c, e, 10, front), 0);
    for (int i = 0; i < 10; i++)
        if (front[i] != expected[i])
            fail_msg("row %c: front %d, expected %d", 'A' + i, front[i], expected[i]);
    assert_int_equal(bench_pareto_mark(c, e, 0, front), 0);
    assert_int_equal(bench_pareto_mark(c, e, -1, front), -1);
    assert_int_equal(bench_pareto_mark(NULL, e, 3, front), -1);
    /* One point is its own front. */
    assert_int_equal(bench_pareto_mark(c, e, 1, front), 0);
    assert_true(front[0]);
}

static bool dominates(double c1, double e1, double c2, double e2)
{
    return c1 < c2 && e1 < e2;
}

/* Random sets on a coarse grid (many ties): no front point dominates
 * another, and every point off the front is dominated by one on it (strict
 * dominance is transitive, so a dominated point has a dominator on the
 * front). */
static void test_pareto_properties(void **state)
{
    srand(12345);
    for (int trial = 0; trial < 200; trial++) {
        int n = 1 + rand() % 40;
        double c[40], e[40];
        bool f[40];
        for (int i = 0; i < n; i++) {
            c[i] = rand() % 8;
            e[i] = rand() % 8;
        }
        assert_int_equal(bench_pareto_mark(c, e, n, f), 0);
        int on = 0;
        for (int i = 0; i < n; i++) {
            on += f[i];
            bool dominated = false;
            for (int j = 0; j < n; j++)
                if (f[j] && dominates(c[j], e[j], c[i], e[i]))
                    dominated = true;
            if (f[i] == dominated)
                fail_msg("trial %d point %d (%g, %g): front %d but dominated %d", trial, i,
                         c[i], e[i], f[i], dominated);
        }
        assert_true(on >= 1);
    }
}

/* --- predictions ---------------------------------------------------------------- */

static void test_chordal(void **state)
{
    assert_near(bench_chordal_error(3.0, 64), 3.0 * (1.0 - cos(PI / 64)), 1e-15);
    assert_near(bench_chordal_error(1.0, 4), 1.0 - sqrt(0.5), 1e-15);
    assert_near(bench_chordal_error(2.0, 3), 1.0, 1e-15); /* triangle: r (1 - 1/2) */
    /* Large n: r pi^2 / (2 n^2), where 1 - cos loses every digit. */
    double n = 1e7;
    assert_near(bench_chordal_error(1.0, (int)n) / (PI * PI / (2 * n * n)), 1.0, 1e-9);
    assert_true(isnan(bench_chordal_error(1.0, 2)));
    assert_true(isnan(bench_chordal_error(-1.0, 8)));
}

/* The sagitta seen at the silhouette: the closed form against a numerical
 * derivative of where the silhouette of a sphere of radius r + delta lands
 * on the image (y = f tan a, sin a = r / d). */
static void test_silhouette_pixels(void **state)
{
    double f = 300.0 / tan(PI / 6);
    double ppu = bench_silhouette_pixels_per_unit(3.0, 10.0, 60.0, 600);
    assert_near(ppu, f * 100.0 / pow(91.0, 1.5), 1e-9);
    assert_near(ppu, 59.86, 0.01); /* the earth scene */
    double h = 1e-6;
    double y1 = f * tan(asin((3.0 + h) / 10.0)), y0 = f * tan(asin((3.0 - h) / 10.0));
    assert_near(ppu, (y1 - y0) / (2 * h), 1e-4);
    /* Nearer than the old small-angle figure 300 / (s tan 30). */
    assert_true(ppu > 300.0 / (sqrt(91.0) * tan(PI / 6)));
    assert_true(isnan(bench_silhouette_pixels_per_unit(3.0, 3.0, 60.0, 600)));
    assert_true(isnan(bench_silhouette_pixels_per_unit(3.0, 10.0, 180.0, 600)));
    assert_true(isnan(bench_silhouette_pixels_per_unit(3.0, 10.0, 60.0, 0)));
}

static void test_schlick_worst(void **state)
{
    double e = 0, a = 0;
    assert_int_equal(bench_schlick_worst_error(1.0, 1.333, 91, &e, &a), 0);
    /* No denser brute-force scan finds worse. */
    double r0 = scn_fresnel_r0(1.0, 1.333), best = 0, best_a = 0;
    for (int i = 0; i <= 900000; i++) {
        double deg = i * 1e-4, c = cos(deg * PI / 180);
        double d = fabs(scn_schlick(r0, c) - scn_fresnel_exact(1.0, 1.333, c));
        if (d > best) {
            best = d;
            best_a = deg;
        }
    }
    assert_near(e, best, 1e-9);
    assert_near(a, best_a, 0.01);
    /* The figure the docs quote: about 0.059 near 84 degrees. */
    assert_true(e > 0.05 && e < 0.07);
    assert_true(a > 80 && a < 88);
    assert_int_equal(bench_schlick_worst_error(1.0, 1.333, 1, &e, &a), -1);
    assert_int_equal(bench_schlick_worst_error(0.0, 1.333, 91, &e, &a), -1);
    assert_int_equal(bench_schlick_worst_error(1.0, NAN, 91, &e, &a), -1);
}

/* --- the files ------------------------------------------------------------------ */

static void test_splice(void **state)
{
    const char *gen = BENCH_SWEEP_MD_BEGIN "\nTABLE\n" BENCH_SWEEP_MD_END "\n";
    char *out = NULL;
    /* New document. */
    assert_int_equal(bench_sweep_splice(NULL, 0, gen, &out, NULL), 0);
    assert_non_null(strstr(out, "TABLE"));
    assert_int_equal(strncmp(out, "# ", 2), 0);
    free(out);
    /* Prose around the old tables survives; the old tables do not. A marker
     * quoted inside a line of prose is not a marker. */
    const char *old = "# Title\n\nIntro mentions " BENCH_SWEEP_MD_END " inline.\n\n"
                      BENCH_SWEEP_MD_BEGIN "\nOLD TABLE\n" BENCH_SWEEP_MD_END "\n\n## After\nprose\n";
    assert_int_equal(bench_sweep_splice(old, strlen(old), gen, &out, NULL), 0);
    assert_null(strstr(out, "OLD TABLE"));
    assert_non_null(strstr(out, "TABLE"));
    assert_non_null(strstr(out, "Intro mentions"));
    assert_non_null(strstr(out, "\n## After\nprose\n"));
    assert_int_equal(strncmp(out, "# Title\n", 8), 0);
    /* Spliced twice: the same text (idempotent). */
    char *again = NULL;
    assert_int_equal(bench_sweep_splice(out, strlen(out), gen, &again, NULL), 0);
    assert_string_equal(out, again);
    free(again);
    free(out);
    /* Prose without markers: the tables are appended. */
    const char *prose = "# Mine\nno tables yet";
    assert_int_equal(bench_sweep_splice(prose, strlen(prose), gen, &out, NULL), 0);
    assert_int_equal(strncmp(out, "# Mine\nno tables yet\n", 21), 0);
    assert_non_null(strstr(out, "TABLE"));
    free(out);
    /* A begin without an end is refused, not guessed at. */
    const char *broken = "x\n" BENCH_SWEEP_MD_BEGIN "\nhalf\n";
    struct scn_error err = {""};
    out = NULL;
    assert_int_equal(bench_sweep_splice(broken, strlen(broken), gen, &out, &err), -1);
    assert_null(out);
    assert_non_null(strstr(err.message, "end marker"));
}

static struct bench_sweep_row make_row(int scene, const char *knob, const char *value, double ms,
                                     double rmse)
{
    struct bench_sweep_row r;
    memset(&r, 0, sizeof r);
    r.scene = scene;
    r.knob = knob;
    r.value = value;
    r.ms_median = ms;
    r.ms_p10 = ms * 0.9;
    r.ms_p90 = ms * 1.1;
    r.gl_ms = NAN;
    r.score.rmse = rmse;
    r.score.psnr = 20 * log10(255 / rmse);
    r.predicted = NAN;
    return r;
}

/* Rows of two scenes: a scene's rows are never dominated by another's. */
static void test_report(void **state)
{
    struct bench_sweep_row rows[5] = {
        make_row(0, "preset", "default", 10, 1.0),
        make_row(0, "msaa", "4", 20, 2.0),          /* dominated by the default */
        make_row(1, "preset", "default", 15, 3.0),  /* slower and worse than scene 0's */
        make_row(0, "sphere_slices", "8/4", 5, 8.0),
        make_row(1, "preset", "draft", 30, 4.0),    /* dominated within scene 1 */
    };
    rows[3].predicted = 2.5;
    bench_sweep_mark_pareto(rows, 5);
    assert_true(rows[0].pareto);
    assert_false(rows[1].pareto);
    assert_true(rows[2].pareto);
    assert_true(rows[3].pareto);
    assert_false(rows[4].pareto);

    struct bench_sweep_report rep;
    memset(&rep, 0, sizeof rep);
    rep.load_min = rep.load_max = NAN;
    snprintf(rep.machine, sizeof rep.machine, "test machine");
    snprintf(rep.backend, sizeof rep.backend, "test backend");
    snprintf(rep.renderer, sizeof rep.renderer, "test renderer");
    rep.frames = 20;
    rep.warmup = 3;
    rep.scene_count = 2;
    snprintf(rep.scenes[0].name, sizeof rep.scenes[0].name, "earth");
    snprintf(rep.scenes[0].reference, sizeof rep.scenes[0].reference, "cpu, 64spp");
    snprintf(rep.scenes[1].name, sizeof rep.scenes[1].name, "pool");
    snprintf(rep.scenes[1].reference, sizeof rep.scenes[1].reference, "gl converged");
    rep.rows = rows;
    rep.row_count = 5;

    char *md = NULL;
    assert_int_equal(bench_sweep_markdown(&rep, &md, NULL), 0);
    assert_non_null(strstr(md, "test machine"));
    assert_non_null(strstr(md, "| ★ | preset | default | 10.00 |"));
    assert_non_null(strstr(md, "|  | msaa | 4 | 20.00 |"));
    /* Scene 0's default: 48 dB, on the front, and 2x the 8/4 row's time,
     * but that one does not reach 40 dB (30.1): the default is the fastest
     * that does. Scene 1's default is 15 ms, within 16.7. */
    assert_non_null(strstr(md, "fastest row reaching 40 dB: preset = default at 10.00 ms"));
    assert_non_null(strstr(md, "1.00x its time; target <= 1.3x: **met**"));
    assert_non_null(strstr(md, "on the Pareto front: **met**"));
    assert_non_null(strstr(md, "15.00 ms per frame (67 fps); target <= 16.7 ms: **met**"));
    assert_non_null(strstr(md, "PSNR 38.59 dB against the reference; target >= 40 dB: "
                               "**not met**"));
    free(md);

    char dir[] = "/tmp/test_bench_score_XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[256];
    snprintf(path, sizeof path, "%s/t.csv", dir);
    assert_int_equal(bench_sweep_write_csv(path, &rep, NULL), 0);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[512];
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, BENCH_SWEEP_CSV_HEADER "\n");
    int lines = 0;
    bool saw_slices = false;
    while (fgets(line, sizeof line, f)) {
        lines++;
        int commas = 0;
        for (char *p = line; *p; p++)
            commas += *p == ',';
        assert_int_equal(commas, 14);
        /* The comma in the reference name was replaced, not quoted. */
        if (strncmp(line, "earth,", 6) == 0)
            assert_non_null(strstr(line, ",cpu_ 64spp,"));
        if (strstr(line, "sphere_slices,8/4")) {
            saw_slices = true;
            assert_non_null(strstr(line, ",nan,")); /* gl_ms */
            assert_non_null(strstr(line, ",1,2.5\n"));
        }
    }
    fclose(f);
    assert_int_equal(lines, 5);
    assert_true(saw_slices);
    remove(path);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_score_identical),
        cmocka_unit_test(test_score_known_difference),
        cmocka_unit_test(test_score_percentile),
        cmocka_unit_test(test_score_float_reference),
        cmocka_unit_test(test_score_refuses_mismatch),
        cmocka_unit_test(test_pareto_hand_made),
        cmocka_unit_test(test_pareto_properties),
        cmocka_unit_test(test_chordal),
        cmocka_unit_test(test_silhouette_pixels),
        cmocka_unit_test(test_schlick_worst),
        cmocka_unit_test(test_splice),
        cmocka_unit_test(test_report),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
