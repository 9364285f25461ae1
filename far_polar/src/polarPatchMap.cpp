//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// PolarPatchMap (ptex location -> patch), the polar parametrization of the
// pole regions, ptex locations of refined vertices, and the welded limit
// tessellation.
//
#include "far_polar/polarPatchMap.h"
#include "far_polar/limitTessellation.h"
#include "far_polar/patchSampling.h"

#include "far_polar/error.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/polarLimit.h"
#include "far_polar/primvarRefiner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace far_polar {

namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;
using internal::PolarPatchTableAccess;

PolarPatchMap::PolarPatchMap(PolarPatchTable const& table) : _table(table) {
    if (table.GetFarPatchTable())
        _farMap.reset(new Far::PatchMap(*table.GetFarPatchTable()));
}

PolarPatchMap::~PolarPatchMap() = default;

bool PtexToPolar(PolarPatchTable const& table, int ptexFace, double u, double v, int* pole,
                 double* r, double* tau) {
    auto const& regions = PolarPatchTableAccess::GetPtexRegions(table);
    if (ptexFace < 0 || ptexFace >= (int)regions.size() || regions[ptexFace].kind == 0)
        return false;
    internal::PtexRegion const& R = regions[ptexFace];
    *pole = R.pole;
    if (R.kind != 2) {  // affine (kind 1, and kind 3: Far's patches on a 1-2 quad)
        *r = R.O[0] + u * R.A[0] + v * R.B[0];
        *tau = R.O[1] + u * R.A[1] + v * R.B[1];
    } else if (u >= v) {
        *r = 0.5 * u;
        *tau = R.sector + (u > 0.0 ? 0.5 * v / u : 0.5);
    } else {
        *r = 0.5 * v;
        *tau = R.sector + 1.0 - 0.5 * u / v;
    }
    return true;
}

PtexLocation PolarToPtex(PolarPatchTable const& table, int pole, double r, double tau) {
    std::vector<internal::PolePatches> const& poles = PolarPatchTableAccess::GetPolePatches(table);
    if (pole < 0 || pole >= (int)poles.size())
        throw Error("PolarToPtex: no pole " + std::to_string(pole) + " (the table has " +
                    std::to_string(poles.size()) + ")");
    internal::PolePatches const& pp = poles[pole];
    int n = pp.valence;
    int h = std::min(std::max((int)std::floor(tau), 0), n - 1);
    double phi = tau - h;
    PtexLocation L;
    auto affine = [&](int ptex) {
        internal::PtexRegion const& R = PolarPatchTableAccess::GetPtexRegions(table)[ptex];
        double X[2] = {r - R.O[0], tau - R.O[1]};
        double aa = R.A[0] * R.A[0] + R.A[1] * R.A[1];
        L.face = ptex;
        L.u = (X[0] * R.A[0] + X[1] * R.A[1]) / aa;
        L.v = (X[0] * R.B[0] + X[1] * R.B[1]) / aa;
    };
    if (r >= 1.0) {
        affine(pp.quadPtex[h]);
    } else if (r >= 0.5) {
        affine(pp.linkPtex[2 * h + (phi < 0.5 ? 0 : 1)]);
    } else {
        L.face = pp.cornerPtex[h];
        if (phi <= 0.5) {
            L.u = 2.0 * r;
            L.v = 4.0 * r * phi;
        } else {
            L.v = 2.0 * r;
            L.u = 4.0 * r * (1.0 - phi);
        }
    }
    L.u = std::min(std::max(L.u, 0.0), 1.0);
    L.v = std::min(std::max(L.v, 0.0), 1.0);
    return L;
}

