//
// far_polar osd_viewer -- the same stencil passes on the GPU through
// Osd::GLComputeEvaluator into an Osd::GLVertexBuffer (GLX contexts only).
//
// Kept apart from glApi.h: this file talks to GL only through libosdGPU,
// whose loader reads libGL/GLX (so it does nothing under OSMesa).
//
#ifndef FAR_POLAR_VIEWER_OSD_GL_COMPUTE_H
#define FAR_POLAR_VIEWER_OSD_GL_COMPUTE_H

#include "surface.h"

#include <memory>

namespace far_polar {
namespace viewer {

class OsdGlCompute {
public:
    /// \brief Uploads the surface's stencil tables as Osd::GLStencilTableSSBO.
    /// \note Throws std::runtime_error when Osd cannot create the evaluator.
    explicit OsdGlCompute(Surface const& surface);
    ~OsdGlCompute();
    /// \brief Uploads \p control into the chain and runs every pass on the GPU.
    void Evaluate(float const* control);
    /// The chain's GL buffer: level L starts at byte GetLevelByteOffset().
    unsigned GetVBO() const;
    size_t GetLevelByteOffset() const { return size_t(_levelOffset) * 3 * sizeof(float); }

private:
    struct Impl;
    std::unique_ptr<Impl> _impl;
    int _levelOffset = 0;
};

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_OSD_GL_COMPUTE_H
