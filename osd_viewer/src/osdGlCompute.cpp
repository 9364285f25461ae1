//
// far_polar osd_viewer -- stencil passes through Osd::GLComputeEvaluator.
//
#include "osdGlCompute.h"

#include <opensubdiv/osd/glComputeEvaluator.h>
#include <opensubdiv/osd/glVertexBuffer.h>

#include <stdexcept>
#include <vector>

namespace far_polar {
namespace viewer {

namespace Osd = OpenSubdiv::Osd;

struct OsdGlCompute::Impl {
    std::unique_ptr<Osd::GLVertexBuffer> chain;
    std::vector<std::unique_ptr<Osd::GLStencilTableSSBO>> tables;
    std::vector<EvalStep> steps;
    std::unique_ptr<Osd::GLComputeEvaluator> evaluator;
    int numControl = 0;
};

OsdGlCompute::OsdGlCompute(Surface const& surface) : _impl(std::make_unique<Impl>()) {
    _levelOffset = surface.GetLevelOffset();
    _impl->numControl = surface.GetNumControlVertices();
    _impl->chain.reset(Osd::GLVertexBuffer::Create(3, surface.GetChainSize()));
    if (!_impl->chain)
        throw std::runtime_error("Osd::GLVertexBuffer::Create failed");
    for (EvalStep const& s : surface.GetSteps()) {
        _impl->tables.emplace_back(Osd::GLStencilTableSSBO::Create(s.table));
        _impl->steps.push_back(s);
    }
    // One kernel for all passes: length and stride are the same, offsets are per call.
    Osd::BufferDescriptor desc(0, 3, 3);
    _impl->evaluator.reset(Osd::GLComputeEvaluator::Create(desc, desc, Osd::BufferDescriptor(),
                                                           Osd::BufferDescriptor()));
    if (!_impl->evaluator)
        throw std::runtime_error("Osd::GLComputeEvaluator::Create failed");
}

OsdGlCompute::~OsdGlCompute() = default;

void OsdGlCompute::Evaluate(float const* control) {
    _impl->chain->UpdateData(control, 0, _impl->numControl);
    for (size_t i = 0; i < _impl->steps.size(); ++i) {
        EvalStep const& s = _impl->steps[i];
        Osd::BufferDescriptor src(3 * s.srcOffset, 3, 3), dst(3 * s.dstOffset, 3, 3);
        Osd::GLComputeEvaluator::EvalStencils(_impl->chain.get(), src, _impl->chain.get(), dst,
                                              _impl->tables[i].get(), _impl->evaluator.get());
    }
}

unsigned OsdGlCompute::GetVBO() const {
    return _impl->chain->BindVBO();
}

}  // namespace viewer
}  // namespace far_polar
