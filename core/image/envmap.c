/* envmap.c -- the analytic sky and the sphere-map / cube-map mappings in
 * double precision (see envmap.h). */
#include "envmap.h"

#include <math.h>
#include <pthread.h>
#include <stddef.h>

#include "optics.h"
#include "vec3.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* Below this p (sphere-map denominator) the direction is treated as the
 * singular -z: only |xy| < 5e-13 gets here, where x/p would be 0/0-prone
 * and the limit is the rim anyway. */
#define SPHEREMAP_P_EPS 1e-12

static const double HAZE[3] = {0.75, 0.80, 0.85};
static const double ZENITH[3] = {0.15, 0.35, 0.75};
static const double SUN_COLOUR[3] = {1.0, 0.95, 0.80};
/* Ground colours: a dark green and a brown, mixed slowly by azimuth and
 * distance; lines a pale straw; the far ground fades into a dimmer haze. */
static const double GROUND_GREEN[3] = {0.16, 0.24, 0.09};
static const double GROUND_BROWN[3] = {0.30, 0.22, 0.12};
static const double GROUND_LINE[3] = {0.65, 0.62, 0.50};
static const double GROUND_HAZE[3] = {0.60, 0.64, 0.66};

/* The sun: toward +z and up, where the pool's water (camera at
 * (-2.6, 6.0, -12.4) looking at the origin) reflects it. */
static const double SUN_DIR_RAW[3] = SCN_SKY_SUN_DIR;
#define SUN_RADIUS (SCN_SKY_SUN_RADIUS_DEG * DEG)
#define SUN_EDGE (0.1 * DEG) /* half-width of the disc's soft edge */

/* Distant blocks above the horizon: azimuth (degrees, 0 toward +z, 90
 * toward +x) centre and half-width, top elevation (degrees), colour. The
 * first that covers a direction wins (listed front to back). A few stand
 * near azimuth 12, behind the pool as its camera sees it, so the water's
 * reflections show them. */
struct block {
    double az, half_width, top;
    double rgb[3];
};
static const struct block BLOCKS[] = {
    {12.0, 1.8, 15.0, {0.55, 0.28, 0.20}},  /* brick tower, below the sun */
    {4.0, 3.5, 8.0, {0.42, 0.42, 0.45}},
    {22.0, 4.0, 6.0, {0.60, 0.58, 0.55}},
    {-12.0, 5.0, 10.0, {0.45, 0.22, 0.17}},
    {-38.0, 3.0, 13.0, {0.35, 0.38, 0.45}},
    {58.0, 6.0, 5.0, {0.50, 0.45, 0.40}},
    {120.0, 4.0, 9.0, {0.44, 0.44, 0.46}},
    {180.0, 8.0, 5.0, {0.52, 0.26, 0.19}},
    {-110.0, 5.0, 7.0, {0.62, 0.60, 0.56}},
    {-160.0, 2.5, 14.0, {0.30, 0.30, 0.33}},
};


/* Angle between unit vectors, accurate near 0 (unlike acos). */
static double angle_between(const double a[3], const double b[3])
{
    double cx = a[1] * b[2] - a[2] * b[1];
    double cy = a[2] * b[0] - a[0] * b[2];
    double cz = a[0] * b[1] - a[1] * b[0];
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), dot);
}

/* Windows on a block: a darker pane in the middle of each 1.2 x 1.5 degree
 * cell, so the reflections of the blocks have texture. */
static void block_colour(const struct block *b, double az_deg, double el_deg, double rgb[3])
{
    double cu = (az_deg - (b->az - b->half_width)) / 1.2;
    double cv = el_deg / 1.5;
    double fu = cu - floor(cu), fv = cv - floor(cv);
    int pane = fu > 0.3 && fu < 0.7 && fv > 0.3 && fv < 0.75 && el_deg < b->top - 0.8;
    double k = pane ? 0.55 : 1.0;
    for (int c = 0; c < 3; c++)
        rgb[c] = b->rgb[c] * k;
}

#define BLOCKS_TOP 15.0 /* the tallest block */

static const struct block *block_at(double az_deg, double el_deg)
{
    if (el_deg > BLOCKS_TOP)
        return NULL;
    for (size_t i = 0; i < sizeof BLOCKS / sizeof BLOCKS[0]; i++) {
        const struct block *b = &BLOCKS[i];
        /* Both azimuths are in [-180, 180]: one wrap is enough. */
        double daz = az_deg - b->az;
        if (daz > 180.0)
            daz -= 360.0;
        else if (daz < -180.0)
            daz += 360.0;
        if (fabs(daz) <= b->half_width && el_deg <= b->top)
            return b;
    }
    return NULL;
}

