//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Polar detection (see polarDetection.h): each candidate is examined in four
// steps (the pole, the fan, the 1-link, the 2-link); the first failed check
// is its reason.
//
#include "polarDetection.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace far_polar {
namespace internal {

namespace {

std::string str(int i) {
    return std::to_string(i);
}

bool hasDuplicates(std::vector<int> s) {
    std::sort(s.begin(), s.end());
    return std::adjacent_find(s.begin(), s.end()) != s.end();
}

/// The pole itself: manifold, interior, valence, no corner tag.
std::string examinePole(Far::TopologyLevel const& L, int v, int minValence) {
    int n = L.GetVertexFaces(v).size();
    if (L.IsVertexNonManifold(v))
        return "pole vertex is non-manifold";
    if (L.IsVertexBoundary(v))
        return "pole is on a boundary";
    if (n < minValence)
        return "valence " + str(n) + " is below the minimum polar valence " + str(minValence);
    if (L.GetVertexSharpness(v) > 0.0f)
        return "corner tag on the pole";
    for (int f : L.GetVertexFaces(v))
        if (L.IsFaceHole(f))
            return "a hole face is in the fan";
    return std::string();
}

/// Orders the fan by the winding of its triangles (pole, a, b): a -> b, into
/// cfg.link1 and cfg.fanFaces; checks that it closes, visits each 1-link
/// vertex once and carries no crease tag.
std::string orderFan(Far::TopologyLevel const& L, int v, PolarConfig& cfg) {
    auto vFaces = L.GetVertexFaces(v);
    int n = vFaces.size();
    std::vector<std::pair<int, int>> arcs;  // (a, b) per face
    arcs.reserve(n);
    for (int i = 0; i < n; ++i) {
        auto fv = L.GetFaceVertices(vFaces[i]);
        int k = 0;
        while (fv[k] != v)
            ++k;
        arcs.push_back({fv[(k + 1) % 3], fv[(k + 2) % 3]});
    }
    std::unordered_map<int, int> arcFrom;  // a -> the triangle (pole, a, b)
    arcFrom.reserve(2 * n);
    for (int i = 0; i < n; ++i)
        arcFrom.emplace(arcs[i].first, i);
    cfg = PolarConfig();
    cfg.pole = v;
    int cur = arcs[0].first, face = 0;
    for (int step = 0; step < n; ++step) {
        cfg.link1.push_back(cur);
        cfg.fanFaces.push_back(vFaces[face]);
        int nxt = arcs[face].second;
        auto it = arcFrom.find(nxt);
        int found = it == arcFrom.end() ? -1 : it->second;
        if (step + 1 < n) {
            if (found < 0)
                return "fan around the pole does not close";
            cur = nxt;
            face = found;
        } else if (nxt != cfg.link1[0]) {
            return "fan around the pole does not close";
        }
    }
    if (hasDuplicates(cfg.link1))
        return "1-link visits a vertex twice";
    for (int e : L.GetVertexEdges(v))
        if (L.GetEdgeSharpness(e) > 0.0f)
            return "crease tag on a fan edge";
    return std::string();
}

/// The 1-link: 4-valent, two fan triangles and two quads, smooth; fills
/// cfg.link2 with each 1-link vertex's radial neighbour.
std::string examineLink1(Far::TopologyLevel const& L, PolarConfig& cfg) {
    int n = cfg.GetValence(), v = cfg.pole;
    cfg.link2.assign(n, -1);
    for (int h = 0; h < n; ++h) {
        int q = cfg.link1[h], prev = cfg.link1[(h + n - 1) % n], next = cfg.link1[(h + 1) % n];
        auto qFaces = L.GetVertexFaces(q);
        auto qEdges = L.GetVertexEdges(q);
        if (L.IsVertexNonManifold(q))
            return "1-link vertex " + str(q) + " is non-manifold";
        if (L.IsVertexBoundary(q))
            return "1-link vertex " + str(q) + " is on a boundary";
        if (qEdges.size() != 4)
            return "1-link vertex " + str(q) + " has valence " + str(qEdges.size()) + " (4 needed)";
        int tris = 0, quads = 0;
        for (int f : qFaces) {
            int s = L.GetFaceVertices(f).size();
            tris += s == 3;
            quads += s == 4;
        }
        if (tris != 2 || quads != 2)
            return "1-link vertex " + str(q) +
                   " is not surrounded by two fan triangles and two quads";
        for (int f : qFaces)
            if (L.IsFaceHole(f))
                return "a hole face touches 1-link vertex " + str(q);
        if (L.GetVertexSharpness(q) > 0.0f)
            return "corner tag on 1-link vertex " + str(q);
        for (int e : qEdges) {
            if (L.GetEdgeSharpness(e) > 0.0f)
                return "crease tag on an edge of 1-link vertex " + str(q);
            auto ev = L.GetEdgeVertices(e);
            int o = ev[0] == q ? ev[1] : ev[0];
            if (o != v && o != prev && o != next)
                cfg.link2[h] = o;
        }
        if (cfg.link2[h] < 0)
            return "1-link vertex " + str(q) + " has no radial edge";
    }
    return std::string();
}

/// The 2-link: each rim edge's quad is (q_1h, q_1h+1, q_2h+1, q_2h), and the
/// loop is simple and apart from links 0-1.
std::string examineLink2(Far::TopologyLevel const& L, PolarConfig const& cfg) {
    int n = cfg.GetValence();
    for (int h = 0; h < n; ++h) {
        int a = cfg.link1[h], b = cfg.link1[(h + 1) % n];
        int c = cfg.link2[(h + 1) % n], d = cfg.link2[h];
        int e = L.FindEdge(a, b);
        bool ok = false;
        for (int f : L.GetEdgeFaces(e)) {
            auto fv = L.GetFaceVertices(f);
            if (fv.size() != 4)
                continue;
            std::unordered_set<int> s(fv.begin(), fv.end());
            ok |= s.count(a) && s.count(b) && s.count(c) && s.count(d);
        }
        if (!ok)
            return "2-link does not close into a loop of quads";
        if (L.IsVertexNonManifold(d))
            return "2-link vertex " + str(d) + " is non-manifold";
    }
    std::vector<int> all(cfg.link2);
    std::sort(all.begin(), all.end());
    if (std::adjacent_find(all.begin(), all.end()) != all.end())
        return "2-link visits a vertex twice";
    for (int q : cfg.link1)
        if (std::binary_search(all.begin(), all.end(), q))
            return "2-link meets the 1-link";
    if (std::binary_search(all.begin(), all.end(), cfg.pole))
        return "2-link meets the pole";
    return std::string();
}

// Fills cfg and returns "" when v is the pole of a polar configuration, else
// the reason it is not.
std::string examineCandidate(Far::TopologyLevel const& L, int v, int minValence, PolarConfig& cfg) {
    std::string reason = examinePole(L, v, minValence);
    if (reason.empty())
        reason = orderFan(L, v, cfg);
    if (reason.empty())
        reason = examineLink1(L, cfg);
    if (reason.empty())
        reason = examineLink2(L, cfg);
    return reason;
}

/// Vertices already used by accepted configurations: links 0-1 and 0-2.
struct Occupancy {
    std::vector<uint8_t> inLinks01, inLinks012;
    std::vector<int> ownerOf;
    explicit Occupancy(int nv) : inLinks01(nv, 0), inLinks012(nv, 0), ownerOf(nv, -1) {}

