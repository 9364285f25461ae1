//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Limits of face-varying channels at the face corners of a refined level:
// every level-L face is followed back to the ptex face (and fan sector) it
// came from, so each corner is located inside its own face and a seam's two
// sides are evaluated through their own face-varying patches.
//
#include "far_polar/fvarLimits.h"

#include "far_polar/error.h"
#include "far_polar/internal/polarPatchData.h"
#include "far_polar/internal/polarPatchLookup.h"
#include "far_polar/polarPatchMap.h"
#include "far_polar/refinePrimvars.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace far_polar {

namespace {

using internal::PolarPatchTableAccess;
using Point = std::array<double, 2>;

// Where a face of some level lies: in one ptex face (corners in ptex (u, v)),
// in fan sector `sector` of pole `pole` (corners in polar (r, tau), r = 0 the
// pole, tau in [sector, sector + 1]), or a non-quad control face (its corner c
// is the origin of ptex face ptex + c).
struct FaceLoc {
    enum Kind { Ptex, Fan, NonQuadRoot } kind = Ptex;
    int ptex = -1, pole = -1, sector = -1;
    std::vector<Point> c;
};

// The midpoint of edge (a, b): in polar coordinates a spoke's midpoint keeps
// the angle of its outer end (the pole has no angle).
Point mid(FaceLoc const& F, int a, int b) {
    Point const &A = F.c[a], &B = F.c[b];
    if (F.kind == FaceLoc::Fan) {
        if (A[0] == 0.0)
            return {0.5 * B[0], B[1]};
        if (B[0] == 0.0)
            return {0.5 * A[0], A[1]};
    }
    return {0.5 * (A[0] + B[0]), 0.5 * (A[1] + B[1])};
}

// The face point: of a fan triangle (pole, a, b) the new 1-link vertex at
// half a's radius and the middle angle; else the centroid.
Point centre(FaceLoc const& F) {
    int s = (int)F.c.size();
    if (F.kind == FaceLoc::Fan && s == 3) {
        int p = 0;
        while (F.c[p][0] != 0.0)
            ++p;
        Point const &A = F.c[(p + 1) % 3], &B = F.c[(p + 2) % 3];
        return {0.5 * A[0], 0.5 * (A[1] + B[1])};
    }
    Point x = {0, 0};
    for (Point const& q : F.c)
        x[0] += q[0] / s, x[1] += q[1] / s;
    return x;
}

// Level 0: fan triangles of a pole in polar coordinates of their sector,
// quads (the 1-2 quads too) in their own ptex (u, v), other faces as roots.
std::vector<FaceLoc> controlFaces(PolarRefiner const& refiner, PolarPatchTable const& table) {
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    auto const& regions = PolarPatchTableAccess::GetPtexRegions(table);
    std::vector<FaceLoc> faces(L0.GetNumFaces());
    int ptex = 0;
    for (int f = 0; f < L0.GetNumFaces(); ++f) {
        int s = L0.faceSizes[f];
        FaceLoc& F = faces[f];
        F.ptex = ptex;
        FAR_POLAR_CHECK(ptex + (s == 4 ? 1 : s) <= (int)regions.size(),
                        "ComputeFaceCornerLocations: the table is not of this refiner");
        if (s == 4) {
            F.c = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        } else if (regions[ptex].kind != 0 && L0.poleTriangle[f]) {
            F.kind = FaceLoc::Fan;
            F.pole = regions[ptex].pole;
            F.sector = regions[ptex].sector;
            PolarConfig const& cfg = L0.poles[F.pole];
            int h = F.sector, n = cfg.GetValence();
            for (int k = 0; k < s; ++k) {
                int v = L0.faceVertices[L0.faceOffsets[f] + k];
                F.c.push_back(v == cfg.pole       ? Point{0.0, h + 0.5}
                              : v == cfg.link1[h] ? Point{1.0, (double)h}
                                                  : Point{1.0, h + 1.0});
                FAR_POLAR_CHECK(v == cfg.pole || v == cfg.link1[h] || v == cfg.link1[(h + 1) % n],
                                "ComputeFaceCornerLocations: a fan triangle off its pole");
            }
        } else {
            F.kind = FaceLoc::NonQuadRoot;
            F.c.assign(s, {0, 0});
        }
        ptex += s == 4 ? 1 : s;
    }
    FAR_POLAR_CHECK(ptex == (int)regions.size(),
                    "ComputeFaceCornerLocations: the table is not of this refiner");
    return faces;
}

// The location of child corner k (vertex v) of parent P, the child sitting at
// the parent's corner `corner`, child corner `at`.
Point childCorner(FaceLoc const& P, int s, int corner, int at, int cs, int k, bool facePoint) {
    bool root = P.kind == FaceLoc::NonQuadRoot;
    if (k == at)
        return root ? Point{0, 0} : P.c[corner];
    if (facePoint)
        return root ? Point{1, 1} : centre(P);
    if (k == (at + 1) % cs)  // edge (corner, corner + 1)
        return root ? Point{1, 0} : mid(P, corner, (corner + 1) % s);
    return root ? Point{0, 1} : mid(P, (corner + s - 1) % s, corner);  // edge (corner - 1, corner)
}

// Level m's face locations -> level m + 1's (children follow their parents).
std::vector<FaceLoc> childFaces(PolarRefiner const& refiner, int m,
                                std::vector<FaceLoc> const& faces) {
    internal::PolarLevel const& cur = refiner.GetLevelData(m);
    internal::PolarLevel const& nxt = refiner.GetLevelData(m + 1);
    int Vm = cur.numVertices;
    std::vector<FaceLoc> next;
    next.reserve(nxt.GetNumFaces());
    int cf = 0;
    for (int f = 0; f < cur.GetNumFaces(); ++f) {
        int s = cur.faceSizes[f];
        int const* pv = &cur.faceVertices[cur.faceOffsets[f]];
        FaceLoc const& P = faces[f];
        int numChildren = s + (cur.poleTriangle[f] ? 1 : 0);
        for (int q = 0; q < numChildren; ++q, ++cf) {
            int cs = nxt.faceSizes[cf];
            int const* fv = &nxt.faceVertices[nxt.faceOffsets[cf]];
            int at = -1, corner = -1;  // the parent's corner this child sits at
            for (int k = 0; k < cs; ++k)
                for (int c = 0; c < s && fv[k] < Vm; ++c)
                    if (pv[c] == fv[k])
                        at = k, corner = c;
            FAR_POLAR_CHECK(at >= 0, "ComputeFaceCornerLocations: a child without its corner");
            FaceLoc C;
            C.kind = P.kind == FaceLoc::NonQuadRoot ? FaceLoc::Ptex : P.kind;
            C.ptex = P.kind == FaceLoc::NonQuadRoot ? P.ptex + corner : P.ptex;
            C.pole = P.pole;
            C.sector = P.sector;
            for (int k = 0; k < cs; ++k)
                C.c.push_back(childCorner(P, s, corner, at, cs, k, fv[k] == Vm + f));
            next.push_back(std::move(C));
        }
    }
    FAR_POLAR_CHECK(cf == nxt.GetNumFaces(),
                    "ComputeFaceCornerLocations: child faces do not follow their parents");
    return next;
}

// Polar (r, tau) of fan sector h -> ptex, inside that fan triangle's own ptex
// faces (PolarToPtex may give a spoke to the next sector's).
PtexLocation fanToPtex(PolarPatchTable const& table, int pole, int h, Point x) {
    internal::PolePatches const& pp = PolarPatchTableAccess::GetPolePatches(table)[pole];
    double r = std::min(std::max(x[0], 0.0), 1.0);
    double phi = std::min(std::max(x[1] - h, 0.0), 1.0);
    PtexLocation L;
    if (r >= 0.5) {
        L.face = pp.linkPtex[2 * h + (phi < 0.5 ? 0 : 1)];
        internal::PtexRegion const& R = PolarPatchTableAccess::GetPtexRegions(table)[L.face];
        double X[2] = {r - R.O[0], h + phi - R.O[1]};
        double aa = R.A[0] * R.A[0] + R.A[1] * R.A[1];
        L.u = (X[0] * R.A[0] + X[1] * R.A[1]) / aa;
        L.v = (X[0] * R.B[0] + X[1] * R.B[1]) / aa;
    } else {
        L.face = pp.cornerPtex[h];
        L.u = phi <= 0.5 ? 2.0 * r : 4.0 * r * (1.0 - phi);
        L.v = phi <= 0.5 ? 4.0 * r * phi : 2.0 * r;
    }
    L.u = std::min(std::max(L.u, 0.0), 1.0);
    L.v = std::min(std::max(L.v, 0.0), 1.0);
    return L;
}

}  // namespace