/* The unit sun direction, normalised once per process (the bakes ask for
 * it millions of times); pthread_once, as the sky may be sampled from
 * several threads. */
static double sun_unit[3];
static pthread_once_t sun_once = PTHREAD_ONCE_INIT;
static void normalize_sun(void)
{
    scn_normalize3(SUN_DIR_RAW, sun_unit);
}

static void sky_above(const double d[3], double rgb[3])
{
    double el = asin(fmin(d[1], 1.0)) / DEG;
    /* The azimuth only places the blocks, none of which reaches above
     * BLOCKS_TOP: higher up its atan2 is not needed. */
    if (el <= BLOCKS_TOP) {
        double az = atan2(d[0], d[2]) / DEG;
        const struct block *b = block_at(az, el);
        if (b) {
            block_colour(b, az, el, rgb);
            return;
        }
    }
    double t = 1.0 - (1.0 - d[1]) * (1.0 - d[1]);
    double sky[3];
    scn_mix3(HAZE, ZENITH, t, sky);

    pthread_once(&sun_once, normalize_sun);
    double a = angle_between(d, sun_unit);
    /* A convex blend of sky and sun colour: nothing can be brighter than
     * the disc itself, which keeps "the sun is the brightest point" true. */
    double disc = 1.0 - scn_smoothstep(SUN_RADIUS - SUN_EDGE, SUN_RADIUS + SUN_EDGE, a);
    double beyond = fmax(a - SUN_RADIUS, 0.0);
    double halo = 0.45 * exp(-beyond / (3.5 * DEG)) + 0.2 * exp(-beyond / (20.0 * DEG));
    double w = disc + (1.0 - disc) * halo;
    scn_mix3(sky, SUN_COLOUR, w, rgb);
}

/* Line weight for a distance from a line's centre (degrees). */
static double line_weight(double dist_deg, double half_width_deg)
{
    return 1.0 - scn_smoothstep(half_width_deg, half_width_deg + 0.25, dist_deg);
}

static void sky_below(const double d[3], double rgb[3])
{
    double down = -d[1];                                /* sine of depression, (0, 1] */
    double horiz = sqrt(d[0] * d[0] + d[2] * d[2]);     /* cosine of depression */
    double depression = atan2(down, horiz);             /* radians, (0, pi/2] */
    double dist = horiz / down;                         /* on a ground plane 1 below */
    double az = atan2(d[0], d[2]) / DEG;

    /* Slow tint, faded out near the nadir where azimuth is meaningless. */
    double log_d = log2(fmax(dist, 0.25));
    double tint = 0.5 + 0.5 * sin(3.0 * az * DEG) * cos(2.5 * log_d) * scn_smoothstep(0.1, 0.5, dist);
    double ground[3];
    scn_mix3(GROUND_GREEN, GROUND_BROWN, tint, ground);

    /* Radial lines every 10 degrees of azimuth, gone near the nadir (where
     * they would crowd into a blob) and near the horizon (aliasing). */
    double daz = fabs(az - 10.0 * round(az / 10.0));
    double lines = line_weight(daz, 0.35) * scn_smoothstep(0.15, 0.3, dist);
    /* Rings at ground distances 2^k, k = -2..5, of constant angular width:
     * test the two rings either side. */
    double l = log2(fmax(dist, 1e-300));
    double ring = 0.0;
    for (int side = 0; side < 2; side++) {
        double k = side ? ceil(l) : floor(l);
        if (k < -2.0 || k > 5.0)
            continue;
        double dk = atan(exp2(-k));
        ring = fmax(ring, line_weight(fabs(depression - dk) / DEG, 0.3));
    }
    lines = fmax(lines, ring) * scn_smoothstep(0.01, 0.05, down);
    scn_mix3(ground, GROUND_LINE, lines, rgb);

    /* Aerial perspective toward the horizon. */
    double haze = exp(-down / 0.06);
    scn_mix3(rgb, GROUND_HAZE, haze, rgb);
}

void scn_sky_radiance(const double dir_world[3], double rgb[3])
{
    double d[3];
    if (!dir_world || scn_normalize3(dir_world, d) != 0) {
        for (int c = 0; c < 3; c++)
            rgb[c] = HAZE[c];
        return;
    }
    if (d[1] >= 0.0)
        sky_above(d, rgb);
    else
        sky_below(d, rgb);
    for (int c = 0; c < 3; c++)
        rgb[c] = isfinite(rgb[c]) ? fmin(fmax(rgb[c], 0.0), 1.0) : HAZE[c];
}