    std::string overlap(PolarConfig const& cfg) const {
        std::vector<int> l01(cfg.link1);
        l01.push_back(cfg.pole);
        for (int q : l01)
            if (inLinks012[q])
                return "its links 0-1 overlap the configuration of pole " + str(ownerOf[q]);
        for (int q : cfg.link2)
            if (inLinks01[q])
                return "its 2-link overlaps links 0-1 of pole " + str(ownerOf[q]);
        return std::string();
    }
    void take(PolarConfig const& cfg) {
        int v = cfg.pole;
        inLinks01[v] = inLinks012[v] = 1;
        ownerOf[v] = v;
        for (int q : cfg.link1)
            inLinks01[q] = inLinks012[q] = 1, ownerOf[q] = v;
        for (int q : cfg.link2)
            inLinks012[q] = 1, ownerOf[q] = v;
    }
};

bool allTriangles(Far::TopologyLevel const& L, int v) {
    for (int f : L.GetVertexFaces(v))
        if (L.GetFaceVertices(f).size() != 3)
            return false;
    return true;
}

}  // namespace

std::string ExamineFan(Far::TopologyLevel const& L, int v, int minValence, PolarConfig& cfg) {
    std::string reason = examinePole(L, v, minValence);
    if (reason.empty())
        reason = orderFan(L, v, cfg);
    return reason;
}

std::string DescribeNonManifold(Far::TopologyLevel const& L) {
    int edges = 0, vertices = 0;
    for (int e = 0; e < L.GetNumEdges(); ++e)
        edges += L.IsEdgeNonManifold(e);
    for (int v = 0; v < L.GetNumVertices(); ++v)
        vertices += L.IsVertexNonManifold(v);
    std::string what;
    if (edges)
        what = str(edges) + " non-manifold edge" + (edges == 1 ? "" : "s");
    if (vertices)
        what += (what.empty() ? "" : " and ") + str(vertices) + " non-manifold vert" +
                (vertices == 1 ? "ex" : "ices");
    if (what.empty())
        return what;
    return what + " (refined as OpenSubdiv Far refines them, never polar)";
}

DetectionResult DetectPoles(Far::TopologyLevel const& L, int minValence, bool keepConfigurations) {
    DetectionResult out;
    Occupancy taken(L.GetNumVertices());
    for (int v = 0; v < L.GetNumVertices(); ++v) {
        auto vFaces = L.GetVertexFaces(v);
        if (vFaces.size() == 0 || !allTriangles(L, v))
            continue;
        PoleCandidate cand;
        cand.vertex = v;
        cand.valence = vFaces.size();
        PolarConfig cfg;
        cand.reason = examineCandidate(L, v, minValence, cfg);
        if (cand.reason.empty())
            cand.reason = taken.overlap(cfg);
        if (cand.reason.empty()) {
            taken.take(cfg);
            if (keepConfigurations) {
                cand.poleIndex = (int)out.poles.size();
                out.poles.push_back(std::move(cfg));
            }
            cand.accepted = true;
        }
        out.candidates.push_back(std::move(cand));
    }
    return out;
}

}  // namespace internal

std::string DescribeNonManifold(PolarRefiner const& refiner) {
    return internal::DescribeNonManifold(internal::RefinerAccess::BaseRefiner(refiner).GetLevel(0));
}

}  // namespace far_polar
