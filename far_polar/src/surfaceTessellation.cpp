//
// far_polar -- the limit surface tessellated face by face with
// Bfr::Tessellation on PolarSurfaceFactory's surfaces, welded exactly
// (far_polar/surfaceTessellation.h).
//
#include "far_polar/surfaceTessellation.h"

#include "far_polar/error.h"
#include "far_polar/polarSurfaceFactory.h"

#include <opensubdiv/bfr/tessellation.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <array>
#include <cmath>
#include <vector>

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;

/// The control mesh's topology around one face, as the welding keys need it:
/// per corner its key (vertex or face-varying value), per edge its index
/// (-1: an edge whose two ends are one vertex, not welded), whether the face
/// runs along it from its first vertex, and the keys at its first and second
/// vertex (face-varying: a seam changes them).
struct FaceKeys {
    std::vector<int> corner, edge, tagFirst, tagSecond;
    std::vector<bool> forward;
};

/// Point ids keyed exactly: control vertex -> id, (edge, index along the
/// edge from its first vertex, end tags) -> id; interior points are new.
class ExactWeld {
public:
    ExactWeld(int numCorners, int numEdges, int rate)
        : _corner((size_t)numCorners, -1), _edge((size_t)numEdges), _rate(rate) {}

    /// Ids of the \p numCoords coordinates of a face's Bfr::Tessellation
    /// (boundary first: corner i, then the rate - 1 points of edge i); the
    /// coordinate indices whose ids are new go to \p fresh.
    void Assign(FaceKeys const& k, int numCoords, std::vector<int>& ids, std::vector<int>& fresh) {
        int n = (int)k.corner.size(), R = _rate;
        ids.assign((size_t)numCoords, -1);
        fresh.clear();
        for (int i = 0; i < n; ++i) {
            int& c = _corner[(size_t)k.corner[i]];
            if (c < 0)
                c = _next++, fresh.push_back(i * R);
            ids[(size_t)i * R] = c;
            int start = edgeStart(k, i, fresh);
            for (int j = 1; j < R; ++j)
                ids[(size_t)i * R + j] = start + (k.forward[i] ? j : R - j) - 1;
        }
        for (int b = n * R; b < numCoords; ++b)
            ids[(size_t)b] = _next++, fresh.push_back(b);
    }
    int Count() const { return _next; }

private:
    /// First id of edge i's block of rate - 1 points (allocated when new).
    int edgeStart(FaceKeys const& k, int i, std::vector<int>& fresh) {
        int R = _rate;
        auto allocate = [&]() {
            int start = _next;
            _next += R - 1;
            for (int j = 1; j < R; ++j)
                fresh.push_back(i * R + j);
            return start;
        };
        if (R < 2)
            return 0;
        if (k.edge[i] < 0)
            return allocate();
        auto& blocks = _edge[(size_t)k.edge[i]];
        for (std::array<int, 3> const& b : blocks)
            if (b[0] == k.tagFirst[i] && b[1] == k.tagSecond[i])
                return b[2];
        int start = allocate();
        blocks.push_back({k.tagFirst[i], k.tagSecond[i], start});
        return start;
    }

    std::vector<int> _corner;
    std::vector<std::vector<std::array<int, 3>>> _edge;
    int _rate, _next = 0;
};

/// The welding keys of face \p f: corners keyed by \p cornerKey (vertex
/// indices or face-varying value indices, one per face-vertex).
FaceKeys MakeFaceKeys(Far::TopologyLevel const& L, int f, Far::ConstIndexArray cornerKey) {
    Far::ConstIndexArray fv = L.GetFaceVertices(f), fe = L.GetFaceEdges(f);
    int n = fv.size();
    FaceKeys k;
    for (int i = 0; i < n; ++i) {
        Far::ConstIndexArray ev = L.GetEdgeVertices(fe[i]);
        bool forward = fv[i] == ev[0];
        int a = cornerKey[i], b = cornerKey[(i + 1) % n];
        k.corner.push_back(a);
        k.edge.push_back(ev[0] == ev[1] ? -1 : fe[i]);
        k.forward.push_back(forward);
        k.tagFirst.push_back(forward ? a : b);
        k.tagSecond.push_back(forward ? b : a);
    }
    return k;
}