void scn_spheremap_uv(const double dir_map[3], double uv[2])
{
    double n[3];
    if (scn_normalize3(dir_map, n) != 0) {
        uv[0] = uv[1] = 0.5;
        return;
    }
    double x = n[0], y = n[1], z = n[2];
    double r2 = x * x + y * y;
    /* 1 + z cancels catastrophically near the singular z = -1; for a unit
     * vector it equals (x^2 + y^2) / (1 - z), which does not. */
    double zp1 = z >= 0.0 ? 1.0 + z : r2 / (1.0 - z);
    double p = 2.0 * sqrt(r2 + zp1 * zp1);
    double a, b;
    if (p < SPHEREMAP_P_EPS) {
        double len = hypot(x, y);
        if (len > 0.0) {
            a = 0.5 * x / len;
            b = 0.5 * y / len;
        } else {
            a = 0.5;
            b = 0.0;
        }
    } else {
        a = x / p;
        b = y / p;
        /* Rounding may put a rim point a hair outside the disc. */
        double s2 = a * a + b * b;
        if (s2 > 0.25) {
            double k = 0.5 / sqrt(s2);
            a *= k;
            b *= k;
        }
    }
    uv[0] = a + 0.5;
    uv[1] = b + 0.5;
}

void scn_spheremap_direction(double u, double v, double dir_map[3])
{
    if (!isfinite(u) || !isfinite(v)) {
        dir_map[0] = 0.0;
        dir_map[1] = 0.0;
        dir_map[2] = 1.0;
        return;
    }
    double a = 2.0 * u - 1.0, b = 2.0 * v - 1.0;
    double s2 = a * a + b * b;
    if (s2 >= 1.0) {
        /* The whole rim (and everything clamped to it) is the one direction
         * -z: the mirror ball's silhouette reflects what is behind it. */
        dir_map[0] = 0.0;
        dir_map[1] = 0.0;
        dir_map[2] = -1.0;
        return;
    }
    /* The mirror-ball normal at (a, b) is n = (a, b, nz); reflecting the
     * direction toward the viewer e = +z gives r = 2 (n . e) n - e. */
    double nz = sqrt(1.0 - s2);
    dir_map[0] = 2.0 * nz * a;
    dir_map[1] = 2.0 * nz * b;
    dir_map[2] = 2.0 * nz * nz - 1.0;
}

void scn_spheremap_from_world(const double map_to_world[9], const double world[3],
                              double map[3])
{
    /* The inverse of a rotation is its transpose: map_i = column_i . world. */
    double w[3] = {world[0], world[1], world[2]};
    for (int i = 0; i < 3; i++)
        map[i] = map_to_world[3 * i] * w[0] + map_to_world[3 * i + 1] * w[1] +
                 map_to_world[3 * i + 2] * w[2];
}

void scn_spheremap_to_world(const double map_to_world[9], const double map[3],
                            double world[3])
{
    double m[3] = {map[0], map[1], map[2]};
    for (int r = 0; r < 3; r++)
        world[r] = map_to_world[r] * m[0] + map_to_world[3 + r] * m[1] +
                   map_to_world[6 + r] * m[2];
}

int scn_spheremap_frame_from_axes(const double center[3], const double up[3],
                                  double map_to_world[9])
{
    double z[3], y[3], x[3];
    if (scn_normalize3(center, z) != 0 || scn_normalize3(up, y) != 0)
        return -1;
    /* Gram-Schmidt: the part of up orthogonal to the centre. Its length is
     * the sine of the angle between them. */
    double along = y[0] * z[0] + y[1] * z[1] + y[2] * z[2];
    double yo[3] = {y[0] - along * z[0], y[1] - along * z[1], y[2] - along * z[2]};
    if (!(sqrt(yo[0] * yo[0] + yo[1] * yo[1] + yo[2] * yo[2]) >=
          sin(SCN_SPHEREMAP_AXES_MIN_ANGLE)) ||
        scn_normalize3(yo, y) != 0)
        return -1;
    x[0] = y[1] * z[2] - y[2] * z[1];
    x[1] = y[2] * z[0] - y[0] * z[2];
    x[2] = y[0] * z[1] - y[1] * z[0];
    for (int r = 0; r < 3; r++) {
        map_to_world[r] = x[r];
        map_to_world[3 + r] = y[r];
        map_to_world[6 + r] = z[r];
    }
    return 0;
}

void scn_spheremap_frame_zenith(double map_to_world[9])
{
    static const double center[3] = SCN_SPHEREMAP_ZENITH_CENTER;
    static const double up[3] = SCN_SPHEREMAP_ZENITH_UP;
    scn_spheremap_frame_from_axes(center, up, map_to_world);
}

