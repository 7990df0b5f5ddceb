/* test_model_gltf_check.c -- unit tests for the bounded JSON scanner
 * (core/base/json_scan.c), the GLB container check (core/geom/model_glb.c) and the
 * glTF check before Assimp (core/geom/model_gltf_check.c), on texts and files
 * written here. No model module is needed. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json_scan.h"
#include "model_gltf_check.h"
#include "scratch.h"

static char dir[256];

static int make_dir(void **state)
{
    (void)state;
    return scratch_make_dir(dir, sizeof dir, "test_model_gltf_check");
}

static int remove_dir(void **state)
{
    (void)state;
    return scratch_remove_tree(dir);
}

static const char *in_dir(const char *name)
{
    return scratch_join(dir, name);
}

/* --- the scanner -------------------------------------------------------- */

struct tally {
    int values, deepest;
    char last_key[SCN_JSON_KEY_MAX + 1];
};

static int count(const struct scn_json_value *v, void *user)
{
    struct tally *t = user;
    if (v->token != SCN_JSON_END)
        t->values++;
    if (v->depth > t->deepest)
        t->deepest = v->depth;
    if (v->depth > 0 && v->frames[v->depth - 1].object)
        snprintf(t->last_key, sizeof t->last_key, "%s", v->frames[v->depth - 1].key);
    return 0;
}

static int scan(const char *text, int depth, struct scn_json_fault *fault, struct tally *t)
{
    memset(t, 0, sizeof *t);
    memset(fault, 0, sizeof *fault);
    return scn_json_scan(text, strlen(text), depth, count, t, fault);
}

/* 200 000 nested arrays (the 400 KB extras) are refused at the
 * first bracket past the limit, and the scan itself does not recurse. */
static void test_scan_depth_limit(void **state)
{
    (void)state;
    size_t n = 200000;
    char *text = malloc(2 * n + 1);
    assert_non_null(text);
    memset(text, '[', n);
    memset(text + n, ']', n);
    text[2 * n] = '\0';
    struct scn_json_fault fault;
    struct tally t;
    assert_int_equal(scan(text, 64, &fault, &t), -1);
    assert_int_equal(fault.at, 64);
    assert_non_null(strstr(fault.what, "nested deeper than 64 levels"));
    free(text);
    /* 32 levels pass a limit of 32, not one of 31. */
    char small[65];
    memset(small, '[', 32);
    memset(small + 32, ']', 32);
    small[64] = '\0';
    assert_int_equal(scan(small, 32, &fault, &t), 0);
    assert_int_equal(t.deepest, 31);
    assert_int_equal(scan(small, 31, &fault, &t), -1);
    assert_int_equal(fault.at, 31);
}

