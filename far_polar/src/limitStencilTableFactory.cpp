//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// LimitStencilTableFactoryReal: limit stencils at ptex locations from the
// surfaces of PolarSurfaceFactory (Surface::EvaluateStencil).
//
#include "far_polar/limitStencilTableFactory.h"

#include "farTables.h"
#include "far_polar/error.h"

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
    if (refiner.GetPreparation())  // its rows would be over the prepared cage's points
        throw Error(refiner.GetControlMesh().name, 0,
                    "LimitStencilTableFactory: a refiner with prepared poles is not supported "
                    "(use PolarStencilTableFactory's limit stencils)");
    int mode = options.interpolationMode;
    if (mode == Far::LimitStencilTableFactoryReal<REAL>::INTERPOLATE_FACE_VARYING &&
        (int)options.fvarChannel >= refiner.GetNumFVarChannels())
        throw Error("LimitStencilTableFactory: no face-varying channel " +
                    std::to_string(options.fvarChannel));
    bool d1 = options.generate1stDerivatives, d2 = options.generate2ndDerivatives;
    std::vector<int> faceOf, subOf;
    ptexFaces(*factory, &faceOf, &subOf);

    SparseRows rows;
    rows.numColumns = refiner.GetControlMesh().numVertices;
    std::vector<double> der[5];
    Surface<double> surface;
    std::vector<int> cvs;
    std::vector<double> w;
    for (LocationArray const& A : locations) {
        if (A.ptexIdx < 0 || A.ptexIdx >= (int)faceOf.size())
            throw Error("LimitStencilTableFactory: ptex face " + std::to_string(A.ptexIdx) +
                        " out of range (" + std::to_string(faceOf.size()) + " ptex faces)");
        int f = faceOf[A.ptexIdx];
        bool ok = mode == Far::LimitStencilTableFactoryReal<REAL>::INTERPOLATE_VERTEX
                      ? factory->InitVertexSurface(f, &surface)
                  : mode == Far::LimitStencilTableFactoryReal<REAL>::INTERPOLATE_VARYING
                      ? factory->InitVaryingSurface(f, &surface)
                      : factory->InitFaceVaryingSurface(f, &surface, (int)options.fvarChannel);
        if (!ok)
            throw Error("LimitStencilTableFactory: no limit surface at ptex face " +
                        std::to_string(A.ptexIdx) +
                        (factory->IsFacePolar(f) && mode == 2
                             ? " (face-varying stencils on polar faces are not done)"
                             : " (a hole)"));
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
            int nd = d2 ? 5 : d1 ? 2 : 0;
            for (int k = 0; k < nc; ++k) {
                rows.Add(cvs[k], w[k]);
                for (int d = 0; d < nd; ++d)
                    der[d].push_back(w[(d + 1) * (size_t)nc + k]);
            }
            rows.EndRow();
        }
    }
    std::vector<int> sizes, offsets;
    internal::FarRowLayout(rows, &sizes, &offsets);
    using internal::ToReal;
    return new internal::OwnedLimitStencilTable<REAL>(
        rows.numColumns, sizes, offsets, rows.indices, ToReal<REAL>(rows.weights),
        ToReal<REAL>(der[0]), ToReal<REAL>(der[1]), ToReal<REAL>(der[2]), ToReal<REAL>(der[3]),
        ToReal<REAL>(der[4]));
}

template class LimitStencilTableFactoryReal<float>;
template class LimitStencilTableFactoryReal<double>;

}  // namespace far_polar
