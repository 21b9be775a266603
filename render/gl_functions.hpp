#pragma once
// The GL entry points the renderer uses, loaded through the context's getProcAddress so
// that any back end (OSMesa, EGL) can supply them. Internal to render/.

#include <GL/glcorearb.h>

#include <string>
#include <vector>

namespace knot::render {

// Pointer types of the GL 1.0/1.1 entry points, declared here because glcorearb.h omits
// them when another GL header (osmesa.h includes gl.h) came first.
namespace gltype {
using GetString = const GLubyte*(APIENTRYP)(GLenum);
using GetIntegerv = void(APIENTRYP)(GLenum, GLint*);
using GetError = GLenum(APIENTRYP)();
using Viewport = void(APIENTRYP)(GLint, GLint, GLsizei, GLsizei);
using ClearColor = void(APIENTRYP)(GLfloat, GLfloat, GLfloat, GLfloat);
using Clear = void(APIENTRYP)(GLbitfield);
using Enable = void(APIENTRYP)(GLenum);
using Disable = void(APIENTRYP)(GLenum);
using DepthFunc = void(APIENTRYP)(GLenum);
using DepthMask = void(APIENTRYP)(GLboolean);
using CullFace = void(APIENTRYP)(GLenum);
using FrontFace = void(APIENTRYP)(GLenum);
using PolygonOffset = void(APIENTRYP)(GLfloat, GLfloat);
using Finish = void(APIENTRYP)();
using ReadPixels = void(APIENTRYP)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
using PixelStorei = void(APIENTRYP)(GLenum, GLint);
using ReadBuffer = void(APIENTRYP)(GLenum);
using DrawBuffer = void(APIENTRYP)(GLenum);
using DrawArrays = void(APIENTRYP)(GLenum, GLint, GLsizei);
using DrawElements = void(APIENTRYP)(GLenum, GLsizei, GLenum, const void*);
using GenTextures = void(APIENTRYP)(GLsizei, GLuint*);
using DeleteTextures = void(APIENTRYP)(GLsizei, const GLuint*);
using BindTexture = void(APIENTRYP)(GLenum, GLuint);
using TexImage2D = void(APIENTRYP)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*);
using TexParameteri = void(APIENTRYP)(GLenum, GLenum, GLint);
}  // namespace gltype

// X-macro list: (function-pointer type, name without the "gl" prefix).
#define KNOT_GL_FUNCTIONS(X)                                  \
  X(gltype::GetString, GetString)                            \
  X(gltype::GetIntegerv, GetIntegerv)                        \
  X(gltype::GetError, GetError)                              \
  X(gltype::Viewport, Viewport)                              \
  X(gltype::ClearColor, ClearColor)                          \
  X(gltype::Clear, Clear)                                    \
  X(gltype::Enable, Enable)                                  \
  X(gltype::Disable, Disable)                                \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)            \
  X(gltype::DepthFunc, DepthFunc)                            \
  X(gltype::DepthMask, DepthMask)                            \
  X(gltype::CullFace, CullFace)                              \
  X(gltype::FrontFace, FrontFace)                            \
  X(gltype::PolygonOffset, PolygonOffset)                    \
  X(gltype::Finish, Finish)                                  \
  X(gltype::ReadPixels, ReadPixels)                          \
  X(gltype::PixelStorei, PixelStorei)                        \
  X(gltype::ReadBuffer, ReadBuffer)                          \
  X(gltype::DrawBuffer, DrawBuffer)                          \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)          \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)      \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)  \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)              \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)        \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)              \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)        \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLCREATESHADERPROC, CreateShader)                      \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                      \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                    \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                        \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)              \
  X(PFNGLDELETESHADERPROC, DeleteShader)                      \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                    \
  X(PFNGLATTACHSHADERPROC, AttachShader)                      \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)          \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                        \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                      \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)            \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                    \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                          \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)          \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                            \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                            \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                            \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                            \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                            \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)              \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)              \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)          \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                          \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                    \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                          \
  X(PFNGLBUFFERDATAPROC, BufferData)                          \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)        \
  X(gltype::DrawArrays, DrawArrays)                          \
  X(gltype::DrawElements, DrawElements)                      \
  X(gltype::GenTextures, GenTextures)                        \
  X(gltype::DeleteTextures, DeleteTextures)                  \
  X(gltype::BindTexture, BindTexture)                        \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                    \
  X(gltype::TexImage2D, TexImage2D)                          \
  X(gltype::TexParameteri, TexParameteri)

// Function table; call as gl.Viewport(...).
struct GlFunctions {
#define KNOT_GL_MEMBER(type, name) type name = nullptr;
  KNOT_GL_FUNCTIONS(KNOT_GL_MEMBER)
#undef KNOT_GL_MEMBER

  // Loads every entry point through `getProc`; returns the names that are missing.
  std::vector<std::string> load(void* (*getProc)(const char*));
};

}  // namespace knot::render
