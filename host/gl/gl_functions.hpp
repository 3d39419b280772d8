#pragma once
// The OpenGL 4.5 core functions the renderer calls, as a table of function pointers filled by
// the context's loader. We load them ourselves instead of using libepoxy, which aborts under
// OSMesa.

#include <optional>
#include <string>

#include <GL/glcorearb.h>

namespace hf::host {

/// Resolves a GL entry point by name (eglGetProcAddress, OSMesaGetProcAddress,
/// glfwGetProcAddress, each wrapped to return void*); nullptr when the name is unknown.
using GlLoader = void* (*)(const char* name);

// One row per GL function we call: X(pointer type from glcorearb.h, GL name). Adding a function
// is one row here.
#define HFSKETCH_GL_FUNCTIONS(X)                                                                   \
    X(PFNGLGETSTRINGPROC, glGetString)                                                             \
    X(PFNGLGETERRORPROC, glGetError)                                                               \
    X(PFNGLGETINTEGERVPROC, glGetIntegerv)                                                         \
    X(PFNGLVIEWPORTPROC, glViewport)                                                               \
    X(PFNGLFINISHPROC, glFinish)                                                                   \
    X(PFNGLDRAWARRAYSPROC, glDrawArrays)                                                           \
    X(PFNGLCREATESHADERPROC, glCreateShader)                                                       \
    X(PFNGLSHADERSOURCEPROC, glShaderSource)                                                       \
    X(PFNGLCOMPILESHADERPROC, glCompileShader)                                                     \
    X(PFNGLGETSHADERIVPROC, glGetShaderiv)                                                         \
    X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                                               \
    X(PFNGLDELETESHADERPROC, glDeleteShader)                                                       \
    X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                                                     \
    X(PFNGLATTACHSHADERPROC, glAttachShader)                                                       \
    X(PFNGLDETACHSHADERPROC, glDetachShader)                                                       \
    X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                                         \
    X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                                                       \
    X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                                             \
    X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                                     \
    X(PFNGLUSEPROGRAMPROC, glUseProgram)                                                           \
    X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                                           \
    X(PFNGLPROGRAMUNIFORM1FVPROC, glProgramUniform1fv)                                             \
    X(PFNGLCREATEVERTEXARRAYSPROC, glCreateVertexArrays)                                           \
    X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                                                 \
    X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)                                           \
    X(PFNGLCREATETEXTURESPROC, glCreateTextures)                                                   \
    X(PFNGLTEXTURESTORAGE2DPROC, glTextureStorage2D)                                               \
    X(PFNGLTEXTURESUBIMAGE2DPROC, glTextureSubImage2D)                                             \
    X(PFNGLTEXTUREPARAMETERIPROC, glTextureParameteri)                                             \
    X(PFNGLBINDTEXTUREUNITPROC, glBindTextureUnit)                                                 \
    X(PFNGLGETTEXTUREIMAGEPROC, glGetTextureImage)                                                 \
    X(PFNGLDELETETEXTURESPROC, glDeleteTextures)                                                   \
    X(PFNGLCREATEFRAMEBUFFERSPROC, glCreateFramebuffers)                                           \
    X(PFNGLNAMEDFRAMEBUFFERTEXTUREPROC, glNamedFramebufferTexture)                                 \
    X(PFNGLNAMEDFRAMEBUFFERDRAWBUFFERPROC, glNamedFramebufferDrawBuffer)                           \
    X(PFNGLNAMEDFRAMEBUFFERDRAWBUFFERSPROC, glNamedFramebufferDrawBuffers)                         \
    X(PFNGLCHECKNAMEDFRAMEBUFFERSTATUSPROC, glCheckNamedFramebufferStatus)                         \
    X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                                                 \
    X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)                                           \
    X(PFNGLCLEARNAMEDFRAMEBUFFERFVPROC, glClearNamedFramebufferfv)                                 \
    X(PFNGLDRAWARRAYSINSTANCEDPROC, glDrawArraysInstanced)                                         \
    X(PFNGLENABLEPROC, glEnable)                                                                   \
    X(PFNGLDISABLEPROC, glDisable)                                                                 \
    X(PFNGLBLENDEQUATIONPROC, glBlendEquation)                                                     \
    X(PFNGLPROGRAMUNIFORM1IPROC, glProgramUniform1i)                                               \
    X(PFNGLPROGRAMUNIFORM1UIPROC, glProgramUniform1ui)                                             \
    X(PFNGLPROGRAMUNIFORM1FPROC, glProgramUniform1f)                                               \
    X(PFNGLPROGRAMUNIFORM2FPROC, glProgramUniform2f)                                               \
    X(PFNGLPROGRAMUNIFORM2IPROC, glProgramUniform2i)                                               \
    X(PFNGLPROGRAMUNIFORM3FPROC, glProgramUniform3f)                                               \
    X(PFNGLCOPYIMAGESUBDATAPROC, glCopyImageSubData)                                               \
    X(PFNGLCREATEBUFFERSPROC, glCreateBuffers)                                                     \
    X(PFNGLNAMEDBUFFERSTORAGEPROC, glNamedBufferStorage)                                           \
    X(PFNGLNAMEDBUFFERSUBDATAPROC, glNamedBufferSubData)                                           \
    X(PFNGLGETNAMEDBUFFERSUBDATAPROC, glGetNamedBufferSubData)                                     \
    X(PFNGLBINDBUFFERBASEPROC, glBindBufferBase)                                                   \
    X(PFNGLMEMORYBARRIERPROC, glMemoryBarrier)                                                     \
    X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)

/// The GL functions of one context. Members keep their GL names (`gl.glDrawArrays(...)`), so
/// calls read like the GL documentation and can be searched for.
struct GlFunctions {
#define HFSKETCH_GL_DECLARE(type, name) type name = nullptr;
    HFSKETCH_GL_FUNCTIONS(HFSKETCH_GL_DECLARE)
#undef HFSKETCH_GL_DECLARE
};

/// Resolves every function of the table through `loader`. Returns nullopt when any did not
/// resolve, with `error` naming all of them ("GL functions did not resolve: glFoo, glBar").
std::optional<GlFunctions> load_gl_functions(GlLoader loader, std::string& error);

} // namespace hf::host
