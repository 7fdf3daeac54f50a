// sk::gl::Functions: a table of GL entry points loaded at run time through the backend's
// GetProcAddress (OSMesaGetProcAddress / eglGetProcAddress), so nothing links libGL.
#pragma once
#include <string>

#include "gl/gl_api.h"

namespace sk::gl {

// GL 1.0/1.1 functions have no PFN...PROC typedef in glext.h: take the type of gl.h's
// prototype (decltype only, the symbol is never referenced).
#define SK_GL_T(fn) decltype(&::gl##fn)

// X(type, Name, required). Required entry points must resolve or load() fails.
// Fixed-function entry points (GLSL 1.20 built-in state) are optional: absent in core / ES.
#define SK_GL_FUNCTION_LIST(X)                                                         \
  /* state and queries */                                                             \
  X(SK_GL_T(GetString), GetString, true)                                              \
  X(PFNGLGETSTRINGIPROC, GetStringi, true)                                            \
  X(SK_GL_T(GetIntegerv), GetIntegerv, true)                                          \
  X(SK_GL_T(GetFloatv), GetFloatv, true)                                              \
  X(SK_GL_T(GetError), GetError, true)                                                \
  X(SK_GL_T(Enable), Enable, true)                                                    \
  X(SK_GL_T(Disable), Disable, true)                                                  \
  X(SK_GL_T(Viewport), Viewport, true)                                                \
  X(SK_GL_T(Scissor), Scissor, true)                                                  \
  X(SK_GL_T(ClearColor), ClearColor, true)                                            \
  X(SK_GL_T(Clear), Clear, true)                                                      \
  X(SK_GL_T(DepthFunc), DepthFunc, true)                                              \
  X(SK_GL_T(BlendFunc), BlendFunc, true)                                              \
  X(SK_GL_T(Finish), Finish, true)                                                    \
  X(SK_GL_T(Flush), Flush, true)                                                      \
  X(SK_GL_T(PixelStorei), PixelStorei, true)                                          \
  X(SK_GL_T(ReadPixels), ReadPixels, true)                                            \
  X(SK_GL_T(ReadBuffer), ReadBuffer, true)                                            \
  X(PFNGLCLAMPCOLORPROC, ClampColor, false) /* desktop GL only */                     \
  /* shaders and programs */                                                          \
  X(PFNGLCREATESHADERPROC, CreateShader, true)                                        \
  X(PFNGLDELETESHADERPROC, DeleteShader, true)                                        \
  X(PFNGLSHADERSOURCEPROC, ShaderSource, true)                                        \
  X(PFNGLCOMPILESHADERPROC, CompileShader, true)                                      \
  X(PFNGLGETSHADERIVPROC, GetShaderiv, true)                                          \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog, true)                                \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram, true)                                      \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram, true)                                      \
  X(PFNGLATTACHSHADERPROC, AttachShader, true)                                        \
  X(PFNGLDETACHSHADERPROC, DetachShader, true)                                        \
  X(PFNGLLINKPROGRAMPROC, LinkProgram, true)                                          \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv, true)                                        \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog, true)                              \
  X(PFNGLUSEPROGRAMPROC, UseProgram, true)                                            \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation, true)                            \
  X(PFNGLGETATTRIBLOCATIONPROC, GetAttribLocation, true)                              \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation, true)                            \
  X(PFNGLGETACTIVEUNIFORMPROC, GetActiveUniform, true)                                \
  X(PFNGLGETACTIVEATTRIBPROC, GetActiveAttrib, true)                                  \
  X(PFNGLGETUNIFORMFVPROC, GetUniformfv, true)                                        \
  X(PFNGLGETUNIFORMIVPROC, GetUniformiv, true)                                        \
  X(PFNGLBINDFRAGDATALOCATIONPROC, BindFragDataLocation, false) /* not in ES */       \
  /* uniforms */                                                                      \
  X(PFNGLUNIFORM1FPROC, Uniform1f, true)                                              \
  X(PFNGLUNIFORM2FPROC, Uniform2f, true)                                              \
  X(PFNGLUNIFORM3FPROC, Uniform3f, true)                                              \
  X(PFNGLUNIFORM4FPROC, Uniform4f, true)                                              \
  X(PFNGLUNIFORM1IPROC, Uniform1i, true)                                              \
  X(PFNGLUNIFORM2IPROC, Uniform2i, true)                                              \
  X(PFNGLUNIFORM3IPROC, Uniform3i, true)                                              \
  X(PFNGLUNIFORM4IPROC, Uniform4i, true)                                              \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui, true)                                            \
  X(PFNGLUNIFORM2UIPROC, Uniform2ui, true)                                            \
  X(PFNGLUNIFORM3UIPROC, Uniform3ui, true)                                            \
  X(PFNGLUNIFORM4UIPROC, Uniform4ui, true)                                            \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv, true)                                            \
  X(PFNGLUNIFORM2FVPROC, Uniform2fv, true)                                            \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv, true)                                            \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv, true)                                            \
  X(PFNGLUNIFORM1IVPROC, Uniform1iv, true)                                            \
  X(PFNGLUNIFORM2IVPROC, Uniform2iv, true)                                            \
  X(PFNGLUNIFORM3IVPROC, Uniform3iv, true)                                            \
  X(PFNGLUNIFORM4IVPROC, Uniform4iv, true)                                            \
  X(PFNGLUNIFORM1UIVPROC, Uniform1uiv, true)                                          \
  X(PFNGLUNIFORM2UIVPROC, Uniform2uiv, true)                                          \
  X(PFNGLUNIFORM3UIVPROC, Uniform3uiv, true)                                          \
  X(PFNGLUNIFORM4UIVPROC, Uniform4uiv, true)                                          \
  X(PFNGLUNIFORMMATRIX2FVPROC, UniformMatrix2fv, true)                                \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv, true)                                \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv, true)                                \
  X(PFNGLUNIFORMMATRIX2X3FVPROC, UniformMatrix2x3fv, true)                            \
  X(PFNGLUNIFORMMATRIX3X2FVPROC, UniformMatrix3x2fv, true)                            \
  X(PFNGLUNIFORMMATRIX2X4FVPROC, UniformMatrix2x4fv, true)                            \
  X(PFNGLUNIFORMMATRIX4X2FVPROC, UniformMatrix4x2fv, true)                            \
  X(PFNGLUNIFORMMATRIX3X4FVPROC, UniformMatrix3x4fv, true)                            \
  X(PFNGLUNIFORMMATRIX4X3FVPROC, UniformMatrix4x3fv, true)                            \
  /* buffers, vertex arrays, draws */                                                 \
  X(PFNGLGENBUFFERSPROC, GenBuffers, true)                                            \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers, true)                                      \
  X(PFNGLBINDBUFFERPROC, BindBuffer, true)                                            \
  X(PFNGLBUFFERDATAPROC, BufferData, true)                                            \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase, true)                                    \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex, true)                        \
  X(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, GetActiveUniformBlockiv, true)                  \
  X(PFNGLGETACTIVEUNIFORMBLOCKNAMEPROC, GetActiveUniformBlockName, true)              \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding, true)                          \
  X(PFNGLGETUNIFORMINDICESPROC, GetUniformIndices, true)                              \
  X(PFNGLGETACTIVEUNIFORMSIVPROC, GetActiveUniformsiv, true)                          \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays, true)                                  \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays, true)                            \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray, true)                                  \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer, true)                          \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray, true)                  \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray, true)                \
  X(SK_GL_T(DrawArrays), DrawArrays, true)                                            \
  X(SK_GL_T(DrawElements), DrawElements, true)                                        \
  /* textures */                                                                      \
  X(SK_GL_T(GenTextures), GenTextures, true)                                          \
  X(SK_GL_T(DeleteTextures), DeleteTextures, true)                                    \
  X(SK_GL_T(BindTexture), BindTexture, true)                                          \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture, true)                                      \
  X(SK_GL_T(TexImage2D), TexImage2D, true)                                            \
  X(SK_GL_T(TexSubImage2D), TexSubImage2D, true)                                      \
  X(SK_GL_T(TexParameteri), TexParameteri, true)                                      \
  /* framebuffers and renderbuffers */                                                \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers, true)                                  \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers, true)                            \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer, true)                                  \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D, true)                        \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer, true)                  \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus, true)                    \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers, true)                                \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers, true)                          \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer, true)                                \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage, true)                          \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample, true)    \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer, true)                                  \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers, true)                                          \
  /* queries (GetQueryObject* 64-bit: desktop 3.3+, ES only via extension) */         \
  X(PFNGLGENQUERIESPROC, GenQueries, true)                                            \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries, true)                                      \
  X(PFNGLBEGINQUERYPROC, BeginQuery, true)                                            \
  X(PFNGLENDQUERYPROC, EndQuery, true)                                                \
  X(PFNGLGETQUERYOBJECTUIVPROC, GetQueryObjectuiv, true)                              \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v, false)                         \
  X(PFNGLGETQUERYOBJECTIVPROC, GetQueryObjectiv, false)                               \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter, false)                                       \
  /* fixed-function state read by GLSL 1.20 built-ins (compatibility only) */         \
  X(SK_GL_T(Lightfv), Lightfv, false)                                                 \
  X(SK_GL_T(Lightf), Lightf, false)                                                   \
  X(SK_GL_T(Materialfv), Materialfv, false)                                           \
  X(SK_GL_T(Materialf), Materialf, false)                                             \
  X(SK_GL_T(LightModelfv), LightModelfv, false)                                       \
  X(SK_GL_T(LightModeli), LightModeli, false)                                         \
  X(SK_GL_T(MatrixMode), MatrixMode, false)                                           \
  X(SK_GL_T(LoadMatrixf), LoadMatrixf, false)                                         \
  X(SK_GL_T(LoadIdentity), LoadIdentity, false)                                       \
  X(SK_GL_T(ShadeModel), ShadeModel, false)                                           \
  X(SK_GL_T(VertexPointer), VertexPointer, false)                                     \
  X(SK_GL_T(NormalPointer), NormalPointer, false)                                     \
  X(SK_GL_T(EnableClientState), EnableClientState, false)                             \
  X(SK_GL_T(DisableClientState), DisableClientState, false)                           \
  X(SK_GL_T(ColorMaterial), ColorMaterial, false)

// Members are named without the "gl" prefix: gl.Clear(GL_COLOR_BUFFER_BIT).
struct Functions {
#define SK_GL_DECLARE(type, name, required) type name = nullptr;
  SK_GL_FUNCTION_LIST(SK_GL_DECLARE)
#undef SK_GL_DECLARE

  // Filled in by the context after load(): what kind of GL these pointers talk to.
  bool es = false;      // OpenGL ES: no glClampColor, no fixed function
  bool core = false;    // desktop core profile: no fixed function, VAO required
};

using GetProcFn = void* (*)(const char* name);

// Loads every entry point through `get`. Returns false when a required one is missing;
// `missing` (if given) then names them, comma-separated. Optional ones are left null.
// Note: both Mesa loaders hand out stubs for any "gl*" name, so a non-null pointer does not
// prove the current context implements it; check the version / extensions as well.
bool load(Functions& f, GetProcFn get, std::string* missing);

// Number of entry points in the table (for tests and diagnostics).
int function_count();

// Name of a GL error code ("GL_INVALID_OPERATION"), or the hex value.
std::string error_name(GLenum e);

}  // namespace sk::gl
