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

/// The parts, one after the other, as one Far table. Built in place: the
/// arrays are allocated once (a large fresh allocation costs its page faults)
/// and a single part's indices are moved in.
template <typename REAL>
typename StencilTableFactoryReal<REAL>::Table const* assemble(int numControl,
                                                              std::vector<SparseRows>& parts) {
    size_t numRows = 0, numWeights = 0;
    for (SparseRows const& p : parts) {
        numRows += (size_t)p.GetNumRows();
        numWeights += p.weights.size();
    }
    std::vector<int> sizes, offsets, indices;
    std::vector<REAL> weights;
    sizes.reserve(numRows);
    offsets.reserve(numRows);
    weights.reserve(numWeights);
    if (parts.size() == 1)
        indices = std::move(parts[0].indices);
    else
        indices.reserve(numWeights);
    int base = 0;
    for (SparseRows const& p : parts) {
        for (int r = 0; r < p.GetNumRows(); ++r) {
            offsets.push_back(base + p.offsets[r]);
            sizes.push_back(p.GetRowSize(r));
        }
        base += (int)p.weights.size();
        if (parts.size() > 1)
            indices.insert(indices.end(), p.indices.begin(), p.indices.end());
        weights.insert(weights.end(), p.weights.begin(), p.weights.end());
    }
    return new internal::OwnedStencilTable<REAL>(numControl, std::move(sizes), std::move(offsets),
                                                 std::move(indices), std::move(weights));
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
    std::vector<SparseRows> parts;
    if (options.generateControlVerts)
        parts.push_back(identity(numControl));
    if (L > 0)
        for (SparseRows& rows :
             levelStencils(refiner, L, kind, channel, options.factorizeIntermediateLevels,
                           options.generateIntermediateLevels))
            parts.push_back(std::move(rows));
    return assemble<REAL>(numControl, parts);
}

template class StencilTableFactoryReal<float>;
template class StencilTableFactoryReal<double>;

}  // namespace far_polar
