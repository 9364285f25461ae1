//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// LimitStencilTableFactoryReal: limit stencils at ptex locations from the
// surfaces of PolarSurfaceFactory (Surface::EvaluateStencil).
//
#include "far_polar/limitStencilTableFactory.h"

#include "farTables.h"
#include "far_polar/error.h"
#include "far_polar/polePreparation.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace far_polar {

namespace Far = OpenSubdiv::Far;

namespace {

// Ptex face -> (control face, sub-face or -1 for a quad).
void ptexFaces(PolarSurfaceFactory const& f, std::vector<int>* face, std::vector<int>* sub) {
    for (int i = 0; i < f.GetNumFaces(); ++i) {
        int n = f.GetFaceParameterization(i).GetFaceSize();
        for (int k = 0; k < (n == 4 ? 1 : n); ++k) {
            face->push_back(i);
            sub->push_back(n == 4 ? -1 : k);
        }
    }
}

// The stencils being built: weights on the control points (through the pole
// preparation's operator when there is one) and nd derivative arrays with
// the same layout.
struct StencilRows {
    SparseRows rows;
    std::vector<double> der[5];
    int nd = 0;
    SparseRows const* op = nullptr;  // prepared points -> original ones, or null
    std::vector<double> acc;         // dense scratch: 6 per original point
    std::vector<int> touched;
    std::vector<char> seen;

    // Appends one stencil from the weights w (6 x nc, P then derivatives) on
    // the surface's control points cvs.
    void Add(int nc, int const* cvs, double const* w) {
        if (!op) {
            for (int k = 0; k < nc; ++k) {
                rows.Add(cvs[k], w[k]);
                for (int d = 0; d < nd; ++d)
                    der[d].push_back(w[(d + 1) * (size_t)nc + k]);
            }
            rows.EndRow();
            return;
        }
        for (int k = 0; k < nc; ++k)
            for (int e = op->offsets[cvs[k]]; e < op->offsets[cvs[k] + 1]; ++e) {
                int j = op->indices[e];
                if (!seen[j])
                    seen[j] = 1, touched.push_back(j);
                for (int d = 0; d <= nd; ++d)
                    acc[6 * (size_t)j + d] += op->weights[e] * w[d * (size_t)nc + k];
            }
        for (int j : touched) {
            rows.Add(j, acc[6 * (size_t)j]);
            for (int d = 0; d < nd; ++d)
                der[d].push_back(acc[6 * (size_t)j + d + 1]);
            std::fill(acc.begin() + 6 * (size_t)j, acc.begin() + 6 * (size_t)j + 6, 0.0);
            seen[j] = 0;
        }
        touched.clear();
        rows.EndRow();
    }
};

// Where the stencils' columns go: the control points of the mode's space
// (vertices, or the channel's values), through the pole preparation's
// operator when the refiner has one (the factory's surfaces are over the
// prepared cage's points).
void setColumns(PolarRefiner const& refiner, bool fvar, int channel, StencilRows* S) {
    ControlMesh const& m = refiner.GetControlMesh();
    S->rows.numColumns = fvar ? m.fvarChannels[channel].numValues : m.numVertices;
    PreparedCage const* prep = refiner.GetPreparation();
    if (!prep)
        return;
    S->op = fvar ? &prep->fvarOperators[channel] : &prep->vertexOperator;
    S->acc.assign(6 * (size_t)S->rows.numColumns, 0.0);
    S->seen.assign(S->rows.numColumns, 0);
}

// Initializes the surface of face f in the options' mode.
template <typename REAL>
void initSurface(PolarSurfaceFactory const& factory, int f, int ptex,
                 typename Far::LimitStencilTableFactoryReal<REAL>::Options const& o,
                 Surface<double>* surface) {
    using FarFactory = Far::LimitStencilTableFactoryReal<REAL>;
    bool ok = o.interpolationMode == FarFactory::INTERPOLATE_VERTEX
                  ? factory.InitVertexSurface(f, surface)
              : o.interpolationMode == FarFactory::INTERPOLATE_VARYING
                  ? factory.InitVaryingSurface(f, surface)
                  : factory.InitFaceVaryingSurface(f, surface, (int)o.fvarChannel);
    if (!ok)
        throw Error("LimitStencilTableFactory: no limit surface at ptex face " +
                    std::to_string(ptex) + " (a hole)");
}

}  // namespace

