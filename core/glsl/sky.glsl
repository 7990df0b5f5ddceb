// sky.glsl -- the analytic sky evaluated in the shader: the GLSL twin of
// scn_sky_radiance in core/image/envmap.c (same constants, same formulas, float
// instead of double), for environments of kind analytic (effect.h
// FX_ENV_ANALYTIC; quality "environment": "analytic"). An effect samples the
// sky with no texture at all, so there is no filtering and no sphere-map
// singularity: the reference every baked map is measured against.
//
// Space: the direction is in WORLD space (y up), which is what an
// environment's `X_from_eye` gives for the analytic kind. Angles below are
// in degrees where the names say so: azimuth 0 toward +z and 90 toward +x,
// elevation 0 at the horizon.
//
// Keep in step with core/image/envmap.c: tests/unit/test_fresnel_mirror.c renders
// through this file and compares every pixel with the C function.
#ifndef SCN_SKY_GLSL
#define SCN_SKY_GLSL

#define SCN_SKY_PI 3.14159265358979323846
#define SCN_SKY_DEG (SCN_SKY_PI / 180.0)

const vec3 SCN_SKY_HAZE = vec3(0.75, 0.80, 0.85);
const vec3 SCN_SKY_ZENITH = vec3(0.15, 0.35, 0.75);
const vec3 SCN_SKY_SUN_COLOUR = vec3(1.0, 0.95, 0.80);
// Ground: a dark green and a brown mixed slowly by azimuth and distance,
// lines a pale straw, the far ground fading into a dimmer haze.
const vec3 SCN_SKY_GROUND_GREEN = vec3(0.16, 0.24, 0.09);
const vec3 SCN_SKY_GROUND_BROWN = vec3(0.30, 0.22, 0.12);
const vec3 SCN_SKY_GROUND_LINE = vec3(0.65, 0.62, 0.50);
const vec3 SCN_SKY_GROUND_HAZE = vec3(0.60, 0.64, 0.66);
// The sun (envmap.h SCN_SKY_SUN_DIR, not unit length) and its disc: radius
// 3 degrees, edge softened over +-0.1 degree.
const vec3 SCN_SKY_SUN_DIR = vec3(0.2, 0.35, 1.0);
const float SCN_SKY_SUN_RADIUS = 3.0 * SCN_SKY_DEG;
const float SCN_SKY_SUN_EDGE = 0.1 * SCN_SKY_DEG;

// The distant blocks: (azimuth centre, half-width, top elevation) in
// degrees and their colours, front to back (the first that covers a
// direction wins), as BLOCKS[] in core/image/envmap.c.
#define SCN_SKY_BLOCK_COUNT 10
#define SCN_SKY_BLOCKS_TOP 15.0
const vec3 SCN_SKY_BLOCK_SHAPE[SCN_SKY_BLOCK_COUNT] = vec3[SCN_SKY_BLOCK_COUNT](
    vec3(12.0, 1.8, 15.0), vec3(4.0, 3.5, 8.0), vec3(22.0, 4.0, 6.0),
    vec3(-12.0, 5.0, 10.0), vec3(-38.0, 3.0, 13.0), vec3(58.0, 6.0, 5.0),
    vec3(120.0, 4.0, 9.0), vec3(180.0, 8.0, 5.0), vec3(-110.0, 5.0, 7.0),
    vec3(-160.0, 2.5, 14.0));
const vec3 SCN_SKY_BLOCK_RGB[SCN_SKY_BLOCK_COUNT] = vec3[SCN_SKY_BLOCK_COUNT](
    vec3(0.55, 0.28, 0.20), vec3(0.42, 0.42, 0.45), vec3(0.60, 0.58, 0.55),
    vec3(0.45, 0.22, 0.17), vec3(0.35, 0.38, 0.45), vec3(0.50, 0.45, 0.40),
    vec3(0.44, 0.44, 0.46), vec3(0.52, 0.26, 0.19), vec3(0.62, 0.60, 0.56),
    vec3(0.30, 0.30, 0.33));

// Angle between unit vectors, accurate near 0 (acos is not):
// atan2(|a x b|, a . b).
float scn_sky_angle_between(vec3 a, vec3 b)
{
    return atan(length(cross(a, b)), dot(a, b));
}

// Which block covers (azimuth, elevation) in degrees, or -1.
int scn_sky_block_at(float az_deg, float el_deg)
{
    if (el_deg > SCN_SKY_BLOCKS_TOP)
        return -1;
    for (int i = 0; i < SCN_SKY_BLOCK_COUNT; i++) {
        vec3 b = SCN_SKY_BLOCK_SHAPE[i];
        // Both azimuths are in [-180, 180]: one wrap is enough.
        float daz = az_deg - b.x;
        if (daz > 180.0)
            daz -= 360.0;
        else if (daz < -180.0)
            daz += 360.0;
        if (abs(daz) <= b.y && el_deg <= b.z)
            return i;
    }
    return -1;
}

// A block's colour with its windows: a darker pane (x 0.55) in the middle
// of each 1.2 x 1.5 degree cell, none in the top 0.8 degree.
vec3 scn_sky_block_colour(int i, float az_deg, float el_deg)
{
    vec3 b = SCN_SKY_BLOCK_SHAPE[i];
    float cu = (az_deg - (b.x - b.y)) / 1.2;   // window cells from the block's left edge
    float cv = el_deg / 1.5;                   // and from the horizon
    float fu = cu - floor(cu), fv = cv - floor(cv);
    bool pane = fu > 0.3 && fu < 0.7 && fv > 0.3 && fv < 0.75 && el_deg < b.z - 0.8;
    return SCN_SKY_BLOCK_RGB[i] * (pane ? 0.55 : 1.0);
}