std::vector<PtexLocation> ComputeFaceCornerLocations(PolarRefiner const& refiner,
                                                     PolarPatchTable const& table, int level) {
    FAR_POLAR_CHECK(
        level >= 0 && level <= refiner.GetMaxLevel(),
        "ComputeFaceCornerLocations: refine to level " + std::to_string(level) + " first");
    FAR_POLAR_CHECK(table.GetNumControlVertices() == refiner.GetLevelData(0).numVertices,
                    "ComputeFaceCornerLocations: the table is not of this refiner");
    std::vector<FaceLoc> faces = controlFaces(refiner, table);
    for (int m = 0; m < level; ++m)
        faces = childFaces(refiner, m, faces);
    internal::PolarLevel const& L = refiner.GetLevelData(level);
    std::vector<PtexLocation> out(L.faceVertices.size());
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        FaceLoc const& F = faces[f];
        for (int k = 0; k < L.faceSizes[f]; ++k) {
            PtexLocation& x = out[L.faceOffsets[f] + k];
            if (F.kind == FaceLoc::Fan) {
                x = fanToPtex(table, F.pole, F.sector, F.c[k]);
            } else if (F.kind == FaceLoc::NonQuadRoot) {
                x.face = F.ptex + k;  // a control face's corner (level 0)
            } else {
                x.face = F.ptex;
                x.u = F.c[k][0];
                x.v = F.c[k][1];
            }
        }
    }
    return out;
}

