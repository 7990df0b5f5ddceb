/* uniform_snapshot.c -- a program's uniform values after link, and putting
 * them back (uniform_snapshot.h). One table row per GLSL type says how many
 * components it has, how they are read (float, int or unsigned) and which
 * glUniform* call writes them; a type not in the table makes the program
 * unshareable rather than half restored. */
#include "uniform_snapshot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl.h"

enum component { FLOATS, INTS, UINTS };

/* The setter of a row: vectors by component count, matrices by shape. */
enum setter {
    SET_VEC, /* glUniform{N}{f,i,ui}v */
    SET_MAT2, SET_MAT3, SET_MAT4, SET_MAT2X3, SET_MAT3X2, SET_MAT2X4, SET_MAT4X2,
    SET_MAT3X4, SET_MAT4X3,
};

struct uniform_type {
    GLenum type;
    int components;
    enum component read;
    enum setter set;
};

/* Booleans read and write as ints (GL converts); samplers hold their
 * texture unit, an int. */
static const struct uniform_type types[] = {
    {GL_FLOAT, 1, FLOATS, SET_VEC}, {GL_FLOAT_VEC2, 2, FLOATS, SET_VEC},
    {GL_FLOAT_VEC3, 3, FLOATS, SET_VEC}, {GL_FLOAT_VEC4, 4, FLOATS, SET_VEC},
    {GL_INT, 1, INTS, SET_VEC}, {GL_INT_VEC2, 2, INTS, SET_VEC},
    {GL_INT_VEC3, 3, INTS, SET_VEC}, {GL_INT_VEC4, 4, INTS, SET_VEC},
    {GL_UNSIGNED_INT, 1, UINTS, SET_VEC}, {GL_UNSIGNED_INT_VEC2, 2, UINTS, SET_VEC},
    {GL_UNSIGNED_INT_VEC3, 3, UINTS, SET_VEC}, {GL_UNSIGNED_INT_VEC4, 4, UINTS, SET_VEC},
    {GL_BOOL, 1, INTS, SET_VEC}, {GL_BOOL_VEC2, 2, INTS, SET_VEC},
    {GL_BOOL_VEC3, 3, INTS, SET_VEC}, {GL_BOOL_VEC4, 4, INTS, SET_VEC},
    {GL_FLOAT_MAT2, 4, FLOATS, SET_MAT2}, {GL_FLOAT_MAT3, 9, FLOATS, SET_MAT3},
    {GL_FLOAT_MAT4, 16, FLOATS, SET_MAT4}, {GL_FLOAT_MAT2x3, 6, FLOATS, SET_MAT2X3},
    {GL_FLOAT_MAT3x2, 6, FLOATS, SET_MAT3X2}, {GL_FLOAT_MAT2x4, 8, FLOATS, SET_MAT2X4},
    {GL_FLOAT_MAT4x2, 8, FLOATS, SET_MAT4X2}, {GL_FLOAT_MAT3x4, 12, FLOATS, SET_MAT3X4},
    {GL_FLOAT_MAT4x3, 12, FLOATS, SET_MAT4X3},
    {GL_SAMPLER_1D, 1, INTS, SET_VEC}, {GL_SAMPLER_2D, 1, INTS, SET_VEC},
    {GL_SAMPLER_3D, 1, INTS, SET_VEC}, {GL_SAMPLER_CUBE, 1, INTS, SET_VEC},
    {GL_SAMPLER_1D_SHADOW, 1, INTS, SET_VEC}, {GL_SAMPLER_2D_SHADOW, 1, INTS, SET_VEC},
    {GL_SAMPLER_1D_ARRAY, 1, INTS, SET_VEC}, {GL_SAMPLER_2D_ARRAY, 1, INTS, SET_VEC},
    {GL_SAMPLER_2D_ARRAY_SHADOW, 1, INTS, SET_VEC}, {GL_SAMPLER_CUBE_SHADOW, 1, INTS, SET_VEC},
    {GL_SAMPLER_2D_MULTISAMPLE, 1, INTS, SET_VEC}, {GL_SAMPLER_BUFFER, 1, INTS, SET_VEC},
    {GL_SAMPLER_2D_RECT, 1, INTS, SET_VEC}, {GL_INT_SAMPLER_2D, 1, INTS, SET_VEC},
    {GL_INT_SAMPLER_3D, 1, INTS, SET_VEC}, {GL_INT_SAMPLER_CUBE, 1, INTS, SET_VEC},
    {GL_INT_SAMPLER_2D_ARRAY, 1, INTS, SET_VEC}, {GL_UNSIGNED_INT_SAMPLER_2D, 1, INTS, SET_VEC},
    {GL_UNSIGNED_INT_SAMPLER_3D, 1, INTS, SET_VEC},
    {GL_UNSIGNED_INT_SAMPLER_CUBE, 1, INTS, SET_VEC},
    {GL_UNSIGNED_INT_SAMPLER_2D_ARRAY, 1, INTS, SET_VEC},
};

static const struct uniform_type *type_row(GLenum type)
{
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (types[i].type == type)
            return &types[i];
    return NULL;
}

/* One uniform, or one element of an array, at its location. */
struct value {
    GLint location;
    const struct uniform_type *type;
    union {
        GLfloat f[16];
        GLint i[16];
        GLuint u[16];
    } v;
};

struct scn_uniform_snapshot {
    struct value *values;
    int count;
};

void scn_uniform_snapshot_free(struct scn_uniform_snapshot *snap)
{
    if (!snap)
        return;
    free(snap->values);
    free(snap);
}