bool internal::FindPatchST(PolarPatchMap const& map, int ptexFace, double u, double v,
                           PolarPatchTable::PatchHandle* handle, double* s, double* t) {
    PolarPatchTable const& table = map._table;
    auto const& regions = PolarPatchTableAccess::GetPtexRegions(table);
    if (ptexFace < 0 || ptexFace >= (int)regions.size())
        return false;
    u = std::min(std::max(u, 0.0), 1.0);
    v = std::min(std::max(v, 0.0), 1.0);
    internal::PtexRegion const& R = regions[ptexFace];
    if (R.kind == 0 || R.kind == 3) {
        if (!map._farMap)
            return false;
        Far::PatchTable::PatchHandle const* h = map._farMap->FindPatch(ptexFace, u, v);
        if (!h)
            return false;
        *handle = *h;
        *s = u;
        *t = v;
        return true;
    }
    int pole;
    double r, tau;
    PtexToPolar(table, ptexFace, u, v, &pole, &r, &tau);
    internal::PolePatches const& pp = PolarPatchTableAccess::GetPolePatches(table)[pole];
    int D = table.GetPolarDepth();
    // The region's radii and angles, and the first level whose cells lie in it.
    double rlo, rhi, tlo, thi;
    int mlo;
    if (R.kind == 2) {
        rlo = 0.0, rhi = 0.5, mlo = std::min(3, D);
        tlo = R.sector, thi = R.sector + 1.0;
    } else {
        double r1 = R.O[0] + R.A[0] + R.B[0], t1 = R.O[1] + R.A[1] + R.B[1];
        rlo = std::min(R.O[0], r1), rhi = std::max(R.O[0], r1);
        tlo = std::min(R.O[1], t1), thi = std::max(R.O[1], t1);
        mlo = rlo >= 1.0 ? 1 : std::min(2, D);
    }
    double x = std::ldexp(r, D);
    int m = D;
    while (x >= 4.0 && m > mlo) {
        x *= 0.5;
        --m;
    }
    int kmin = std::max(pp.firstBand[m], (int)std::lround(std::ldexp(rlo, m)));
    int kmax = std::min(3, (int)std::lround(std::ldexp(rhi, m)) - 1);
    int k = std::min(std::max((int)std::floor(x), kmin), kmax);
    int N = pp.valence << m;
    double y = std::ldexp(tau, m);
    int jlo = (int)std::lround(std::ldexp(tlo, m)), jhi = (int)std::lround(std::ldexp(thi, m)) - 1;
    int j = std::min(std::max((int)std::floor(y), jlo), jhi);
    int patch = pp.firstPatch[m] + (k - pp.firstBand[m]) * N + j;
    *handle = table.GetPatchHandle(patch);
    if (R.kind == 2) {
        *s = std::min(std::max(x - k, 0.0), 1.0);
        *t = std::min(std::max(y - j, 0.0), 1.0);
    } else {
        *s = u;
        *t = v;
    }
    return true;
}

namespace {

// Where a face of some level lies: in one ptex face (corners in (u, v)), in the
// polar parametrization of a pole (corners in (r, tau), r = 0 the pole), or a
// non-quad face of the control mesh (corner c is the origin of ptex + c).
struct FaceLoc {
    int kind = 0;  // 0 ptex, 1 polar, 2 non-quad root
    int ptex = -1, pole = -1;
    std::vector<std::array<double, 2>> c;
};

std::array<double, 2> mid(FaceLoc const& F, int a, int b) {
    auto const &A = F.c[a], &B = F.c[b];
    if (F.kind == 1) {
        if (A[0] == 0.0)
            return {0.5 * B[0], B[1]};
        if (B[0] == 0.0)
            return {0.5 * A[0], A[1]};
    }
    return {0.5 * (A[0] + B[0]), 0.5 * (A[1] + B[1])};
}

std::array<double, 2> centre(FaceLoc const& F) {
    int s = (int)F.c.size();
    if (F.kind == 1 && s == 3) {  // fan triangle (pole, a, b)
        int p = 0;
        while (F.c[p][0] != 0.0)
            ++p;
        auto const &A = F.c[(p + 1) % 3], &B = F.c[(p + 2) % 3];
        return {0.5 * A[0], 0.5 * (A[1] + B[1])};
    }
    std::array<double, 2> x = {0, 0};
    for (auto const& q : F.c)
        x[0] += q[0] / s, x[1] += q[1] / s;
    return x;
}

}  // namespace