static void test_scan_grammar(void **state)
{
    (void)state;
    struct scn_json_fault fault;
    struct tally t;
    assert_int_equal(scan("{\"a\": [1, -2.5e3, true, null, \"x\\n\\u00e9\"]}", 8, &fault, &t), 0);
    assert_int_equal(t.values, 7);
    /* A member name is decoded: an escaped "nodes" is "nodes". */
    assert_int_equal(scan("{\"\\u006eodes\": 1}", 8, &fault, &t), 0);
    assert_string_equal(t.last_key, "nodes");
    /* A NUL ends the text, as for a reader that NUL-terminates it. */
    assert_int_equal(scn_json_scan("{}\0garbage", 10, 8, count, &t, &fault), 0);
    static const struct { const char *text; size_t at; const char *what; } bad[] = {
        {"[1,]", 3, "expected a value"},
        {"{\"a\" 1}", 5, "expected ':'"},
        {"[\"abc", 1, "does not end"},
        {"[\"a\tb\"]", 3, "control character"},
        {"[01]", 2, "expected ',' or ']'"},
        {"[1.]", 1, "digit after '.'"},
        {"{} {}", 3, "more text after"},
        {"[\"\\x\"]", 2, "unknown escape"},
        {"[", 1, "ends before"},
        {"[tru]", 1, "expected a value"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(scan(bad[i].text, 8, &fault, &t), -1);
        if (fault.at != bad[i].at || !strstr(fault.what, bad[i].what))
            fail_msg("'%s': at %zu '%s', expected at %zu '%s'", bad[i].text, fault.at,
                     fault.what, bad[i].at, bad[i].what);
    }
}

static void test_uint_and_position(void **state)
{
    (void)state;
    uint64_t v;
    assert_true(scn_json_uint("12", 0, 2, &v));
    assert_int_equal(v, 12);
    assert_true(scn_json_uint("18446744073709551615", 0, 20, &v));
    assert_false(scn_json_uint("18446744073709551616", 0, 20, &v));
    assert_false(scn_json_uint("1.0", 0, 3, &v));
    assert_false(scn_json_uint("-1", 0, 2, &v));
    assert_false(scn_json_uint("1e2", 0, 3, &v));
    unsigned long line, col;
    scn_json_line_col("ab\ncd\nef", 8, 7, &line, &col);
    assert_int_equal(line, 3);
    assert_int_equal(col, 2);
}

/* --- the glTF check ----------------------------------------------------- */

#define ASSET "\"asset\":{\"version\":\"2.0\"}"

/* check(name, text): scn_gltf_check of text written to name; returns its
 * result, the message in err. */
static struct scn_error err;
static struct scn_gltf_facts facts;

static int check(const char *name, const char *text)
{
    scratch_write_text(in_dir(name), text);
    scn_gltf_facts_free(&facts);
    memset(&err, 0, sizeof err);
    return scn_gltf_check(in_dir(name), &facts, &err);
}

static void expect_refused(const char *name, const char *text, const char *where,
                           const char *what)
{
    if (check(name, text) == 0)
        fail_msg("%s was accepted", name);
    char prefix[600];
    snprintf(prefix, sizeof prefix, "%s%s: ", in_dir(name), where);
    if (strncmp(err.message, prefix, strlen(prefix)) != 0 || !strstr(err.message, what))
        fail_msg("%s: got '%s', expected '%s...%s'", name, err.message, prefix, what);
}

static void test_nodes(void **state)
{
    (void)state;
    assert_int_equal(check("ok.gltf", "{" ASSET ",\"nodes\":[{\"children\":[1]},{}]}"), 0);
    expect_refused("two_parents.gltf",
                   "{" ASSET ",\n\"nodes\":[{\"children\":[2]},{\"children\":[2]},{}]}", ":2:40",
                   "node 2 is a child of node 0 and of node 1");
    expect_refused("self.gltf", "{" ASSET ",\"nodes\":[{\"children\":[0]}]}", ":1:37",
                   "node 0 is its own ancestor");
    expect_refused("root_child.gltf",
                   "{" ASSET ",\"scenes\":[{\"nodes\":[1]}],\"nodes\":[{\"children\":[1]},{}]}",
                   ":1:48", "scenes[0] lists node 1, a child of node 0");
    /* A chain of 257 nodes, its member names escaped (rapidjson decodes
     * them, so must we): refused at node 256. */
    char *text = malloc(300 * 40);
    assert_non_null(text);
    char *p = text + sprintf(text, "{" ASSET ",\"\\u006eodes\":[");
    for (int i = 0; i < 257; i++)
        p += sprintf(p, i < 256 ? "{\"childr\\u0065n\":[%d]}," : "{}]}", i + 1);
    assert_int_equal(check("chain.gltf", text), -1);
    assert_non_null(strstr(err.message, "node 256 is 257 levels deep, more than 256"));
    /* 256 levels are allowed. */
    p = text + sprintf(text, "{" ASSET ",\"nodes\":[");
    for (int i = 0; i < 256; i++)
        p += sprintf(p, i < 255 ? "{\"children\":[%d]}," : "{}]}", i + 1);
    assert_int_equal(check("chain256.gltf", text), 0);
    free(text);
    /* A second "nodes" (rapidjson reads the first) is refused. */
    expect_refused("twice.gltf", "{" ASSET ",\"nodes\":[],\"nodes\":[{\"children\":[0]}]}",
                   ":1:39", "a second 'nodes' in the same object");
}

static void test_version_and_extensions(void **state)
{
    (void)state;
    expect_refused("v1.gltf", "{\"asset\":{\"version\":\"1.0\"}}", ":1:1",
                   "asset.version is '1.0': only glTF 2.0 is read");
    expect_refused("noversion.gltf", "{\"asset\":{}}", ":1:1", "no asset.version");
    expect_refused("min21.gltf", "{\"asset\":{\"version\":\"2.0\",\"minVersion\":\"2.1\"}}",
                   ":1:1", "asset.minVersion is '2.1'");
    expect_refused("meshopt.gltf",
                   "{" ASSET ",\"extensionsRequired\":[\"KHR_materials_unlit\",\n"
                   "\"EXT_meshopt_compression\"]}",
                   ":2:1", "requires the glTF extension 'EXT_meshopt_compression'");
    assert_int_equal(check("unlit.gltf", "{" ASSET ",\"extensionsUsed\":[\"KHR_materials_unlit\"],"
                                         "\"extensionsRequired\":[\"KHR_materials_unlit\"]}"),
                     0);
    expect_refused("array.gltf", "[]", ":1:1", "a glTF file is one JSON object");
}

/* Every node's "skin" member is hidden from Assimp: the patches name the
 * four bytes of the name between its quotes. */
static void test_skin_patches(void **state)
{
    (void)state;
    const char *text = "{" ASSET ",\"nodes\":[{\"mesh\":0,\"skin\":0},{\"skin\":0}],"
                       "\"skins\":[{\"joints\":[0]}]}";
    assert_int_equal(check("skin.gltf", text), 0);
    assert_int_equal(facts.patch_count, 2);
    for (int i = 0; i < 2; i++) {
        assert_int_equal(facts.patches[i].size, 4);
        assert_memory_equal(text + facts.patches[i].at, "skin", 4);
    }
}

static void test_buffers_and_accessors(void **state)
{
    (void)state;
    /* An external buffer counts at its byteLength; one longer than its
     * file is refused. */
    FILE *f = fopen(in_dir("data.bin"), "wb");
    assert_non_null(f);
    static char zeros[4096];
    assert_int_equal(fwrite(zeros, 1, sizeof zeros, f), sizeof zeros);
    fclose(f);
    const char *ok = "{" ASSET ",\"buffers\":[{\"byteLength\":4096,\"uri\":\"data.bin\"}],"
                     "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":96,\"byteLength\":4000}],"
                     "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":333,"
                     "\"type\":\"VEC3\"}]}";
    assert_int_equal(check("ext.gltf", ok), 0);
    assert_true(facts.file_bytes >= strlen(ok) + 4096);
    assert_int_equal(facts.accessor_bytes, 333 * 12);
    expect_refused("extlong.gltf",
                   "{" ASSET ",\"buffers\":[{\"byteLength\":4097,\"uri\":\"data.bin\"}]}",
                   ":1:39", "buffers[0]: byteLength 4097, but its file has 4096 bytes");
    expect_refused("view.gltf",
                   "{" ASSET ",\"buffers\":[{\"byteLength\":4096,\"uri\":\"data.bin\"}],"
                   "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":100,\"byteLength\":4000}]}",
                   ":1:92", "bufferViews[0]: bytes 100 to 4100, past the end of buffers[0]");
    expect_refused("accessor.gltf",
                   "{" ASSET ",\"buffers\":[{\"byteLength\":4096,\"uri\":\"data.bin\"}],"
                   "\"bufferViews\":[{\"buffer\":0,\"byteLength\":4000}],"
                   "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":334,"
                   "\"type\":\"VEC3\"}]}",
                   ":1:137", "accessors[0]: 334 elements of 12 bytes need 4008 bytes");
    expect_refused("count.gltf",
                   "{" ASSET ",\"accessors\":[{\"componentType\":5126,\"count\":4294967295,"
                   "\"type\":\"VEC3\"}]}",
                   ":1:41", "accessors[0]: count 4294967295, more than");
}

/* A GLB of the JSON text (padded with spaces) and an optional BIN chunk;
 * the header's length and the JSON chunk's may be overridden. */
static void write_glb(const char *name, const char *json, uint32_t bin, uint32_t total_override,
                      uint32_t json_override)
{
    uint32_t jn = ((uint32_t)strlen(json) + 3) & ~3u;
    uint32_t total = 12 + 8 + jn + (bin ? 8 + bin : 0);
    unsigned char *b = calloc(total, 1);
    assert_non_null(b);
    uint32_t words[5] = {0x46546C67u, 2, total_override ? total_override : total,
                         json_override ? json_override : jn, 0x4E4F534Au};
    for (int w = 0; w < 5; w++)
        for (int k = 0; k < 4; k++)
            b[4 * w + k] = (unsigned char)(words[w] >> (8 * k));
    memset(b + 20, ' ', jn);
    memcpy(b + 20, json, strlen(json));
    if (bin) {
        uint32_t h[2] = {bin, 0x004E4942u};
        for (int w = 0; w < 2; w++)
            for (int k = 0; k < 4; k++)
                b[20 + jn + 4 * w + k] = (unsigned char)(h[w] >> (8 * k));
    }
    FILE *f = fopen(in_dir(name), "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(b, 1, total, f), total);
    fclose(f);
    free(b);
}

static void glb_expect(const char *name, const char *what)
{
    scn_gltf_facts_free(&facts);
    memset(&err, 0, sizeof err);
    assert_int_equal(scn_gltf_check(in_dir(name), &facts, &err), -1);
    char prefix[600];
    snprintf(prefix, sizeof prefix, "%s: byte ", in_dir(name));
    if (strncmp(err.message, prefix, strlen(prefix)) != 0 || !strstr(err.message, what))
        fail_msg("%s: got '%s', expected '%s...%s'", name, err.message, prefix, what);
}

static void test_glb(void **state)
{
    (void)state;
    const char *json = "{" ASSET ",\"buffers\":[{\"byteLength\":64}]}";
    write_glb("ok.glb", json, 64, 0, 0);
    assert_int_equal(scn_gltf_check(in_dir("ok.glb"), &facts, &err), 0);
    write_glb("short_bin.glb", "{" ASSET ",\"buffers\":[{\"byteLength\":65}]}", 64, 0, 0);
    glb_expect("short_bin.glb", "58: buffers[0]: byteLength 65, but the GLB's BIN chunk has 64");
    write_glb("huge_json.glb", json, 0, 0, 0xfffffff0u);
    glb_expect("huge_json.glb", "12: the JSON chunk says 4294967280 bytes");
    write_glb("long.glb", json, 0, 100000, 0);
    glb_expect("long.glb", "8: the header says the GLB is 100000 bytes, the file has");
    /* JSON nesting is placed by its byte in the file. */
    char deep[256];
    int n = sprintf(deep, "{\"extras\":");
    memset(deep + n, '[', 70);
    memset(deep + n + 70, ']', 70);
    strcpy(deep + n + 140, "}");
    write_glb("deep.glb", deep, 0, 0, 0);
    /* The 64th '[' is the 65th level: byte 20 + 10 + 63. */
    glb_expect("deep.glb", "93: JSON: nested deeper than 64 levels");
    scratch_write_text(in_dir("magic.glb"), "glTX and more bytes than twenty");
    assert_int_equal(scn_gltf_check(in_dir("magic.glb"), &facts, &err), -1);
    assert_non_null(strstr(err.message, "magic.glb:1:1: JSON: expected a value"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scan_depth_limit),
        cmocka_unit_test(test_scan_grammar),
        cmocka_unit_test(test_uint_and_position),
        cmocka_unit_test(test_nodes),
        cmocka_unit_test(test_version_and_extensions),
        cmocka_unit_test(test_skin_patches),
        cmocka_unit_test(test_buffers_and_accessors),
        cmocka_unit_test(test_glb),
    };
    int rc = cmocka_run_group_tests(tests, make_dir, remove_dir);
    scn_gltf_facts_free(&facts);
    return rc;
}
