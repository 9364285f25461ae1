//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// The rows of one C^2PS step at a polar configuration, as weights on the
// level-m extended space (vertices, then five moments per pole), written
// through a callback add(column, weight). Shared by the refiner stage and the
// limit evaluation (which needs the once-refined rings near the pole).
//
#ifndef FAR_POLAR_SRC_POLAR_ROWS_H
#define FAR_POLAR_SRC_POLAR_ROWS_H

#include "far_polar/polarRefiner.h"
#include "far_polar/polarScheme.h"

namespace far_polar {
namespace internal {

/// Weights r.pole on the pole and r.moment[k] on the moments at momentBase + k.
template <class Add>
void AddFourierRow(Add&& add, FourierRow const& r, int pole, int momentBase, double scale = 1.0) {
    if (r.pole != 0.0)
        add(pole, scale * r.pole);
    for (int k = 0; k < kNumMoments; ++k)
        if (r.moment[k] != 0.0)
            add(momentBase + k, scale * r.moment[k]);
}

/// Eq. (5): the periodic cubic B-spline refinement q~_{i,j} of one link.
template <class Add>
void AddLinkSpline(Add&& add, std::vector<int> const& link, int j, double scale) {
    int n = (int)link.size(), h = j / 2;
    if (j % 2 == 0) {
        add(link[(h + n - 1) % n], scale * 0.125);
        add(link[h], scale * 0.75);
        add(link[(h + 1) % n], scale * 0.125);
    } else {
        add(link[h], scale * 0.5);
        add(link[(h + 1) % n], scale * 0.5);
    }
}

/// The refined polar vertices of configuration \p cfg (valence n, moments at
/// \p momentBase): the new pole (rule 1), 1-link j (rule 2), 2-link j (rule 3,
/// or in the first step with the uniform option 1/8 q00 + 6/8 q~1 + 1/8 q~2,
/// section 6), j = 0..2n-1.
enum class PolarRowKind { Pole, Link1, Link2 };

template <class Add>
void AddPolarRow(Add&& add, PolarConfig const& cfg, int momentBase, PolarRowKind kind, int j,
                 bool uniform2Link) {
    int n = cfg.GetValence();
    switch (kind) {
        case PolarRowKind::Pole:
            AddFourierRow(add, PolarScheme::PoleRule(), cfg.pole, momentBase);
            break;
        case PolarRowKind::Link1:
            AddFourierRow(add, PolarScheme::LinkRule(n, j), cfg.pole, momentBase);
            break;
        case PolarRowKind::Link2:
            // 11/12 q~_1j + 1/12 q~_2j + sum_h d_{h-j/2} q_1h
            AddLinkSpline(add, cfg.link1, j, uniform2Link ? 0.75 : 11.0 / 12.0);
            AddLinkSpline(add, cfg.link2, j, uniform2Link ? 0.125 : 1.0 / 12.0);
            if (uniform2Link)
                add(cfg.pole, 0.125);
            else
                AddFourierRow(add, PolarScheme::TwoLinkFourierTerm(n, j), cfg.pole, momentBase);
            break;
    }
}

/// The refined 3-link j: 1/2 q~_1j + 1/2 q~_2j (eq. 29). This is also Far's
/// Catmull-Clark row there -- the edge point of (q_1h, q_2h) for even j, the
/// face point of the quad (q_1h, q_1h+1, q_2h+1, q_2h) for odd j -- since the
/// edges at the 1-link carry no sharpness (polar detection).
template <class Add>
void AddThreeLinkRow(Add&& add, PolarConfig const& cfg, int j) {
    AddLinkSpline(add, cfg.link1, j, 0.5);
    AddLinkSpline(add, cfg.link2, j, 0.5);
}

}  // namespace internal
}  // namespace far_polar

#endif