std::vector<PtexLocation> ComputeVertexLocations(PolarRefiner const& refiner,
                                                 PolarPatchTable const& table, int level) {
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(),
                    "ComputeVertexLocations: refine to the level first");
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    FAR_POLAR_CHECK(table.GetNumControlVertices() == L0.numVertices,
                    "ComputeVertexLocations: the table is not of this refiner");
    // Level 0.
    std::vector<FaceLoc> faces(L0.GetNumFaces());
    std::vector<int> polarOf(L0.GetNumFaces(), -1), sectorOf(L0.GetNumFaces(), -1);
    auto const& regions = PolarPatchTableAccess::GetPtexRegions(table);
    {
        int ptex = 0;
        size_t o = 0;
        for (int f = 0; f < L0.GetNumFaces(); ++f) {
            int s = L0.faceSizes[f];
            FaceLoc& F = faces[f];
            F.ptex = ptex;
            if (regions[ptex].kind != 0) {
                // A polar face: corners in (r, tau) of its pole and sector.
                F.kind = 1;
                F.pole = regions[ptex].pole;
                int h = regions[ptex].sector;
                PolarConfig const& cfg = L0.poles[F.pole];
                int n = cfg.GetValence();
                for (int k = 0; k < s; ++k) {
                    int v = L0.faceVertices[o + k];
                    std::array<double, 2> x;
                    if (v == cfg.pole)
                        x = {0.0, h + 0.5};
                    else if (v == cfg.link1[h])
                        x = {1.0, (double)h};
                    else if (v == cfg.link1[(h + 1) % n])
                        x = {1.0, h + 1.0};
                    else if (v == cfg.link2[h])
                        x = {2.0, (double)h};
                    else
                        x = {2.0, h + 1.0};
                    F.c.push_back(x);
                }
            } else if (s == 4) {
                F.kind = 0;
                F.c = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            } else {
                F.kind = 2;
                F.c.assign(s, {0, 0});
            }
            ptex += s == 4 ? 1 : s;
            o += s;
        }
    }
    for (int m = 0; m < level; ++m) {
        internal::PolarLevel const& cur = refiner.GetLevelData(m);
        internal::PolarLevel const& nxt = refiner.GetLevelData(m + 1);
        int Vm = cur.numVertices;
        std::vector<FaceLoc> next;
        next.reserve(nxt.GetNumFaces());
        size_t o = 0, on = 0;
        int cf = 0;
        for (int f = 0; f < cur.GetNumFaces(); ++f) {
            int s = cur.faceSizes[f];
            int numChildren = s + (cur.poleTriangle[f] ? 1 : 0);
            FaceLoc const& P = faces[f];
            for (int q = 0; q < numChildren; ++q, ++cf) {
                int cs = nxt.faceSizes[cf];
                int const* fv = &nxt.faceVertices[on];
                FaceLoc C;
                C.kind = P.kind == 2 ? 0 : P.kind;
                C.pole = P.pole;
                C.ptex = P.ptex;
                C.c.resize(cs);
                // corner of the parent this child sits at
                int at = -1, corner = -1;
                for (int k = 0; k < cs; ++k)
                    if (fv[k] < Vm) {
                        at = k;
                        for (int c = 0; c < s; ++c)
                            if (cur.faceVertices[o + c] == fv[k])
                                corner = c;
                    }
                FAR_POLAR_CHECK(at >= 0 && corner >= 0, "child face without its parent corner");
                if (P.kind == 2)
                    C.ptex = P.ptex + corner;
                for (int k = 0; k < cs; ++k) {
                    int v = fv[k];
                    std::array<double, 2>& x = C.c[k];
                    if (k == at) {
                        x = P.kind == 2 ? std::array<double, 2>{0, 0} : P.c[corner];
                    } else if (v == Vm + f) {
                        x = P.kind == 2 ? std::array<double, 2>{1, 1} : centre(P);
                    } else if (k == (at + 1) % cs) {  // edge (corner, corner+1)
                        x = P.kind == 2 ? std::array<double, 2>{1, 0}
                                        : mid(P, corner, (corner + 1) % s);
                    } else {  // edge (corner-1, corner)
                        x = P.kind == 2 ? std::array<double, 2>{0, 1}
                                        : mid(P, (corner + s - 1) % s, corner);
                    }
                }
                next.push_back(std::move(C));
                on += cs;
            }
            o += s;
        }
        FAR_POLAR_CHECK(cf == nxt.GetNumFaces(), "child faces do not follow their parents");
        faces.swap(next);
    }
    internal::PolarLevel const& L = refiner.GetLevelData(level);
    std::vector<PtexLocation> out(L.numVertices);
    std::vector<uint8_t> done(L.numVertices, 0);
    // Visible faces first: a vertex they share with a hole face (which has no
    // patches) is located in one of them.
    bool holes = L.faceHole.size() == (size_t)L.GetNumFaces() &&
                 std::find(L.faceHole.begin(), L.faceHole.end(), 1) != L.faceHole.end();
    for (int pass = 0; pass < (holes ? 2 : 1); ++pass) {
        size_t o = 0;
        for (int f = 0; f < L.GetNumFaces(); ++f) {
            int s = L.faceSizes[f];
            if (holes && (L.faceHole[f] != 0) != (pass == 1)) {
                o += s;
                continue;
            }
            FaceLoc const& F = faces[f];
            for (int k = 0; k < s; ++k) {
                int v = L.faceVertices[o + k];
                if (done[v])
                    continue;
                done[v] = 1;
                if (F.kind == 1) {
                    out[v] = PolarToPtex(table, F.pole, F.c[k][0], F.c[k][1]);
                } else if (F.kind == 2) {
                    out[v].face = F.ptex + k;
                    out[v].u = out[v].v = 0.0;
                } else {
                    out[v].face = F.ptex;
                    out[v].u = F.c[k][0];
                    out[v].v = F.c[k][1];
                }
            }
            o += s;
        }
    }
    return out;
}