std::vector<PtexLocation> ComputeFVarValueLocations(PolarRefiner const& refiner,
                                                    PolarPatchTable const& table, int level,
                                                    int channel) {
    FAR_POLAR_CHECK(
        channel >= 0 && channel < refiner.GetNumFVarChannels(),
        "ComputeFVarValueLocations: no face-varying channel " + std::to_string(channel));
    std::vector<PtexLocation> corners = ComputeFaceCornerLocations(refiner, table, level);
    internal::PolarLevel const& L = refiner.GetLevelData(level);
    internal::PolarFVarLevel const& C = L.fvar[channel];
    bool holes = L.faceHole.size() == (size_t)L.GetNumFaces();
    std::vector<PtexLocation> out(C.numValues);
    for (int f = 0; f < L.GetNumFaces(); ++f) {
        if (holes && L.faceHole[f])
            continue;
        for (int k = 0; k < L.faceSizes[f]; ++k) {
            int i = L.faceOffsets[f] + k;
            if (out[C.valueIndices[i]].face < 0)
                out[C.valueIndices[i]] = corners[i];
        }
    }
    return out;
}

std::vector<double> LimitFaceVarying(PolarRefiner const& refiner, PolarPatchTable const& table,
                                     int level, int channel) {
    FAR_POLAR_CHECK(channel >= 0 && channel < table.GetNumFVarChannels(),
                    "LimitFaceVarying: the table has no face-varying channel " +
                        std::to_string(channel) + " (PolarPatchTableOptions::generateFVarTables)");
    std::vector<PtexLocation> loc = ComputeFVarValueLocations(refiner, table, level, channel);
    std::vector<double> points =
        table.ComputeFVarPoints(RefineFaceVarying(refiner, channel, 0), channel);
    std::vector<double> out = RefineFaceVarying(refiner, channel, level);
    int w = table.GetFVarValueWidth(channel);
    PolarPatchMap map(table);
    for (size_t i = 0; i < loc.size(); ++i) {
        PolarPatchTable::PatchHandle h;
        double s, t;
        if (loc[i].face >= 0 &&
            internal::FindPatchST(map, loc[i].face, loc[i].u, loc[i].v, &h, &s, &t))
            table.EvaluateFaceVaryingAtPatchCoord(h, s, t, points, channel, &out[i * w]);
    }
    return out;
}

}  // namespace far_polar