/* Bilinear filtering with texel centres at (i + 0.5) / W, v = 0 at the
 * bottom row, clamp to edge; RGB in the image's own units (8-bit / 255). */
static void sample_bilinear(const struct scn_image *img, double u, double v, double rgb[3])
{
    rgb[0] = rgb[1] = rgb[2] = 0.0;
    if (!img || img->width <= 0 || img->height <= 0)
        return;
    if (img->is_float ? !img->pixelsf : !img->pixels8)
        return;
    int w = img->width, h = img->height;
    u = isfinite(u) ? fmin(fmax(u, 0.0), 1.0) : 0.5;
    v = isfinite(v) ? fmin(fmax(v, 0.0), 1.0) : 0.5;
    double x = u * w - 0.5, y = v * h - 0.5;
    double x0f = floor(x), y0f = floor(y);
    double fx = x - x0f, fy = y - y0f;
    int x0 = (int)x0f, y0 = (int)y0f;
    int xs[2] = {x0 < 0 ? 0 : x0, x0 + 1 > w - 1 ? w - 1 : x0 + 1};
    int ys[2] = {y0 < 0 ? 0 : y0, y0 + 1 > h - 1 ? h - 1 : y0 + 1};
    if (xs[0] > w - 1)
        xs[0] = w - 1;
    if (ys[0] > h - 1)
        ys[0] = h - 1;
    double wx[2] = {1.0 - fx, fx}, wy[2] = {1.0 - fy, fy};
    for (int j = 0; j < 2; j++) {
        /* ys counts rows from the bottom; memory rows are top first. */
        size_t row = (size_t)(h - 1 - ys[j]);
        for (int i = 0; i < 2; i++) {
            size_t at = 4 * (row * (size_t)w + (size_t)xs[i]);
            double k = wx[i] * wy[j];
            for (int c = 0; c < 3; c++) {
                double texel = img->is_float ? (double)img->pixelsf[at + c]
                                             : img->pixels8[at + c] / 255.0;
                rgb[c] += k * texel;
            }
        }
    }
}

void scn_spheremap_sample(const struct scn_image *map, const double dir_map[3], double rgb[3])
{
    double uv[2];
    scn_spheremap_uv(dir_map, uv);
    sample_bilinear(map, uv[0], uv[1], rgb);
}

void scn_cube_face_uv(const double dir[3], int *face, double *s, double *t)
{
    double x = dir[0], y = dir[1], z = dir[2];
    double ax = fabs(x), ay = fabs(y), az = fabs(z);
    if (!isfinite(x) || !isfinite(y) || !isfinite(z) || (ax == 0.0 && ay == 0.0 && az == 0.0)) {
        *face = 0;
        *s = *t = 0.5;
        return;
    }
    double sc, tc, ma;
    int f;
    /* Ties go to x, then y (GL leaves them to the implementation). */
    if (ax >= ay && ax >= az) {
        f = x > 0.0 ? 0 : 1;
        sc = x > 0.0 ? -z : z;
        tc = -y;
        ma = ax;
    } else if (ay >= az) {
        f = y > 0.0 ? 2 : 3;
        sc = x;
        tc = y > 0.0 ? z : -z;
        ma = ay;
    } else {
        f = z > 0.0 ? 4 : 5;
        sc = z > 0.0 ? x : -x;
        tc = -y;
        ma = az;
    }
    *face = f;
    *s = 0.5 * (sc / ma + 1.0);
    *t = 0.5 * (tc / ma + 1.0);
}

void scn_cube_direction(int face, double s, double t, double dir[3])
{
    s = isfinite(s) ? fmin(fmax(s, 0.0), 1.0) : 0.5;
    t = isfinite(t) ? fmin(fmax(t, 0.0), 1.0) : 0.5;
    double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
    double d[3];
    switch (face) {
    case 0: d[0] = 1.0;  d[1] = -tc;  d[2] = -sc;  break;
    case 1: d[0] = -1.0; d[1] = -tc;  d[2] = sc;   break;
    case 2: d[0] = sc;   d[1] = 1.0;  d[2] = tc;   break;
    case 3: d[0] = sc;   d[1] = -1.0; d[2] = -tc;  break;
    case 4: d[0] = sc;   d[1] = -tc;  d[2] = 1.0;  break;
    case 5: d[0] = -sc;  d[1] = -tc;  d[2] = -1.0; break;
    default:
        dir[0] = dir[1] = dir[2] = 0.0;
        return;
    }
    scn_normalize3(d, dir);
}