void SamplePositionNormal(PolarPatchTable const& table, PolarPatchMap const& map,
                          std::vector<double> const& points, int face, double u, double v,
                          double* P, double* nrm) {
    PolarPatchTable::PatchHandle h;
    double s, t, Ds[3], Dt[3], Dss[3], Dst[3], Dtt[3];
    FAR_POLAR_CHECK(internal::FindPatchST(map, face, u, v, &h, &s, &t),
                    "no patch at a ptex location");
    table.EvaluateAtPatchCoord(h, s, t, points, P, Ds, Dt, Dss, Dst, Dtt);
    auto len = [](double const* x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); };
    // Where one tangent vanishes (the pole: t is the angle at r = 0), the
    // normal is the limit of Ds x Dt / r, i.e. Ds x Dst (or Dst x Dt).
    double const* a = Ds;
    double const* b = Dt;
    if (len(Dt) <= 1e-9 * len(Ds))
        b = Dst;
    else if (len(Ds) <= 1e-9 * len(Dt))
        a = Dst;
    double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    double l = len(n);
    for (int c = 0; c < 3; ++c)
        nrm[c] = l > 0.0 ? n[c] / l : 0.0;
}

void EvaluateVertexLimitsFromPatches(PolarRefiner const& refiner, PolarPatchTable const& table,
                                     int level, std::vector<double> const& controlPositions,
                                     std::vector<double>* positions, std::vector<double>* normals) {
    std::vector<PtexLocation> loc = ComputeVertexLocations(refiner, table, level);
    std::vector<double> points = table.ComputePoints(controlPositions);
    PolarPatchMap map(table);
    positions->assign(3 * loc.size(), 0.0);
    normals->assign(3 * loc.size(), 0.0);
    std::vector<int> noSurface;  // vertices of hole faces only: no patch
    for (size_t v = 0; v < loc.size(); ++v) {
        PolarPatchTable::PatchHandle h;
        double s, t;
        if (!internal::FindPatchST(map, loc[v].face, loc[v].u, loc[v].v, &h, &s, &t)) {
            noSurface.push_back((int)v);
            continue;
        }
        SamplePositionNormal(table, map, points, loc[v].face, loc[v].u, loc[v].v,
                             &(*positions)[3 * v], &(*normals)[3 * v]);
    }
    if (noSurface.empty())
        return;
    // Those get the vertex limits of CreateLimitRows (Far's limit masks there),
    // as --limit-from stencils gives them.
    VertexLimits lim = EvaluateLimits(CreateLimitRows(refiner, level),
                                      RefineExtended(refiner, controlPositions, level));
    for (int v : noSurface)
        for (int c = 0; c < 3; ++c) {
            (*positions)[3 * (size_t)v + c] = lim.position[3 * (size_t)v + c];
            (*normals)[3 * (size_t)v + c] = lim.normal[3 * (size_t)v + c];
        }
}

