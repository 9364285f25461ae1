//
// far_polar osd_viewer -- a tiny OpenGL 3.3+ core loader.
//
// The drawing code calls GL only through this table, filled from whatever
// GetProcAddress the backend owns (glfwGetProcAddress in a window,
// OSMesaGetProcAddress offscreen). Nothing in the viewer links gl* symbols,
// so libGL (GLX) and libOSMesa never fight over them in one process.
//
#ifndef FAR_POLAR_VIEWER_GL_API_H
#define FAR_POLAR_VIEWER_GL_API_H

#include <GL/glcorearb.h>

#include <string>

namespace far_polar {
namespace viewer {

// X(Name, PFN type suffix): gl##Name is loaded into GlApi::Name.
#define FAR_POLAR_VIEWER_GL_FUNCTIONS(X)                  \
    X(ActiveTexture, ACTIVETEXTURE)                       \
    X(AttachShader, ATTACHSHADER)                         \
    X(BindBuffer, BINDBUFFER)                             \
    X(BindTexture, BINDTEXTURE)                           \
    X(BindVertexArray, BINDVERTEXARRAY)                   \
    X(BlendFunc, BLENDFUNC)                               \
    X(BufferData, BUFFERDATA)                             \
    X(BufferSubData, BUFFERSUBDATA)                       \
    X(Clear, CLEAR)                                       \
    X(ClearColor, CLEARCOLOR)                             \
    X(CompileShader, COMPILESHADER)                       \
    X(CreateProgram, CREATEPROGRAM)                       \
    X(CreateShader, CREATESHADER)                         \
    X(DeleteBuffers, DELETEBUFFERS)                       \
    X(DeleteProgram, DELETEPROGRAM)                       \
    X(DeleteShader, DELETESHADER)                         \
    X(DeleteTextures, DELETETEXTURES)                     \
    X(DeleteVertexArrays, DELETEVERTEXARRAYS)             \
    X(DepthFunc, DEPTHFUNC)                               \
    X(DepthMask, DEPTHMASK)                               \
    X(Disable, DISABLE)                                   \
    X(DisableVertexAttribArray, DISABLEVERTEXATTRIBARRAY) \
    X(DrawArrays, DRAWARRAYS)                             \
    X(DrawElements, DRAWELEMENTS)                         \
    X(Enable, ENABLE)                                     \
    X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY)   \
    X(Finish, FINISH)                                     \
    X(GenBuffers, GENBUFFERS)                             \
    X(GenTextures, GENTEXTURES)                           \
    X(GenVertexArrays, GENVERTEXARRAYS)                   \
    X(GetError, GETERROR)                                 \
    X(GetIntegerv, GETINTEGERV)                           \
    X(GetProgramInfoLog, GETPROGRAMINFOLOG)               \
    X(GetProgramiv, GETPROGRAMIV)                         \
    X(GetShaderInfoLog, GETSHADERINFOLOG)                 \
    X(GetShaderiv, GETSHADERIV)                           \
    X(GetString, GETSTRING)                               \
    X(GetUniformLocation, GETUNIFORMLOCATION)             \
    X(LinkProgram, LINKPROGRAM)                           \
    X(PixelStorei, PIXELSTOREI)                           \
    X(PolygonOffset, POLYGONOFFSET)                       \
    X(ReadPixels, READPIXELS)                             \
    X(Scissor, SCISSOR)                                   \
    X(ShaderSource, SHADERSOURCE)                         \
    X(TexImage2D, TEXIMAGE2D)                             \
    X(TexParameteri, TEXPARAMETERI)                       \
    X(Uniform1f, UNIFORM1F)                               \
    X(Uniform1i, UNIFORM1I)                               \
    X(Uniform2f, UNIFORM2F)                               \
    X(Uniform3f, UNIFORM3F)                               \
    X(Uniform4f, UNIFORM4F)                               \
    X(UniformMatrix4fv, UNIFORMMATRIX4FV)                 \
    X(UseProgram, USEPROGRAM)                             \
    X(VertexAttrib1f, VERTEXATTRIB1F)                     \
    X(VertexAttribPointer, VERTEXATTRIBPOINTER)           \
    X(Viewport, VIEWPORT)

/// \brief The GL entry points the viewer uses, as function pointers.
struct GlApi {
#define FAR_POLAR_VIEWER_GL_MEMBER(name, type) PFNGL##type##PROC name = nullptr;
    FAR_POLAR_VIEWER_GL_FUNCTIONS(FAR_POLAR_VIEWER_GL_MEMBER)
#undef FAR_POLAR_VIEWER_GL_MEMBER
    // Optional (GL 4.0 tessellation / 3.1 texture buffers): null where missing.
    PFNGLPATCHPARAMETERIPROC PatchParameteri = nullptr;
    PFNGLTEXBUFFERPROC TexBuffer = nullptr;
    int majorVersion = 0;
    int minorVersion = 0;
    /// Whether tessellation shaders can be used (GL >= 4.0 and the entry points).
    bool HasTessellation() const {
        return HasVersion(4, 0) && PatchParameteri && TexBuffer;
    }
    bool HasVersion(int major, int minor) const {
        return majorVersion > major || (majorVersion == major && minorVersion >= minor);
    }
};

/// The table the drawing code calls through (filled by LoadGl()).
extern GlApi gl;

using GlGetProc = void* (*)(char const* name);

/// \brief Fills ::gl from \p getProc with the context current.
/// \note Throws std::runtime_error naming the first entry point that is missing.
void LoadGl(GlGetProc getProc);

/// \brief Throws std::runtime_error when glGetError() reports an error (\p where names the caller).
void CheckGl(char const* where);

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_GL_API_H
