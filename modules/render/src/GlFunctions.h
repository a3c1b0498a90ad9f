#pragma once
// Internal: the OpenGL 4.5 core functions the renderer uses, loaded through the context's
// getProcAddress (EGL, OSMesa or the host's), so no GL library is linked and one binary works
// with every context kind.

#include <GL/glcorearb.h>

#include <functional>

namespace flowlens::render::detail {

#define FLOWLENS_GL_FUNCTIONS(X)                                         \
  X(PFNGLGETSTRINGPROC, GetString)                                       \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                   \
  X(PFNGLGETINTEGER64VPROC, GetInteger64v)                               \
  X(PFNGLGETERRORPROC, GetError)                                         \
  X(PFNGLENABLEPROC, Enable)                                             \
  X(PFNGLDISABLEPROC, Disable)                                           \
  X(PFNGLVIEWPORTPROC, Viewport)                                         \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                     \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                     \
  X(PFNGLCLEARPROC, Clear)                                               \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                       \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                       \
  X(PFNGLCOLORMASKPROC, ColorMask)                                       \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                       \
  X(PFNGLFINISHPROC, Finish)                                             \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                     \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                   \
  X(PFNGLCREATEFRAMEBUFFERSPROC, CreateFramebuffers)                     \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                     \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                           \
  X(PFNGLNAMEDFRAMEBUFFERRENDERBUFFERPROC, NamedFramebufferRenderbuffer) \
  X(PFNGLCHECKNAMEDFRAMEBUFFERSTATUSPROC, CheckNamedFramebufferStatus)   \
  X(PFNGLCREATERENDERBUFFERSPROC, CreateRenderbuffers)                   \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                   \
  X(PFNGLNAMEDRENDERBUFFERSTORAGEPROC, NamedRenderbufferStorage)         \
  X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                               \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                               \
  X(PFNGLNAMEDBUFFERDATAPROC, NamedBufferData)                           \
  X(PFNGLNAMEDBUFFERSUBDATAPROC, NamedBufferSubData)                     \
  X(PFNGLGETNAMEDBUFFERSUBDATAPROC, GetNamedBufferSubData)               \
  X(PFNGLCLEARNAMEDBUFFERDATAPROC, ClearNamedBufferData)                 \
  X(PFNGLCOPYNAMEDBUFFERSUBDATAPROC, CopyNamedBufferSubData)             \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                             \
  X(PFNGLCREATEVERTEXARRAYSPROC, CreateVertexArrays)                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                     \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                           \
  X(PFNGLVERTEXARRAYVERTEXBUFFERPROC, VertexArrayVertexBuffer)           \
  X(PFNGLVERTEXARRAYELEMENTBUFFERPROC, VertexArrayElementBuffer)         \
  X(PFNGLENABLEVERTEXARRAYATTRIBPROC, EnableVertexArrayAttrib)           \
  X(PFNGLVERTEXARRAYATTRIBFORMATPROC, VertexArrayAttribFormat)           \
  X(PFNGLVERTEXARRAYATTRIBBINDINGPROC, VertexArrayAttribBinding)         \
  X(PFNGLVERTEXARRAYATTRIBIFORMATPROC, VertexArrayAttribIFormat)         \
  X(PFNGLCREATESHADERPROC, CreateShader)                                 \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                 \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                               \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                   \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                         \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                 \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                               \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                 \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                   \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                 \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                       \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                               \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                     \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                     \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                       \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui)                                     \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                       \
  X(PFNGLUNIFORM2IPROC, Uniform2i)                                       \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                       \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                       \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                     \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                         \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                         \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                 \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                     \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                           \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                               \
  X(PFNGLCREATETEXTURESPROC, CreateTextures)                             \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                             \
  X(PFNGLTEXTUREBUFFERRANGEPROC, TextureBufferRange)                     \
  X(PFNGLBINDTEXTUREUNITPROC, BindTextureUnit)

// The loaded table; `gl.Clear(...)` etc. Throws RenderError naming a missing function.
struct GlFunctions {
#define FLOWLENS_GL_MEMBER(type, name) type name = nullptr;
  FLOWLENS_GL_FUNCTIONS(FLOWLENS_GL_MEMBER)
#undef FLOWLENS_GL_MEMBER
  explicit GlFunctions(const std::function<void*(const char*)>& getProcAddress);
};

}  // namespace flowlens::render::detail