LimitTessellation TessellateLimit(PolarRefiner const& refiner, PolarPatchTable const& table,
                                  std::vector<double> const& points, int N) {
    FAR_POLAR_CHECK(N >= 1 && N <= 1024, "TessellateLimit: N outside 1..1024");
    FAR_POLAR_CHECK(points.size() == 3 * (size_t)table.GetNumPoints(),
                    "TessellateLimit: expected GetNumPoints() points (ComputePoints)");
    PolarPatchMap map(table);
    LimitTessellation T;
    // Weld by position: shared edges are evaluated from both sides and agree
    // to rounding (continuity), so a grid of cells 1e-9 of the size merges them.
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int v = 0; v < table.GetNumControlVertices(); ++v)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], points[3 * v + c]);
            hi[c] = std::max(hi[c], points[3 * v + c]);
        }
    double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                            (hi[2] - lo[2]) * (hi[2] - lo[2]));
    double cell = std::max(diag, 1e-300) * 1e-8;
    struct KeyHash {
        size_t operator()(std::array<int64_t, 3> const& k) const {
            return (size_t)(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
        }
    };
    std::unordered_map<std::array<int64_t, 3>, int, KeyHash> grid;
    auto weld = [&](double const* x, double const* nrm) {
        int64_t k[3];
        for (int c = 0; c < 3; ++c)
            k[c] = (int64_t)std::floor((x[c] - lo[c]) / cell);
        for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b)
                for (int d = -1; d <= 1; ++d) {
                    auto it = grid.find({k[0] + a, k[1] + b, k[2] + d});
                    if (it == grid.end())
                        continue;
                    double const* y = &T.positions[3 * (size_t)it->second];
                    double dd = 0;
                    for (int c = 0; c < 3; ++c)
                        dd = std::max(dd, std::fabs(x[c] - y[c]));
                    if (dd <= cell)
                        return it->second;
                }
        int id = (int)(T.positions.size() / 3);
        T.positions.insert(T.positions.end(), x, x + 3);
        T.normals.insert(T.normals.end(), nrm, nrm + 3);
        grid[{k[0], k[1], k[2]}] = id;
        return id;
    };
    auto sample = [&](int face, double u, double v, double* P, double* nrm) {
        SamplePositionNormal(table, map, points, face, u, v, P, nrm);
    };
    // Rates: a sub-face of a non-quad spans half of its face's edges, so it
    // gets half the segments of a quad (N rounded up to even): the samples of
    // every shared edge then coincide from both sides.
    int Nq = N + (N & 1), Ns = Nq / 2;
    std::vector<int> rate;
    {
        internal::PolarLevel const& L0 = refiner.GetLevelData(0);
        for (int s : L0.faceSizes) {
            if (s == 4)
                rate.push_back(Nq);
            else
                rate.insert(rate.end(), s, Ns);
        }
        FAR_POLAR_CHECK((int)rate.size() == table.GetNumPtexFaces(),
                        "TessellateLimit: the table is not of this refiner");
    }
    std::vector<int> ids;
    for (int face = 0; face < table.GetNumPtexFaces(); ++face) {
        int R = rate[face];
        PolarPatchTable::PatchHandle h;
        double s, t;
        if (!internal::FindPatchST(map, face, 0.5, 0.5, &h, &s, &t))
            continue;  // a hole face: Far makes no patches there, no surface
        ids.assign((R + 1) * (R + 1), -1);
        for (int i = 0; i <= R; ++i)
            for (int l = 0; l <= R; ++l) {
                double P[3], nrm[3];
                sample(face, (double)l / R, (double)i / R, P, nrm);
                ids[i * (R + 1) + l] = weld(P, nrm);
            }
        for (int i = 0; i < R; ++i)
            for (int l = 0; l < R; ++l) {
                int a = ids[i * (R + 1) + l], b = ids[i * (R + 1) + l + 1];
                int c = ids[(i + 1) * (R + 1) + l + 1], d = ids[(i + 1) * (R + 1) + l];
                T.quads.insert(T.quads.end(), {a, b, c, d});
            }
    }
    return T;
}

}  // namespace far_polar