template <typename REAL>
Far::LimitStencilTableReal<REAL> const* LimitStencilTableFactoryReal<REAL>::Create(
    PolarRefiner const& refiner, LocationArrayVec const& locations, Options options,
    PolarSurfaceFactory const* factory) {
    std::unique_ptr<PolarSurfaceFactory> own;
    if (!factory) {
        own.reset(new PolarSurfaceFactory(refiner));
        factory = own.get();
    }
    FAR_POLAR_CHECK(&factory->GetRefiner() == &refiner,
                    "LimitStencilTableFactory: the surface factory is of another refiner");
    bool fvar = options.interpolationMode ==
                Far::LimitStencilTableFactoryReal<REAL>::INTERPOLATE_FACE_VARYING;
    if (fvar && (int)options.fvarChannel >= refiner.GetNumFVarChannels())
        throw Error("LimitStencilTableFactory: no face-varying channel " +
                    std::to_string(options.fvarChannel));
    bool d1 = options.generate1stDerivatives, d2 = options.generate2ndDerivatives;
    std::vector<int> faceOf, subOf;
    ptexFaces(*factory, &faceOf, &subOf);

    StencilRows S;
    S.nd = d2 ? 5 : d1 ? 2 : 0;
    setColumns(refiner, fvar, (int)options.fvarChannel, &S);
    Surface<double> surface;
    std::vector<int> cvs;
    std::vector<double> w;
    for (LocationArray const& A : locations) {
        if (A.ptexIdx < 0 || A.ptexIdx >= (int)faceOf.size())
            throw Error("LimitStencilTableFactory: ptex face " + std::to_string(A.ptexIdx) +
                        " out of range (" + std::to_string(faceOf.size()) + " ptex faces)");
        initSurface<REAL>(*factory, faceOf[A.ptexIdx], A.ptexIdx, options, &surface);
        int nc = surface.GetNumControlPoints();
        cvs.resize(nc);
        surface.GetControlPointIndices(cvs.data());
        w.assign(6 * (size_t)nc, 0.0);
        Bfr::Parameterization param = surface.GetParameterization();
        for (int i = 0; i < A.numLocations; ++i) {
            double st[2] = {(double)A.s[i], (double)A.t[i]}, uv[2] = {st[0], st[1]};
            if (subOf[A.ptexIdx] >= 0)
                param.ConvertNormalizedSubFaceToCoord(subOf[A.ptexIdx], st, uv);
            double* p[6];
            for (int d = 0; d < 6; ++d)
                p[d] = &w[d * (size_t)nc];
            if (d2)
                surface.EvaluateStencil(uv, p[0], p[1], p[2], p[3], p[4], p[5]);
            else if (d1)
                surface.EvaluateStencil(uv, p[0], p[1], p[2]);
            else
                surface.EvaluateStencil(uv, p[0]);
            S.Add(nc, cvs.data(), w.data());
        }
    }
    std::vector<int> sizes, offsets;
    internal::FarRowLayout(S.rows, &sizes, &offsets);
    using internal::ToReal;
    return new internal::OwnedLimitStencilTable<REAL>(
        S.rows.numColumns, sizes, offsets, S.rows.indices, ToReal<REAL>(S.rows.weights),
        ToReal<REAL>(S.der[0]), ToReal<REAL>(S.der[1]), ToReal<REAL>(S.der[2]),
        ToReal<REAL>(S.der[3]), ToReal<REAL>(S.der[4]));
}

template class LimitStencilTableFactoryReal<float>;
template class LimitStencilTableFactoryReal<double>;

}  // namespace far_polar
