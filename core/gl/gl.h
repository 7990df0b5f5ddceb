/* gl.h -- the GL 3.3 core function table, loaded from the active backend's
 * get-proc function (no GL library is linked; see backend.h).
 *
 * Code in the core calls glFoo(...) as usual: each name is a macro for a
 * pointer in scn_gl, filled by scn_gl_load(). The list below is the only
 * place a GL entry point is named.
 */
#ifndef SCN_GL_H
#define SCN_GL_H

#include <GL/glcorearb.h>
#include <stdbool.h>

#include "error.h"

/* X(return type, name, parameter list) for every entry point the core uses. */
#define SCN_GL_FUNCTIONS(X)                                                          \
    X(const GLubyte *, GetString, (GLenum name))                                     \
    X(const GLubyte *, GetStringi, (GLenum name, GLuint index))                      \
    X(void, GetIntegerv, (GLenum pname, GLint *data))                                \
    X(void, GetFloatv, (GLenum pname, GLfloat *data))                                \
    X(GLenum, GetError, (void))                                                      \
    X(void, Enable, (GLenum cap))                                                    \
    X(void, CullFace, (GLenum mode))                                                 \
    X(void, FrontFace, (GLenum mode))                                                \
    X(void, Disable, (GLenum cap))                                                   \
    X(void, Viewport, (GLint x, GLint y, GLsizei w, GLsizei h))                      \
    X(void, Clear, (GLbitfield mask))                                                \
    X(void, ClearColor, (GLfloat r, GLfloat g, GLfloat b, GLfloat a))                \
    X(void, ClearDepth, (GLdouble d))                                                \
    X(void, ClearStencil, (GLint s))                                                 \
    X(void, DepthFunc, (GLenum func))                                                \
    X(void, DepthMask, (GLboolean flag))                                             \
    X(void, BlendFuncSeparate, (GLenum sc, GLenum dc, GLenum sa, GLenum da))         \
    X(void, DepthRange, (GLdouble n, GLdouble f))                                    \
    X(void, ColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a))         \
    X(void, Finish, (void))                                                          \
    X(void, Flush, (void))                                                           \
    X(void, PixelStorei, (GLenum pname, GLint param))                                \
    X(void, ReadPixels, (GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,      \
                         GLenum type, void *pixels))                                 \
    X(void, ReadBuffer, (GLenum src))                                                \
    X(void, DrawBuffers, (GLsizei n, const GLenum *bufs))                            \
    X(void, GenTextures, (GLsizei n, GLuint *textures))                              \
    X(void, DeleteTextures, (GLsizei n, const GLuint *textures))                     \
    X(void, BindTexture, (GLenum target, GLuint texture))                            \
    X(void, ActiveTexture, (GLenum texture))                                         \
    X(void, TexImage2D, (GLenum target, GLint level, GLint internalformat,           \
                         GLsizei w, GLsizei h, GLint border, GLenum format,          \
                         GLenum type, const void *pixels))                           \
    X(void, TexParameteri, (GLenum target, GLenum pname, GLint param))               \
    X(void, TexParameterf, (GLenum target, GLenum pname, GLfloat param))             \
    X(void, GenerateMipmap, (GLenum target))                                         \
    X(void, GenSamplers, (GLsizei n, GLuint *samplers))                              \
    X(void, DeleteSamplers, (GLsizei n, const GLuint *samplers))                     \
    X(void, BindSampler, (GLuint unit, GLuint sampler))                              \
    X(void, SamplerParameteri, (GLuint sampler, GLenum pname, GLint param))          \
    X(void, SamplerParameterf, (GLuint sampler, GLenum pname, GLfloat param))        \
    X(void, GenFramebuffers, (GLsizei n, GLuint *ids))                               \
    X(void, DeleteFramebuffers, (GLsizei n, const GLuint *ids))                      \
    X(void, BindFramebuffer, (GLenum target, GLuint id))                             \
    X(void, FramebufferTexture2D, (GLenum target, GLenum attachment, GLenum textarget,\
                                   GLuint texture, GLint level))                     \
    X(void, FramebufferRenderbuffer, (GLenum target, GLenum attachment,              \
                                      GLenum rbtarget, GLuint rb))                   \
    X(GLenum, CheckFramebufferStatus, (GLenum target))                               \
    X(void, GenRenderbuffers, (GLsizei n, GLuint *ids))                              \
    X(void, DeleteRenderbuffers, (GLsizei n, const GLuint *ids))                     \
    X(void, BindRenderbuffer, (GLenum target, GLuint id))                            \
    X(void, RenderbufferStorage, (GLenum target, GLenum format, GLsizei w, GLsizei h))\
    X(void, RenderbufferStorageMultisample, (GLenum target, GLsizei samples,         \
                                             GLenum format, GLsizei w, GLsizei h))   \
    X(void, BlitFramebuffer, (GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, \
                              GLint dy0, GLint dx1, GLint dy1, GLbitfield mask,      \
                              GLenum filter))                                        \
    X(void, GenBuffers, (GLsizei n, GLuint *ids))                                    \
    X(void, DeleteBuffers, (GLsizei n, const GLuint *ids))                           \
    X(void, BindBuffer, (GLenum target, GLuint id))                                  \
    X(void, BufferData, (GLenum target, GLsizeiptr size, const void *data,          \
                         GLenum usage))                                              \
    X(void, BufferSubData, (GLenum target, GLintptr offset, GLsizeiptr size,         \
                            const void *data))                                       \
    X(void *, MapBufferRange, (GLenum target, GLintptr offset, GLsizeiptr length,    \
                               GLbitfield access))                                   \
    X(GLboolean, UnmapBuffer, (GLenum target))                                       \
    X(void, GenVertexArrays, (GLsizei n, GLuint *ids))                               \
    X(void, DeleteVertexArrays, (GLsizei n, const GLuint *ids))                      \
    X(void, BindVertexArray, (GLuint id))                                            \
    X(void, EnableVertexAttribArray, (GLuint index))                                 \
    X(void, DisableVertexAttribArray, (GLuint index))                                \
    X(void, VertexAttribPointer, (GLuint index, GLint size, GLenum type,             \
                                  GLboolean normalized, GLsizei stride,              \
                                  const void *pointer))                              \
    X(void, VertexAttrib4f, (GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w))\
    X(void, DrawElements, (GLenum mode, GLsizei count, GLenum type,                  \
                           const void *indices))                                     \
    X(void, DrawArrays, (GLenum mode, GLint first, GLsizei count))                   \
    X(GLuint, CreateShader, (GLenum type))                                           \
    X(void, ShaderSource, (GLuint shader, GLsizei count, const GLchar *const *string,\
                           const GLint *length))                                     \
    X(void, CompileShader, (GLuint shader))                                          \
    X(void, GetShaderiv, (GLuint shader, GLenum pname, GLint *params))               \
    X(void, GetShaderInfoLog, (GLuint shader, GLsizei size, GLsizei *length,         \
                               GLchar *log))                                         \
    X(void, DeleteShader, (GLuint shader))                                           \
    X(GLuint, CreateProgram, (void))                                                 \
    X(void, AttachShader, (GLuint program, GLuint shader))                           \
    X(void, BindAttribLocation, (GLuint program, GLuint index, const GLchar *name))  \
    X(void, LinkProgram, (GLuint program))                                           \
    X(void, GetProgramiv, (GLuint program, GLenum pname, GLint *params))             \
    X(void, GetProgramInfoLog, (GLuint program, GLsizei size, GLsizei *length,       \
                                GLchar *log))                                        \
    X(void, DeleteProgram, (GLuint program))                                         \
    X(void, UseProgram, (GLuint program))                                            \
    X(GLint, GetUniformLocation, (GLuint program, const GLchar *name))               \
    X(void, GetActiveUniform, (GLuint program, GLuint index, GLsizei size,           \
                               GLsizei *length, GLint *count, GLenum *type,          \
                               GLchar *name))                                        \
    X(void, Uniform1i, (GLint loc, GLint v))                                         \
    X(void, Uniform1f, (GLint loc, GLfloat v))                                       \
    X(void, Uniform2f, (GLint loc, GLfloat x, GLfloat y))                            \
    X(void, Uniform3f, (GLint loc, GLfloat x, GLfloat y, GLfloat z))                 \
    X(void, Uniform4f, (GLint loc, GLfloat x, GLfloat y, GLfloat z, GLfloat w))      \
    X(void, Uniform4fv, (GLint loc, GLsizei n, const GLfloat *v))                    \
    X(void, UniformMatrix3fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m)) \
    X(void, UniformMatrix4fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m)) \
    X(void, GetUniformfv, (GLuint program, GLint loc, GLfloat *v))                   \
    X(void, GetUniformiv, (GLuint program, GLint loc, GLint *v))                     \
    X(void, GetUniformuiv, (GLuint program, GLint loc, GLuint *v))                   \
    X(void, Uniform1fv, (GLint loc, GLsizei n, const GLfloat *v))                    \
    X(void, Uniform2fv, (GLint loc, GLsizei n, const GLfloat *v))                    \
    X(void, Uniform3fv, (GLint loc, GLsizei n, const GLfloat *v))                    \
    X(void, Uniform1iv, (GLint loc, GLsizei n, const GLint *v))                      \
    X(void, Uniform2iv, (GLint loc, GLsizei n, const GLint *v))                      \
    X(void, Uniform3iv, (GLint loc, GLsizei n, const GLint *v))                      \
    X(void, Uniform4iv, (GLint loc, GLsizei n, const GLint *v))                      \
    X(void, Uniform1uiv, (GLint loc, GLsizei n, const GLuint *v))                    \
    X(void, Uniform2uiv, (GLint loc, GLsizei n, const GLuint *v))                    \
    X(void, Uniform3uiv, (GLint loc, GLsizei n, const GLuint *v))                    \
    X(void, Uniform4uiv, (GLint loc, GLsizei n, const GLuint *v))                    \
    X(void, UniformMatrix2fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m)) \
    X(void, UniformMatrix2x3fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m))\
    X(void, UniformMatrix3x2fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m))\
    X(void, UniformMatrix2x4fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m))\
    X(void, UniformMatrix4x2fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m))\
    X(void, UniformMatrix3x4fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m))\
    X(void, UniformMatrix4x3fv, (GLint loc, GLsizei n, GLboolean t, const GLfloat *m))\
    X(void, GenQueries, (GLsizei n, GLuint *ids))                                    \
    X(void, DeleteQueries, (GLsizei n, const GLuint *ids))                           \
    X(void, QueryCounter, (GLuint id, GLenum target))                                \
    X(void, BeginQuery, (GLenum target, GLuint id))                                  \
    X(void, EndQuery, (GLenum target))                                               \
    X(void, GetQueryObjectiv, (GLuint id, GLenum pname, GLint *params))              \
    X(void, GetQueryObjectui64v, (GLuint id, GLenum pname, GLuint64 *params))        \
    X(GLsync, FenceSync, (GLenum condition, GLbitfield flags))                       \
    X(GLenum, ClientWaitSync, (GLsync sync, GLbitfield flags, GLuint64 timeout))     \
    X(void, DeleteSync, (GLsync sync))

