//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/topologyLevel.h"

namespace far_polar {

float TopologyLevel::GetVertexSharpness(Index v) const {
    for (size_t i = 0; i < _level->cornerVertices.size(); ++i)
        if (_level->cornerVertices[i] == v)
            return _level->cornerSharpness[i];
    return 0.0f;
}

float TopologyLevel::GetEdgeSharpness(Index v0, Index v1) const {
    std::vector<int> const& pairs = _level->creaseVertexPairs;
    for (size_t i = 0; i < _level->creaseSharpness.size(); ++i) {
        int a = pairs[2 * i], b = pairs[2 * i + 1];
        if ((a == v0 && b == v1) || (a == v1 && b == v0))
            return _level->creaseSharpness[i];
    }
    return 0.0f;
}

PolarConfig const& TopologyLevel::GetPole(int i) const {
    if (i < 0 || i >= GetNumPoles())
        throw Error("TopologyLevel::GetPole: no configuration " + std::to_string(i) +
                    " (the level has " + std::to_string(GetNumPoles()) + ")");
    return _level->poles[i];
}

}  // namespace far_polar
