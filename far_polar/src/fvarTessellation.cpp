//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// Face-varying values of the limit tessellation (TessellateLimit's grid).
//
#include "far_polar/fvarTessellation.h"

#include "far_polar/error.h"
#include "far_polar/internal/polarPatchLookup.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace far_polar {

namespace {

// Welds values that agree to 1e-9 of their range (continuous edges are
// evaluated from both sides and agree to rounding; seams differ).
class ValueWelder {
public:
    ValueWelder(LimitTessellationFVar& out, std::vector<double> const& points) : _out(out) {
        double range = 0;
        for (double x : points)
            range = std::max(range, std::fabs(x));
        _cell = std::max(range, 1e-300) * 1e-9;
    }
    int Weld(double const* x) {
        int w = _out.width;
        std::array<int64_t, 4> k = {0, 0, 0, 0};
        for (int c = 0; c < std::min(w, 4); ++c)
            k[c] = (int64_t)std::floor(x[c] / _cell);
        for (auto const& [key, id] : nearby(k))
            if (close(x, id))
                return id;
        int id = (int)(_out.values.size() / w);
        _out.values.insert(_out.values.end(), x, x + w);
        _grid[k] = id;
        return id;
    }

private:
    struct KeyHash {
        size_t operator()(std::array<int64_t, 4> const& k) const {
            return (size_t)(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL ^
                            k[3] * 2654435761LL);
        }
    };
    std::vector<std::pair<std::array<int64_t, 4>, int>> nearby(std::array<int64_t, 4> k) const {
        std::vector<std::pair<std::array<int64_t, 4>, int>> found;
        for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b) {
                auto it = _grid.find({k[0] + a, k[1] + b, k[2], k[3]});
                if (it != _grid.end())
                    found.push_back(*it);
            }
        return found;
    }
    bool close(double const* x, int id) const {
        for (int c = 0; c < _out.width; ++c)
            if (std::fabs(x[c] - _out.values[(size_t)id * _out.width + c]) > _cell)
                return false;
        return true;
    }
    LimitTessellationFVar& _out;
    double _cell = 0;
    std::unordered_map<std::array<int64_t, 4>, int, KeyHash> _grid;
};

// TessellateLimit's rates: N (rounded up to even) on a quad's ptex face, half
// of it on each sub-face of a non-quad.
std::vector<int> ptexRates(PolarRefiner const& refiner, PolarPatchTable const& table, int N) {
    int Nq = N + (N & 1), Ns = Nq / 2;
    std::vector<int> rate;
    for (int s : refiner.GetLevelData(0).faceSizes) {
        if (s == 4)
            rate.push_back(Nq);
        else
            rate.insert(rate.end(), s, Ns);
    }
    if ((int)rate.size() != table.GetNumPtexFaces())
        throw Error("TessellateLimitFaceVarying: the table is not of this refiner");
    return rate;
}

}  // namespace

LimitTessellationFVar TessellateLimitFaceVarying(PolarRefiner const& refiner,
                                                 PolarPatchTable const& table,
                                                 std::vector<double> const& fvarPoints, int channel,
                                                 int N) {
    if (N < 1 || N > 1024)
        throw Error("TessellateLimitFaceVarying: N = " + std::to_string(N) + " outside 1..1024");
    LimitTessellationFVar out;
    out.width = table.GetFVarValueWidth(channel);
    std::vector<int> rate = ptexRates(refiner, table, N);
    PolarPatchMap map(table);
    ValueWelder welder(out, fvarPoints);
    std::vector<int> ids;
    std::vector<double> value(out.width);
    for (int face = 0; face < table.GetNumPtexFaces(); ++face) {
        int R = rate[face];
        PolarPatchTable::PatchHandle h;
        double s, t;
        if (!internal::FindPatchST(map, face, 0.5, 0.5, &h, &s, &t))
            continue;  // a hole face, as TessellateLimit leaves it out
        ids.assign((R + 1) * (R + 1), -1);
        for (int i = 0; i <= R; ++i)
            for (int l = 0; l <= R; ++l) {
                internal::FindPatchST(map, face, (double)l / R, (double)i / R, &h, &s, &t);
                table.EvaluateFaceVaryingAtPatchCoord(h, s, t, fvarPoints, channel, value.data());
                ids[i * (R + 1) + l] = welder.Weld(value.data());
            }
        for (int i = 0; i < R; ++i)
            for (int l = 0; l < R; ++l)
                out.quadValues.insert(out.quadValues.end(),
                                      {ids[i * (R + 1) + l], ids[i * (R + 1) + l + 1],
                                       ids[(i + 1) * (R + 1) + l + 1], ids[(i + 1) * (R + 1) + l]});
    }
    return out;
}

}  // namespace far_polar
