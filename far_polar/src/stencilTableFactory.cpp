//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Far-layout stencil tables from the refiner's level operators: per level
// either the operator itself with the moments expanded (not factorized), or
// the composition of the extended operators from S_0, then the control
// points' extension (factorized) -- the two ways Far's factory fills its
// StencilBuilder from PrimvarRefiner.
//
#include "far_polar/stencilTableFactory.h"

#include "farTables.h"
#include "far_polar/error.h"
#include "far_polar/primvarRefiner.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;

SparseRows identity(int n) {
    SparseRows I;
    I.numColumns = n;
    I.offsets.reserve((size_t)n + 1);
    for (int i = 0; i < n; ++i) {
        I.Add(i, 1.0);
        I.EndRow();
    }
    return I;
}

void append(SparseRows const& rows, std::vector<int>& sizes, std::vector<int>& offsets,
            std::vector<int>& indices, std::vector<double>& weights) {
    int base = (int)indices.size();
    for (int r = 0; r < rows.GetNumRows(); ++r) {
        offsets.push_back(base + rows.offsets[r]);
        sizes.push_back(rows.GetRowSize(r));
    }
    indices.insert(indices.end(), rows.indices.begin(), rows.indices.end());
    weights.insert(weights.end(), rows.weights.begin(), rows.weights.end());
}

/// Stencils of levels 1..L (only L unless \p all) in Far's layout.
std::vector<SparseRows> levelStencils(PolarRefiner const& refiner, int L, int kind, int channel,
                                      bool factorize, bool all) {
    std::vector<SparseRows> out;
    if (!factorize) {
        for (int l = all ? 1 : L; l <= L; ++l) {
            internal::PrimvarRows r = internal::InterpolationRows(refiner, l, kind, channel);
            out.push_back(internal::ExpandMoments(r.Rows(), r.numRows, r.moments, nullptr, 0.0));
        }
        return out;
    }
    // W: S_0 -> S_l, the extended operators composed; each level's stencils
    // are its point rows composed with the control points' extension.
    internal::PrimvarRows first = internal::InterpolationRows(refiner, 1, kind, channel);
    SparseRows W = identity(first.Rows().numColumns);
    for (int l = 1; l <= L; ++l) {
        internal::PrimvarRows r = internal::InterpolationRows(refiner, l, kind, channel);
        W = Compose(r.Rows(), W, 0.0);
        if (all || l == L)
            out.push_back(internal::ExpandMoments(W, r.numRows, first.moments, nullptr, 0.0));
    }
    return out;
}

int numControlPoints(PolarRefiner const& refiner, int kind, int channel) {
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    if (kind != 2)
        return L0.numVertices;
    if (channel < 0 || channel >= refiner.GetNumFVarChannels())
        throw Error(refiner.GetControlMesh().name, 0,
                    "StencilTableFactory: face-varying channel " + std::to_string(channel) +
                        " does not exist (the mesh has " +
                        std::to_string(refiner.GetNumFVarChannels()) + ")");
    return L0.fvar[channel].numValues;
}

}  // namespace

template <typename REAL>
typename StencilTableFactoryReal<REAL>::Table const* StencilTableFactoryReal<REAL>::Create(
    PolarRefiner const& refiner, Options options) {
    int kind = 0;
    switch (options.interpolationMode) {
        case FarFactory::INTERPOLATE_VERTEX:
            kind = 0;
            break;
        case FarFactory::INTERPOLATE_VARYING:
            kind = 1;
            break;
        case FarFactory::INTERPOLATE_FACE_VARYING:
            kind = 2;
            break;
        default:
            throw Error(refiner.GetControlMesh().name, 0,
                        "StencilTableFactory: unknown interpolation mode " +
                            std::to_string(options.interpolationMode));
    }
    int channel = (int)options.fvarChannel;
    int numControl = numControlPoints(refiner, kind, channel);
    int L = std::min((int)options.maxLevel, refiner.GetMaxLevel());
    std::vector<int> sizes, offsets, indices;
    std::vector<double> weights;
    if (options.generateControlVerts)
        append(identity(numControl), sizes, offsets, indices, weights);
    if (L > 0)
        for (SparseRows const& rows :
             levelStencils(refiner, L, kind, channel, options.factorizeIntermediateLevels,
                           options.generateIntermediateLevels))
            append(rows, sizes, offsets, indices, weights);
    return new internal::OwnedStencilTable<REAL>(numControl, std::move(sizes), std::move(offsets),
                                                 std::move(indices),
                                                 internal::ToReal<REAL>(weights));
}

template class StencilTableFactoryReal<float>;
template class StencilTableFactoryReal<double>;

}  // namespace far_polar
