//
// far_polar tutorial 1.1 -- a polar cap built in code, refined, and its pole
// limit in closed form.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// A polar configuration is a pole of valence n, a fan of n triangles around it
// and rings of quads. This tutorial fills a far_polar::ControlMesh with such a
// cap directly (Far::TopologyDescriptor-style arrays: face sizes, face
// vertices, positions), lets far_polar::PolarRefiner detect the pole, refines
// it uniformly and prints
//   - the refined pole at every level (C^2PS rule (1), in double),
//   - the pole's limit point, unit normal, Gaussian and mean curvature from the
//     closed form of eq. (32) (far_polar::ComputePoleJets()).
//
// The cap is a paraboloid: pole at height h0, the ring of radius r at height
// h(r) = 0.25 r^2. With the 1-link at radius 1, the paper's eigencoefficients
// are p0 = (0, 0, 2/3 h0 + 1/3 h1), p1 = (1, 0, 0), p2 = (0, 1, 0),
// p3 = (0, 0, h1 - h0), p4 = p5 = 0 (n >= 5), so the limit is
//   x(u, v) = p0 + (u, v, (h1 - h0)(u^2 + v^2)):
//   normal (0, 0, 1), K = 4 (h1 - h0)^2, H = 2 (h1 - h0).
// p3 shrinks by 1/4 per level (Lemma 5) and the level-L pole is
// p0 - p3 / (12 * 4^(L-1)) (eq. 34). The program checks all of this against
// what the library computed and exits 1 on any difference above 1e-12.
//
// The region between the readme-snippet markers is docs/using-the-library.md's
// example (ctest's tutorial_readme_snippet keeps the two identical).
//
#include <far_polar/controlMesh.h>
#include <far_polar/polarLimit.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/polarStencilTableFactory.h>
#include <far_polar/primvarRefiner.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

const double kPoleHeight = 0.0;
double RingHeight(int ring) {
    return 0.25 * ring * ring;
}

// A cap of valence n with `rings` rings of quads: vertex 0 is the pole, ring
// i (1-based) holds vertices 1 + (i-1) n .. i n, counter-clockwise seen from +z.
far_polar::ControlMesh MakeCap(int n, int rings = 4) {
    far_polar::ControlMesh mesh;
    mesh.name = "paraboloid cap";
    mesh.numVertices = 1 + rings * n;
    mesh.positions = {0.0, 0.0, kPoleHeight};
    for (int i = 1; i <= rings; ++i)
        for (int j = 0; j < n; ++j) {
            double t = 2.0 * M_PI * j / n;
            mesh.positions.insert(mesh.positions.end(),
                                  {i * std::cos(t), i * std::sin(t), RingHeight(i)});
        }
    auto vertex = [n](int ring, int j) { return ring == 0 ? 0 : 1 + (ring - 1) * n + j % n; };
    for (int j = 0; j < n; ++j) {  // the fan of triangles (pole, q_1j, q_1,j+1)
        mesh.faceSizes.push_back(3);
        mesh.faceVertices.insert(mesh.faceVertices.end(), {0, vertex(1, j), vertex(1, j + 1)});
    }
    for (int i = 1; i < rings; ++i)  // the rings of quads
        for (int j = 0; j < n; ++j) {
            mesh.faceSizes.push_back(4);
            mesh.faceVertices.insert(
                mesh.faceVertices.end(),
                {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
        }
    return mesh;
}

int failures = 0;
void Check(char const* what, double got, double expected) {
    if (!(std::fabs(got - expected) <= 1e-12)) {
        std::printf("WRONG %s: %.17g, expected %.17g\n", what, got, expected);
        ++failures;
    }
}

}  // namespace

int main() {
    // [readme-snippet]
    far_polar::ControlMesh mesh = MakeCap(8);  // a cap built in code, or ReadObj("globe.obj")
    far_polar::PolarRefiner refiner(mesh);     // detects the poles
    refiner.RefineUniform(4);

    // Level-4 positions in double, through the refiner's per-level operators:
    std::vector<double> level4 = far_polar::RefinePositions(refiner, mesh.positions, 4);

    // The same as real Far::StencilTables (float), in evaluation order: put the
    // control points at [0, numControlVertices) of one buffer of bufferSize
    // elements, run each stage's table from srcOffset to dstOffset (e.g.
    // Osd::CpuEvaluator::EvalStencils); level 4 is then at outputOffset.
    using Factory = far_polar::PolarStencilTableFactory;
    Factory::Options options;  // layout Composed, level -1 = the refiner's max level
    far_polar::PolarStencilChain chain = Factory::Create(refiner, options);

    std::vector<far_polar::PoleJet> jets = far_polar::ComputePoleJets(refiner, mesh.positions);
    // jets[i].limit, .normal, .gaussian, .mean: eq. (32) at pole i
    // [/readme-snippet]

    std::printf("%s: %d vertices, %d faces, %d pole(s)\n", mesh.name.c_str(), mesh.numVertices,
                mesh.GetNumFaces(), refiner.GetNumPoles());
    if (refiner.GetNumPoles() != 1 ||
        chain.numOutputVertices != refiner.GetLevelData(4).numVertices) {
        std::printf("WRONG: expected one pole and %d level-4 vertices\n",
                    refiner.GetLevelData(4).numVertices);
        return 1;
    }
    far_polar::PoleJet const& jet = jets[0];
    double h0 = kPoleHeight, h1 = RingHeight(1), c = h1 - h0;
    double p0 = 2.0 / 3.0 * h0 + 1.0 / 3.0 * h1;

    std::printf("level  valence  pole z (refined)       p0 - p3/(12*4^(L-1))\n");
    for (int L = 1; L <= refiner.GetMaxLevel(); ++L) {
        far_polar::PolarConfig const& pole = refiner.GetLevelData(L).poles[0];
        std::vector<double> x = far_polar::RefinePositions(refiner, mesh.positions, L);
        double z = x[3 * pole.pole + 2], expected = p0 - c / (12.0 * std::pow(4.0, L - 1));
        std::printf("%5d  %7d  %.17f  %.17f\n", L, pole.GetValence(), z, expected);
        Check("refined pole x", x[3 * pole.pole + 0], 0.0);
        Check("refined pole y", x[3 * pole.pole + 1], 0.0);
        Check("refined pole z", z, expected);
    }
    Check("level-4 pole (RefinePositions of the snippet)",
          level4[3 * refiner.GetLevelData(4).poles[0].pole + 2], p0 - c / (12.0 * 64.0));

    std::printf("limit    (%.15f, %.15f, %.15f)\n", jet.limit[0], jet.limit[1], jet.limit[2]);
    std::printf("normal   (%.15f, %.15f, %.15f)\n", jet.normal[0], jet.normal[1], jet.normal[2]);
    std::printf("Gaussian %.15f   (closed form 4 (h1-h0)^2 = %.15f)\n", jet.gaussian, 4 * c * c);
    std::printf("mean     %.15f   (closed form 2 (h1-h0)   = %.15f)\n", jet.mean, 2 * c);
    Check("limit x", jet.limit[0], 0.0);
    Check("limit y", jet.limit[1], 0.0);
    Check("limit z", jet.limit[2], p0);
    Check("normal x", jet.normal[0], 0.0);
    Check("normal y", jet.normal[1], 0.0);
    Check("normal z", jet.normal[2], 1.0);
    Check("Gaussian curvature", jet.gaussian, 4 * c * c);
    Check("mean curvature", jet.mean, 2 * c);
    std::printf(failures ? "%d check(s) FAILED\n" : "all checks passed\n", failures);
    return failures ? 1 : 0;
}
