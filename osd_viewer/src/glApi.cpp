//
// far_polar osd_viewer -- a tiny OpenGL 3.3+ core loader.
//
#include "glApi.h"

#include <stdexcept>

namespace far_polar {
namespace viewer {

GlApi gl;

void LoadGl(GlGetProc getProc) {
    GlApi api;
#define FAR_POLAR_VIEWER_GL_LOAD(name, type)                             \
    api.name = reinterpret_cast<PFNGL##type##PROC>(getProc("gl" #name)); \
    if (!api.name)                                                       \
        throw std::runtime_error("OpenGL entry point gl" #name " is missing");
    FAR_POLAR_VIEWER_GL_FUNCTIONS(FAR_POLAR_VIEWER_GL_LOAD)
#undef FAR_POLAR_VIEWER_GL_LOAD
    api.PatchParameteri = reinterpret_cast<PFNGLPATCHPARAMETERIPROC>(getProc("glPatchParameteri"));
    api.TexBuffer = reinterpret_cast<PFNGLTEXBUFFERPROC>(getProc("glTexBuffer"));
    api.GetIntegerv(GL_MAJOR_VERSION, &api.majorVersion);
    api.GetIntegerv(GL_MINOR_VERSION, &api.minorVersion);
    if (!api.HasVersion(3, 3))
        throw std::runtime_error("OpenGL 3.3 core or newer is needed, the context has " +
                                 std::to_string(api.majorVersion) + "." +
                                 std::to_string(api.minorVersion));
    gl = api;
}

void CheckGl(char const* where) {
    GLenum e = gl.GetError();
    if (e != GL_NO_ERROR)
        throw std::runtime_error(std::string("OpenGL error 0x") + std::to_string(e) + " in " +
                                 where);
}

}  // namespace viewer
}  // namespace far_polar