static void read_value(GLuint program, struct value *val)
{
    switch (val->type->read) {
    case FLOATS: glGetUniformfv(program, val->location, val->v.f); break;
    case INTS: glGetUniformiv(program, val->location, val->v.i); break;
    case UINTS: glGetUniformuiv(program, val->location, val->v.u); break;
    }
}

int scn_uniform_snapshot_take(unsigned int program, struct scn_uniform_snapshot **out,
                              struct scn_error *err)
{
    GLint blocks = 0, active = 0, max_name = 0;
    /* Block bindings are program state too; no effect uses a block, so
     * a program with one is left unshared rather than snapshotted. */
    glGetProgramiv(program, GL_ACTIVE_UNIFORM_BLOCKS, &blocks);
    if (blocks > 0)
        return 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &active);
    glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &max_name);
    /* Room for the name with an element index in place of "[0]". */
    size_t name_size = (size_t)(max_name > 0 ? max_name : 1) + 16;
    char *name = malloc(name_size), *element = malloc(name_size);
    struct scn_uniform_snapshot *snap = calloc(1, sizeof *snap);
    int capacity = 0, rc = 1;
    if (!name || !element || !snap)
        rc = scn_fail(err, "out of memory taking a program's uniforms");
    for (GLint u = 0; u < active && rc == 1; u++) {
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, (GLuint)u, (GLsizei)name_size, &length, &size, &type, name);
        /* Built-ins (gl_DepthRange) have no location and cannot be set. */
        if (strncmp(name, "gl_", 3) == 0)
            continue;
        const struct uniform_type *row = type_row(type);
        if (!row) {
            rc = 0;
            break;
        }
        /* An array is listed once as "name[0]" with its size; each element
         * has a location of its own. */
        char *bracket = size > 1 ? strrchr(name, '[') : NULL;
        if (bracket)
            *bracket = '\0';
        for (GLint k = 0; k < size && rc == 1; k++) {
            if (bracket)
                snprintf(element, name_size, "%s[%d]", name, (int)k);
            else
                snprintf(element, name_size, "%s", name);
            GLint location = glGetUniformLocation(program, element);
            if (location < 0)
                continue;
            if (snap->count == capacity) {
                int grown_capacity = capacity ? 2 * capacity : 32;
                struct value *grown =
                    realloc(snap->values, (size_t)grown_capacity * sizeof *grown);
                if (!grown) {
                    rc = scn_fail(err, "out of memory taking a program's uniforms");
                    break;
                }
                snap->values = grown;
                capacity = grown_capacity;
            }
            struct value *val = &snap->values[snap->count++];
            memset(val, 0, sizeof *val);
            val->location = location;
            val->type = row;
            read_value(program, val);
        }
    }
    free(name);
    free(element);
    if (rc == 1)
        *out = snap;
    else
        scn_uniform_snapshot_free(snap);
    return rc;
}

static void write_floats(const struct value *val)
{
    const GLfloat *f = val->v.f;
    GLint l = val->location;
    switch (val->type->set) {
    case SET_VEC:
        switch (val->type->components) {
        case 1: glUniform1fv(l, 1, f); break;
        case 2: glUniform2fv(l, 1, f); break;
        case 3: glUniform3fv(l, 1, f); break;
        default: glUniform4fv(l, 1, f); break;
        }
        break;
    /* glGetUniformfv returns a matrix column-major, as these take it. */
    case SET_MAT2: glUniformMatrix2fv(l, 1, GL_FALSE, f); break;
    case SET_MAT3: glUniformMatrix3fv(l, 1, GL_FALSE, f); break;
    case SET_MAT4: glUniformMatrix4fv(l, 1, GL_FALSE, f); break;
    case SET_MAT2X3: glUniformMatrix2x3fv(l, 1, GL_FALSE, f); break;
    case SET_MAT3X2: glUniformMatrix3x2fv(l, 1, GL_FALSE, f); break;
    case SET_MAT2X4: glUniformMatrix2x4fv(l, 1, GL_FALSE, f); break;
    case SET_MAT4X2: glUniformMatrix4x2fv(l, 1, GL_FALSE, f); break;
    case SET_MAT3X4: glUniformMatrix3x4fv(l, 1, GL_FALSE, f); break;
    case SET_MAT4X3: glUniformMatrix4x3fv(l, 1, GL_FALSE, f); break;
    }
}

static void write_ints(const struct value *val)
{
    const GLint *v = val->v.i;
    GLint l = val->location;
    switch (val->type->components) {
    case 1: glUniform1iv(l, 1, v); break;
    case 2: glUniform2iv(l, 1, v); break;
    case 3: glUniform3iv(l, 1, v); break;
    default: glUniform4iv(l, 1, v); break;
    }
}

static void write_uints(const struct value *val)
{
    const GLuint *v = val->v.u;
    GLint l = val->location;
    switch (val->type->components) {
    case 1: glUniform1uiv(l, 1, v); break;
    case 2: glUniform2uiv(l, 1, v); break;
    case 3: glUniform3uiv(l, 1, v); break;
    default: glUniform4uiv(l, 1, v); break;
    }
}

static void write_value(const struct value *val)
{
    switch (val->type->read) {
    case FLOATS: write_floats(val); break;
    case INTS: write_ints(val); break;
    case UINTS: write_uints(val); break;
    }
}

void scn_uniform_snapshot_restore(unsigned int program, const struct scn_uniform_snapshot *snap)
{
    glUseProgram(program);
    for (int i = 0; i < snap->count; i++)
        write_value(&snap->values[i]);
    glUseProgram(0);
}