#define SCN_GL_MEMBER(ret, name, params) ret(APIENTRY *name) params;
struct scn_gl_table {
    SCN_GL_FUNCTIONS(SCN_GL_MEMBER)
};
#undef SCN_GL_MEMBER

extern struct scn_gl_table scn_gl;

/* Fill scn_gl through get_proc(ctx, "glName"); fails naming the first entry
 * point the context does not provide. */
int scn_gl_load(void *(*get_proc)(void *ctx, const char *name), void *ctx,
                struct scn_error *err);

/* The GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256
 * bits) / 4.5 (Core Profile) Mesa 22.3.6", for -v, bench and goldens. */
const char *scn_gl_renderer(void);

/* Whether the driver's anisotropic texture filter samples correctly. False
 * for llvmpipe, whose anisotropic path misreads magnified high-contrast
 * textures (docs/tradeoffs.md, "Anisotropic filtering on llvmpipe"). */
bool scn_gl_anisotropic_is_sound(void);

/* Fail if glGetError() reports anything (with `what` in the message). */
int scn_gl_check(const char *what, struct scn_error *err);

/* Call sites use the usual names. */
#define glGetString scn_gl.GetString
#define glGetStringi scn_gl.GetStringi
#define glGetIntegerv scn_gl.GetIntegerv
#define glGetFloatv scn_gl.GetFloatv
#define glGetError scn_gl.GetError
#define glEnable scn_gl.Enable
#define glCullFace scn_gl.CullFace
#define glFrontFace scn_gl.FrontFace
#define glDisable scn_gl.Disable
#define glViewport scn_gl.Viewport
#define glClear scn_gl.Clear
#define glClearColor scn_gl.ClearColor
#define glClearDepth scn_gl.ClearDepth
#define glClearStencil scn_gl.ClearStencil
#define glDepthFunc scn_gl.DepthFunc
#define glDepthMask scn_gl.DepthMask
#define glBlendFuncSeparate scn_gl.BlendFuncSeparate
#define glDepthRange scn_gl.DepthRange
#define glColorMask scn_gl.ColorMask
#define glFinish scn_gl.Finish
#define glFlush scn_gl.Flush
#define glPixelStorei scn_gl.PixelStorei
#define glReadPixels scn_gl.ReadPixels
#define glReadBuffer scn_gl.ReadBuffer
#define glDrawBuffers scn_gl.DrawBuffers
#define glGenTextures scn_gl.GenTextures
#define glDeleteTextures scn_gl.DeleteTextures
#define glBindTexture scn_gl.BindTexture
#define glActiveTexture scn_gl.ActiveTexture
#define glTexImage2D scn_gl.TexImage2D
#define glTexParameteri scn_gl.TexParameteri
#define glTexParameterf scn_gl.TexParameterf
#define glGenerateMipmap scn_gl.GenerateMipmap
#define glGenSamplers scn_gl.GenSamplers
#define glDeleteSamplers scn_gl.DeleteSamplers
#define glBindSampler scn_gl.BindSampler
#define glSamplerParameteri scn_gl.SamplerParameteri
#define glSamplerParameterf scn_gl.SamplerParameterf
#define glGenFramebuffers scn_gl.GenFramebuffers
#define glDeleteFramebuffers scn_gl.DeleteFramebuffers
#define glBindFramebuffer scn_gl.BindFramebuffer
#define glFramebufferTexture2D scn_gl.FramebufferTexture2D
#define glFramebufferRenderbuffer scn_gl.FramebufferRenderbuffer
#define glCheckFramebufferStatus scn_gl.CheckFramebufferStatus
#define glGenRenderbuffers scn_gl.GenRenderbuffers
#define glDeleteRenderbuffers scn_gl.DeleteRenderbuffers
#define glBindRenderbuffer scn_gl.BindRenderbuffer
#define glRenderbufferStorage scn_gl.RenderbufferStorage
#define glRenderbufferStorageMultisample scn_gl.RenderbufferStorageMultisample
#define glBlitFramebuffer scn_gl.BlitFramebuffer
#define glGenBuffers scn_gl.GenBuffers
#define glDeleteBuffers scn_gl.DeleteBuffers
#define glBindBuffer scn_gl.BindBuffer
#define glBufferData scn_gl.BufferData
#define glBufferSubData scn_gl.BufferSubData
#define glMapBufferRange scn_gl.MapBufferRange
#define glUnmapBuffer scn_gl.UnmapBuffer
#define glGenVertexArrays scn_gl.GenVertexArrays
#define glDeleteVertexArrays scn_gl.DeleteVertexArrays
#define glBindVertexArray scn_gl.BindVertexArray
#define glEnableVertexAttribArray scn_gl.EnableVertexAttribArray
#define glDisableVertexAttribArray scn_gl.DisableVertexAttribArray
#define glVertexAttribPointer scn_gl.VertexAttribPointer
#define glVertexAttrib4f scn_gl.VertexAttrib4f
#define glDrawElements scn_gl.DrawElements
#define glDrawArrays scn_gl.DrawArrays
#define glCreateShader scn_gl.CreateShader
#define glShaderSource scn_gl.ShaderSource
#define glCompileShader scn_gl.CompileShader
#define glGetShaderiv scn_gl.GetShaderiv
#define glGetShaderInfoLog scn_gl.GetShaderInfoLog
#define glDeleteShader scn_gl.DeleteShader
#define glCreateProgram scn_gl.CreateProgram
#define glAttachShader scn_gl.AttachShader
#define glBindAttribLocation scn_gl.BindAttribLocation
#define glLinkProgram scn_gl.LinkProgram
#define glGetProgramiv scn_gl.GetProgramiv
#define glGetProgramInfoLog scn_gl.GetProgramInfoLog
#define glDeleteProgram scn_gl.DeleteProgram
#define glUseProgram scn_gl.UseProgram
#define glGetUniformLocation scn_gl.GetUniformLocation
#define glGetActiveUniform scn_gl.GetActiveUniform
#define glUniform1i scn_gl.Uniform1i
#define glUniform1f scn_gl.Uniform1f
#define glUniform2f scn_gl.Uniform2f
#define glUniform3f scn_gl.Uniform3f
#define glUniform4f scn_gl.Uniform4f
#define glUniform4fv scn_gl.Uniform4fv
#define glUniformMatrix3fv scn_gl.UniformMatrix3fv
#define glUniformMatrix4fv scn_gl.UniformMatrix4fv
#define glGetUniformfv scn_gl.GetUniformfv
#define glGetUniformiv scn_gl.GetUniformiv
#define glGetUniformuiv scn_gl.GetUniformuiv
#define glUniform1fv scn_gl.Uniform1fv
#define glUniform2fv scn_gl.Uniform2fv
#define glUniform3fv scn_gl.Uniform3fv
#define glUniform1iv scn_gl.Uniform1iv
#define glUniform2iv scn_gl.Uniform2iv
#define glUniform3iv scn_gl.Uniform3iv
#define glUniform4iv scn_gl.Uniform4iv
#define glUniform1uiv scn_gl.Uniform1uiv
#define glUniform2uiv scn_gl.Uniform2uiv
#define glUniform3uiv scn_gl.Uniform3uiv
#define glUniform4uiv scn_gl.Uniform4uiv
#define glUniformMatrix2fv scn_gl.UniformMatrix2fv
#define glUniformMatrix2x3fv scn_gl.UniformMatrix2x3fv
#define glUniformMatrix3x2fv scn_gl.UniformMatrix3x2fv
#define glUniformMatrix2x4fv scn_gl.UniformMatrix2x4fv
#define glUniformMatrix4x2fv scn_gl.UniformMatrix4x2fv
#define glUniformMatrix3x4fv scn_gl.UniformMatrix3x4fv
#define glUniformMatrix4x3fv scn_gl.UniformMatrix4x3fv
#define glGenQueries scn_gl.GenQueries
#define glDeleteQueries scn_gl.DeleteQueries
#define glQueryCounter scn_gl.QueryCounter
#define glBeginQuery scn_gl.BeginQuery
#define glEndQuery scn_gl.EndQuery
#define glGetQueryObjectiv scn_gl.GetQueryObjectiv
#define glGetQueryObjectui64v scn_gl.GetQueryObjectui64v
#define glFenceSync scn_gl.FenceSync
#define glClientWaitSync scn_gl.ClientWaitSync
#define glDeleteSync scn_gl.DeleteSync

#endif /* SCN_GL_H */