// Above the horizon (d unit, d.y >= 0): a block, else the haze-to-zenith
// gradient t = 1 - (1 - y)^2 blended toward the sun's colour by its disc
// and a two-scale exponential halo (a convex blend: nothing is brighter
// than the disc).
vec3 scn_sky_above(vec3 d)
{
    float az = atan(d.x, d.z) / SCN_SKY_DEG;           // GLSL atan(y, x) is atan2
    float el = asin(min(d.y, 1.0)) / SCN_SKY_DEG;
    int b = scn_sky_block_at(az, el);
    if (b >= 0)
        return scn_sky_block_colour(b, az, el);
    float t = 1.0 - (1.0 - d.y) * (1.0 - d.y);
    vec3 sky = mix(SCN_SKY_HAZE, SCN_SKY_ZENITH, t);
    float a = scn_sky_angle_between(d, normalize(SCN_SKY_SUN_DIR));   // from the sun's centre
    float disc = 1.0 - smoothstep(SCN_SKY_SUN_RADIUS - SCN_SKY_SUN_EDGE,
                                  SCN_SKY_SUN_RADIUS + SCN_SKY_SUN_EDGE, a);
    float beyond = max(a - SCN_SKY_SUN_RADIUS, 0.0);
    float halo = 0.45 * exp(-beyond / (3.5 * SCN_SKY_DEG)) +
                 0.2 * exp(-beyond / (20.0 * SCN_SKY_DEG));
    float w = disc + (1.0 - disc) * halo;
    return mix(sky, SCN_SKY_SUN_COLOUR, w);
}

// A line's weight at a distance from its centre (degrees): 1 within the
// half-width, fading to 0 over the next quarter degree.
float scn_sky_line_weight(float dist_deg, float half_width_deg)
{
    return 1.0 - smoothstep(half_width_deg, half_width_deg + 0.25, dist_deg);
}

// Below the horizon (d unit, d.y < 0): a ground plane one unit down with
// radial lines every 10 degrees of azimuth and rings at distances 2^k,
// k = -2..5, fading into haze toward the horizon.
vec3 scn_sky_below(vec3 d)
{
    float down = -d.y;                                   // sine of the depression, (0, 1]
    float horiz = sqrt(d.x * d.x + d.z * d.z);           // its cosine
    float depression = atan(down, horiz);                // radians, (0, pi/2]
    float dist = horiz / down;                           // along the ground plane
    float az = atan(d.x, d.z) / SCN_SKY_DEG;

    // Slow tint, faded out near the nadir where azimuth means nothing.
    float log_d = log2(max(dist, 0.25));
    float tint = 0.5 + 0.5 * sin(3.0 * az * SCN_SKY_DEG) * cos(2.5 * log_d) *
                 smoothstep(0.1, 0.5, dist);
    vec3 ground = mix(SCN_SKY_GROUND_GREEN, SCN_SKY_GROUND_BROWN, tint);

    // Radial lines every 10 degrees, gone near the nadir and the horizon.
    // floor(x + 0.5) for C's round(): they differ only at exact halves,
    // where both neighbours are 5 degrees away.
    float daz = abs(az - 10.0 * floor(az / 10.0 + 0.5));
    float lines = scn_sky_line_weight(daz, 0.35) * smoothstep(0.15, 0.3, dist);
    // Rings of constant angular width at ground distances 2^k: test the
    // ring on either side of this distance. (1e-30, not C's 1e-300: the
    // smallest float; log2 of it is -100, outside k's range either way.)
    float l = log2(max(dist, 1e-30));
    float ring = 0.0;
    for (int side = 0; side < 2; side++) {
        float k = side == 1 ? ceil(l) : floor(l);
        if (k < -2.0 || k > 5.0)
            continue;
        float dk = atan(exp2(-k));                       // the ring's depression, radians
        ring = max(ring, scn_sky_line_weight(abs(depression - dk) / SCN_SKY_DEG, 0.3));
    }
    lines = max(lines, ring) * smoothstep(0.01, 0.05, down);
    vec3 rgb = mix(ground, SCN_SKY_GROUND_LINE, lines);

    // Aerial perspective toward the horizon.
    float haze = exp(-down / 0.06);
    return mix(rgb, SCN_SKY_GROUND_HAZE, haze);
}

// The sky's linear RGB in world direction dir_world (any length): in
// [0, 1], never NaN; a zero or non-finite direction gives the horizon haze.
vec3 scn_sky_radiance(vec3 dir_world)
{
    if (any(isnan(dir_world)) || any(isinf(dir_world)))
        return SCN_SKY_HAZE;
    // Scale by the largest component first (as scn_normalize3), so tiny or
    // huge vectors normalise without underflow or overflow.
    float m = max(abs(dir_world.x), max(abs(dir_world.y), abs(dir_world.z)));
    if (!(m > 0.0))
        return SCN_SKY_HAZE;
    vec3 s = dir_world / m;
    vec3 d = s * inversesqrt(dot(s, s));                 // unit, world space
    vec3 rgb = d.y >= 0.0 ? scn_sky_above(d) : scn_sky_below(d);
    // A NaN channel (it should not happen) becomes the haze, like the C:
    // mix() with a bvec selects per component (GLSL 1.30), no arithmetic
    // that a NaN could leak through.
    return mix(SCN_SKY_HAZE, clamp(rgb, 0.0, 1.0), not(isnan(rgb)));
}

#endif // SCN_SKY_GLSL
