//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// The refinement report (far_polar/report.h).
//
#include "far_polar/report.h"

#include "far_polar/error.h"
#include "far_polar/internal/polarLevel.h"
#include "far_polar/polarLimit.h"

#include <cmath>
#include <cstdio>

namespace far_polar {

namespace {

std::string jsonString(std::string const& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if ((unsigned char)c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string num(double x) {
    if (!std::isfinite(x))
        return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

std::string vec(std::array<double, 3> const& v) {
    return "[" + num(v[0]) + "," + num(v[1]) + "," + num(v[2]) + "]";
}

std::string ints(std::vector<int> const& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i)
        s += (i ? "," : "") + std::to_string(v[i]);
    return s + "]";
}

void addChannels(PolarRefiner const& refiner, int level, PolarReport& r) {
    ControlMesh const& mesh = refiner.GetControlMesh();
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    for (int c = 0; c < refiner.GetNumFVarChannels(); ++c) {
        PolarReport::FVarChannel ch;
        ch.name = mesh.fvarChannels[(size_t)c].name;
        ch.width = mesh.fvarChannels[(size_t)c].width;
        ch.fvarInterpolation = mesh.sdcOptions.GetFVarLinearInterpolation();
        for (int m = 0; m <= level; ++m)
            ch.values.push_back(refiner.GetLevelData(m).fvar[(size_t)c].numValues);
        std::vector<int> const& config = L0.fvar[(size_t)c].poleConfig;
        for (size_t p = 0; p < L0.poles.size(); ++p)
            if (p < config.size() && config[p] >= 0)
                ch.continuousPoles.push_back(L0.poles[p].pole);
        r.fvarChannels.push_back(std::move(ch));
    }
}

std::string spotsJson(std::vector<PoleSpot> const& spots) {
    if (spots.empty())
        return std::string();
    std::string s = ",\"spots\":[";
    for (size_t i = 0; i < spots.size(); ++i) {
        PoleSpot const& p = spots[i];
        std::string edits;
        for (size_t e = 0; e < p.edits.size(); ++e)
            edits += (e ? "," : "") + jsonString(p.edits[e]);
        s += std::string(i ? "," : "") + "{\"kind\":" + jsonString(PoleSpotKindName(p.kind)) +
             ",\"face\":" + std::to_string(p.face) + ",\"vertex\":" + std::to_string(p.vertex) +
             ",\"valence\":" + std::to_string(p.valence) + ",\"reason\":" + jsonString(p.reason) +
             ",\"remedy\":" + jsonString(p.remedy) + ",\"edits\":[" + edits +
             "],\"polar\":" + (p.polar ? "true" : "false") +
             ",\"remaining\":" + jsonString(p.remaining) + "}";
    }
    return s + "]";
}

}  // namespace

PolarReport CreatePolarReport(PolarRefiner const& refiner, int level) {
    return CreatePolarReport(refiner, level, refiner.GetControlMesh().positions);
}

PolarReport CreatePolarReport(PolarRefiner const& refiner, int level,
                              std::vector<double> const& controlPositions) {
    if (level < 0 || level > refiner.GetMaxLevel())
        throw Error("report: level " + std::to_string(level) +
                    " is not refined (refined to level " + std::to_string(refiner.GetMaxLevel()) +
                    ")");
    PolarReport r;
    std::vector<PoleJet> jets = ComputePoleJets(refiner, controlPositions);
    internal::PolarLevel const& L0 = refiner.GetLevelData(0);
    for (size_t p = 0; p < jets.size(); ++p) {
        PolarReport::Pole pole;
        pole.vertex = L0.poles[p].pole;
        pole.valence = L0.poles[p].GetValence();
        pole.limit = jets[p].limit;
        pole.normal = jets[p].normal;
        pole.gaussian = jets[p].gaussian;
        pole.mean = jets[p].mean;
        r.poles.push_back(pole);
    }
    for (PoleCandidate const& c : refiner.GetCandidates())
        if (!c.accepted)
            r.rejected.push_back(PolarReport::Rejection{c.vertex, c.reason});
    internal::PolarLevel const& L = refiner.GetLevelData(level);
    std::vector<int> visibleSizes, visibleVertices;  // hole faces left out
    GetVisibleFaces(L, visibleSizes, visibleVertices);
    r.level = level;
    r.vertices = L.numVertices;
    r.faces = (int)visibleSizes.size();
    addChannels(refiner, level, r);
    r.spots = ReportPoleSpots(refiner);
    return r;
}

std::string ToJson(PolarReport const& r) {
    std::string s = "{\"poles\":[";
    for (size_t p = 0; p < r.poles.size(); ++p) {
        PolarReport::Pole const& j = r.poles[p];
        s += (p ? "," : "") + std::string("{\"vertex\":") + std::to_string(j.vertex) +
             ",\"valence\":" + std::to_string(j.valence) + ",\"limit\":" + vec(j.limit) +
             ",\"normal\":" + vec(j.normal) + ",\"gaussian\":" + num(j.gaussian) +
             ",\"mean\":" + num(j.mean) + "}";
    }
    s += "],\"rejected\":[";
    for (size_t k = 0; k < r.rejected.size(); ++k)
        s += (k ? "," : "") + std::string("{\"vertex\":") + std::to_string(r.rejected[k].vertex) +
             ",\"reason\":" + jsonString(r.rejected[k].reason) + "}";
    s += "]" + spotsJson(r.spots) + ",\"level\":" + std::to_string(r.level) +
         ",\"vertices\":" + std::to_string(r.vertices) + ",\"faces\":" + std::to_string(r.faces) +
         ",\"fvarChannels\":[";
    for (size_t c = 0; c < r.fvarChannels.size(); ++c) {
        PolarReport::FVarChannel const& ch = r.fvarChannels[c];
        s += (c ? "," : "") + std::string("{\"name\":") + jsonString(ch.name) +
             ",\"width\":" + std::to_string(ch.width) +
             ",\"fvarInterpolation\":" + jsonString(ToString(ch.fvarInterpolation)) +
             ",\"values\":" + ints(ch.values) + ",\"continuousPoles\":" + ints(ch.continuousPoles) +
             "}";
    }
    return s + "]}";
}

}  // namespace far_polar