void Normalize(double const* Du, double const* Dv, double* n) {
    n[0] = Du[1] * Dv[2] - Du[2] * Dv[1];
    n[1] = Du[2] * Dv[0] - Du[0] * Dv[2];
    n[2] = Du[0] * Dv[1] - Du[1] * Dv[0];
    double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int c = 0; c < 3; ++c)
        n[c] = l > 0.0 && std::isfinite(l) ? n[c] / l : 0.0;
}

/// Positions (and normals) of the fresh coordinates of one face.
void EvaluatePoints(Surface<double> const& s, std::vector<double> const& patch,
                    std::vector<double> const& uv, std::vector<int> const& ids,
                    std::vector<int> const& fresh, SurfaceTessellation& T) {
    for (int b : fresh) {
        double P[3], Du[3], Dv[3], N[3];
        s.Evaluate(&uv[2 * (size_t)b], patch.data(), 3, P, Du, Dv);
        Normalize(Du, Dv, N);
        if (N[0] == 0.0 && N[1] == 0.0 && N[2] == 0.0) {
            // Degenerate derivatives: the normal a little towards the face's centre.
            double c[2], q[2], Q[3];
            s.GetParameterization().GetCenterCoord(c);
            for (int d = 0; d < 2; ++d)
                q[d] = uv[2 * (size_t)b + d] + 1e-7 * (c[d] - uv[2 * (size_t)b + d]);
            s.Evaluate(q, patch.data(), 3, Q, Du, Dv);
            Normalize(Du, Dv, N);
        }
        size_t id = (size_t)ids[(size_t)b];
        for (int c = 0; c < 3; ++c) {
            T.positions[3 * id + c] = P[c];
            T.normals[3 * id + c] = N[c];
        }
    }
}

/// Texture coordinates of the fresh coordinates of one face, from any
/// surface with Bfr's interface (ours off the poles, Bfr's at them).
template <class SURFACE>
void EvaluateUVs(SURFACE const& s, FVarChannel const& ch, std::vector<double> const& uv,
                 std::vector<int> const& ids, std::vector<int> const& fresh,
                 SurfaceTessellation& T) {
    std::vector<double> patch(2 * (size_t)s.GetNumPatchPoints());
    s.PreparePatchPoints(ch.values.data(), typename SURFACE::PointDescriptor(2, ch.width),
                         patch.data(), typename SURFACE::PointDescriptor(2));
    for (int b : fresh) {
        double P[2];
        s.Evaluate(&uv[2 * (size_t)b], patch.data(), typename SURFACE::PointDescriptor(2), P);
        T.uvs[2 * (size_t)ids[(size_t)b]] = P[0];
        T.uvs[2 * (size_t)ids[(size_t)b] + 1] = P[1];
    }
}

/// Level 0's mesh: the prepared cage with a pole preparation, else the control mesh.
ControlMesh const& LevelZeroMesh(PolarRefiner const& refiner) {
    PreparedCage const* prep = refiner.GetPreparation();
    return prep ? prep->mesh : refiner.GetControlMesh();
}

/// The channel to evaluate, or -1.
int UsableChannel(PolarRefiner const& refiner, int channel) {
    ControlMesh const& m = LevelZeroMesh(refiner);
    if (channel < 0 || channel >= (int)m.fvarChannels.size())
        return -1;
    FVarChannel const& ch = m.fvarChannels[(size_t)channel];
    bool ok = ch.width >= 2 && ch.values.size() >= (size_t)ch.width * ch.numValues;
    return ok ? channel : -1;
}

/// The state of one tessellation: factory, welds and scratch arrays.
struct Tessellator {
    PolarRefiner const& refiner;
    std::vector<double> const& control;
    SurfaceTessellationOptions const& options;
    Far::TopologyLevel const& L;
    PolarSurfaceFactory factory;
    int channel, R;
    ExactWeld points, uvWeld;
    SurfaceTessellation T;
    Surface<double> surface, fvar;
    std::vector<double> patch, uv;
    std::vector<int> ids, uvIds, fresh, facets;

