//
// far_polar osd_viewer -- the diverging curvature colour map and its scale.
//
#include "colormap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace far_polar {
namespace viewer {

std::array<float, 3> CurvatureColor(float t) {
    t = std::clamp(t, -1.0f, 1.0f);
    t = t < 0 ? -std::sqrt(-t) : std::sqrt(t);  // signed square root: see RampValue()
    // green (0.15, 0.75, 0.2) at 0, blue (0.1, 0.2, 0.95) at -1, red (0.95, 0.12, 0.1) at +1,
    // through a lighter cyan / yellow half-way so small differences stay visible.
    auto mix = [](std::array<float, 3> a, std::array<float, 3> b, float u) {
        return std::array<float, 3>{a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u,
                                    a[2] + (b[2] - a[2]) * u};
    };
    std::array<float, 3> const green{0.15f, 0.75f, 0.2f}, cyan{0.1f, 0.7f, 0.85f},
        blue{0.1f, 0.2f, 0.95f}, yellow{0.95f, 0.85f, 0.1f}, red{0.95f, 0.12f, 0.1f};
    float a = std::fabs(t);
    if (t < 0)
        return a < 0.5f ? mix(green, cyan, 2 * a) : mix(cyan, blue, 2 * a - 1);
    return a < 0.5f ? mix(green, yellow, 2 * a) : mix(yellow, red, 2 * a - 1);
}

float ChooseScale(std::vector<std::vector<float> const*> const& sets,
                  std::vector<std::vector<unsigned char> const*> const& valid) {
    std::vector<float> mags;
    for (size_t s = 0; s < sets.size(); ++s)
        for (size_t i = 0; i < sets[s]->size(); ++i)
            if ((*valid[s])[i] && std::isfinite((*sets[s])[i]))
                mags.push_back(std::fabs((*sets[s])[i]));
    if (mags.empty())
        return 1.0f;
    size_t k = std::min(mags.size() - 1, size_t(0.95 * double(mags.size())));
    std::nth_element(mags.begin(), mags.begin() + k, mags.end());
    double v = mags[k];
    if (!(v > 1e-12))
        return 1.0f;
    double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
        if (m * p >= v * (1 - 1e-3))
            return float(m * p);
    return float(10 * p);
}

float RampValue(float u, float scale) {
    return (u < 0 ? -u * u : u * u) * scale;
}

std::string FormatTick(float value) {
    char buf[32];
    if (value == 0.0f)
        return "0";
    float a = std::fabs(value);
    if (a >= 1e4f || a < 1e-3f)
        std::snprintf(buf, sizeof buf, "%.0e", value);
    else
        std::snprintf(buf, sizeof buf, "%.3g", value);
    return buf;
}

}  // namespace viewer
}  // namespace far_polar
