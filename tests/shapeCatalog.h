//
// far_polar tests -- the shape catalog: every mesh the module tests loop over,
// loaded once per test binary and grouped by what a test needs.
//
// Groups (each entry carries its name, so a failure says which shape):
//  - CapsByValence(): generated polar caps (one pole of valence n, four rings
//    of quads, heights 0.1 r^2; the outer ring is the boundary), n = 3 .. 200;
//  - MeshesWithPoles(): meshes with accepted polar configurations: the bishop
//    (three valence-24 poles; its base has a 24-edge boundary) and the closed
//    globe, finger tips and mushroom of data/;
//  - MeshesWithoutPoles(): OpenSubdiv regression shapes no configuration of
//    which is polar (car, pawn, torus, cube, xord, smoothtris);
//  - MeshesWithBoundaries(): meshes with boundary edges, with and without
//    poles (OpenSubdiv's pole8/pole64, data/'s caps and saddles, car, pawn,
//    xord, bishop).
// The catalog is a function-local static: the files are read on first use,
// once per test binary; ReadObj errors propagate to the first test using it.
//
#ifndef FAR_POLAR_TESTS_SHAPE_CATALOG_H
#define FAR_POLAR_TESTS_SHAPE_CATALOG_H

#include "far_polar/controlMesh.h"
#include "far_polar/error.h"
#include "testUtils.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace far_polar {
namespace test {

/// One mesh of the catalog.
struct CatalogShape {
    std::string name;  ///< file name ("catmark_bishop.obj", "globe.obj") or "capN"
    ControlMesh mesh;
    int valence = 0;      ///< caps: the pole's valence (0 for files)
    bool closed = false;  ///< files: no edge with a single face
};

using ShapeGroup = std::vector<CatalogShape>;

class ShapeCatalog {
public:
    /// The catalog, loaded on first use (once per test binary).
    static ShapeCatalog const& Get() {
        static ShapeCatalog const catalog;
        return catalog;
    }

    /// The valences of CapsByValence(), in order.
    static std::vector<int> const& CapValences() {
        static std::vector<int> const v = {3, 4, 5, 6, 7, 8, 11, 12, 16, 24, 32, 33, 64, 127, 200};
        return v;
    }

    ShapeGroup const& CapsByValence() const { return _caps; }
    ShapeGroup const& MeshesWithPoles() const { return _withPoles; }
    ShapeGroup const& MeshesWithoutPoles() const { return _withoutPoles; }
    ShapeGroup const& MeshesWithBoundaries() const { return _withBoundaries; }

    /// The shape named \p name in any group; far_polar::Error if there is none.
    CatalogShape const& Find(std::string const& name) const {
        for (ShapeGroup const* g : {&_caps, &_withPoles, &_withoutPoles, &_withBoundaries})
            for (CatalogShape const& s : *g)
                if (s.name == name)
                    return s;
        throw Error("shape catalog: no shape named " + name);
    }

private:
    ShapeCatalog() {
        for (int n : CapValences()) {
            CatalogShape s;
            s.name = "cap" + std::to_string(n);
            s.mesh = PolarCap(n, 4, [](double r, double) { return 0.1 * r * r; });
            s.valence = n;
            _caps.push_back(std::move(s));
        }
        _withPoles = {File("catmark_bishop.obj"), Data("globe.obj"), Data("finger_tips.obj"),
                      Data("mushroom.obj")};
        _withoutPoles = {File("catmark_car.obj"),
                         File("catmark_pawn.obj"),
                         File("catmark_torus_creases0.obj"),
                         File("catmark_cube_creases1.obj"),
                         File("catmark_xord_interior.obj"),
                         File("catmark_smoothtris0.obj"),
                         File("catmark_smoothtris1.obj")};
        _withBoundaries = {File("catmark_pole8.obj"),
                           File("catmark_pole64.obj"),
                           Data("cap_valence20.obj"),
                           Data("polar_cap_convex.obj"),
                           Data("saddle3.obj"),
                           Data("saddle4.obj"),
                           File("catmark_xord_interior.obj"),
                           File("catmark_car.obj"),
                           File("catmark_pawn.obj"),
                           File("catmark_bishop.obj")};
    }

    // Each file is read once, however many groups hold it.
    CatalogShape Load(std::string const& name, std::string const& path) {
        auto it = _loaded.find(path);
        if (it == _loaded.end())
            it = _loaded.emplace(path, ReadObj(path)).first;
        CatalogShape s;
        s.name = name;
        s.mesh = it->second;
        s.closed = !HasBoundary(s.mesh);
        return s;
    }
    CatalogShape File(std::string const& name) { return Load(name, ShapePath(name)); }
    CatalogShape Data(std::string const& name) { return Load(name, DataPath(name)); }

    static bool HasBoundary(ControlMesh const& m) {  // an edge with one face
        std::map<std::pair<int, int>, int> faces;
        for (size_t f = 0, base = 0; f < m.faceSizes.size(); base += m.faceSizes[f++])
            for (int k = 0; k < m.faceSizes[f]; ++k) {
                int a = m.faceVertices[base + k],
                    b = m.faceVertices[base + (k + 1) % m.faceSizes[f]];
                ++faces[{std::min(a, b), std::max(a, b)}];
            }
        for (auto const& e : faces)
            if (e.second == 1)
                return true;
        return false;
    }

    std::map<std::string, ControlMesh> _loaded;
    ShapeGroup _caps, _withPoles, _withoutPoles, _withBoundaries;
};

/// The catalog's mesh named \p name (see ShapeCatalog::Find()).
inline ControlMesh const& Shape(std::string const& name) {
    return ShapeCatalog::Get().Find(name).mesh;
}

}  // namespace test
}  // namespace far_polar

#endif  // FAR_POLAR_TESTS_SHAPE_CATALOG_H