    Tessellator(PolarRefiner const& r, std::vector<double> const& x,
                SurfaceTessellationOptions const& o)
        : refiner(r),
          control(x),
          options(o),
          L(r.GetBaseFarRefiner().GetLevel(0)),
          factory(r),
          channel(UsableChannel(r, o.uvChannel)),
          R(o.rate + (o.rate & 1)),
          points(L.GetNumVertices(), L.GetNumEdges(), R),
          uvWeld(channel < 0 ? 0 : L.GetNumFVarValues(channel), L.GetNumEdges(), R) {
        T.rate = R;
    }

    void Face(int f) {
        if (!factory.FaceHasLimitSurface(f))
            return;  // a hole: no limit surface
        Bfr::Parameterization param = factory.GetFaceParameterization(f);
        FAR_POLAR_CHECK(factory.InitVertexSurface(f, &surface),
                        "TessellateSurfaces: no surface for a face");
        patch.resize(3 * (size_t)surface.GetNumPatchPoints());
        surface.PreparePatchPoints(control.data(), 3, patch.data(), 3);
        T.numPatchFaces += factory.IsFaceFromFarPatches(f) ? 1 : 0;
        Bfr::Tessellation tess(param, R,
                               Bfr::Tessellation::Options().SetFacetSize(4).PreserveQuads(true));
        uv.resize(2 * (size_t)tess.GetNumCoords());
        tess.GetCoords(uv.data());
        FAR_POLAR_CHECK(tess.GetNumBoundaryCoords() == R * param.GetFaceSize(),
                        "TessellateSurfaces: unexpected Bfr boundary layout");
        points.Assign(MakeFaceKeys(L, f, L.GetFaceVertices(f)), tess.GetNumCoords(), ids, fresh);
        T.positions.resize(3 * (size_t)points.Count());
        T.normals.resize(3 * (size_t)points.Count());
        EvaluatePoints(surface, patch, uv, ids, fresh, T);
        if (channel >= 0)
            FaceUVs(f, tess.GetNumCoords());
        facets.resize((size_t)tess.GetFacetSize() * tess.GetNumFacets());
        tess.GetFacets(facets.data());
        for (size_t q = 0; q < facets.size(); q += (size_t)tess.GetFacetSize()) {
            int size = 0;
            for (int k = 0; k < tess.GetFacetSize(); ++k) {
                int c = facets[q + k];
                if (c < 0)
                    continue;
                ++size;
                T.faceVertices.push_back(ids[(size_t)c]);
                if (channel >= 0)
                    T.faceUVs.push_back(uvIds[(size_t)c]);
            }
            T.faceSizes.push_back(size);
            T.controlFace.push_back(f);
        }
    }

    void FaceUVs(int f, int numCoords) {
        FVarChannel const& ch = LevelZeroMesh(refiner).fvarChannels[(size_t)channel];
        Far::ConstIndexArray values = L.GetFaceFVarValues(f, channel);
        uvWeld.Assign(MakeFaceKeys(L, f, values), numCoords, uvIds, fresh);
        T.uvs.resize(2 * (size_t)uvWeld.Count());
        FAR_POLAR_CHECK(factory.InitFaceVaryingSurface(f, &fvar, channel),
                        "TessellateSurfaces: no face-varying surface for a face");
        EvaluateUVs(fvar, ch, uv, uvIds, fresh, T);
        T.numPolarUVFaces += fvar.IsPolar() ? 1 : 0;
    }
};

}  // namespace

SurfaceTessellation TessellateSurfaces(PolarRefiner const& refiner,
                                       std::vector<double> const& controlPositions,
                                       SurfaceTessellationOptions const& options) {
    FAR_POLAR_CHECK(options.rate >= 1 && options.rate <= 1024,
                    "TessellateSurfaces: rate outside 1..1024");
    FAR_POLAR_CHECK(controlPositions.size() == 3 * (size_t)refiner.GetNumControlVertices(),
                    "TessellateSurfaces: expected 3 coordinates per control vertex");
    std::vector<double> level0 = PrepareControlPoints(refiner, controlPositions);
    Tessellator t(refiner, level0, options);
    for (int f = 0; f < t.factory.GetNumFaces(); ++f)
        t.Face(f);
    if (!options.normals)
        t.T.normals.clear();
    return std::move(t.T);
}

}  // namespace far_polar
