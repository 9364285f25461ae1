//
// far_polar tutorial 1.3 -- write a stencil file, read it back, evaluate what
// was read.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// A stencil file (docs/stencil-format.md) holds a chain of tables, its buffer
// layout, optional limit stencils and the level-L faces: everything a renderer
// needs to refine moving control points without far_polar. This tutorial
// refines data/catmark_bishop.obj (three valence-24 poles) to level 2, builds
// the per-level chain in double precision with limit stencils
// (far_polar::CreateStencilFile()), writes it with far_polar::WriteStencils(),
// reads it with far_polar::ReadStencils() and evaluates the tables that were
// read with Far's own StencilTableReal<double>::UpdateValues() and
// LimitStencilTableReal<double>::UpdateDerivs() in one buffer.
//
// Checks (exit 1 on failure): the level-L vertices equal
// far_polar::RefinePositions() to 1e-12 of the mesh's extent; at every pole
// the limit stencil's position and normal (du x dv) equal the closed form of
// eq. (32) (far_polar::ComputePoleJets(), computed from the control points,
// not from the file).
//
// Usage: tutorial_1_3_export [IN.obj [OUT.fps]]
//
#include <far_polar/error.h>
#include <far_polar/objIO.h>
#include <far_polar/polarLimit.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/primvarRefiner.h>
#include <far_polar/stencilIO.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

// A point as Far's UpdateValues() wants it: Clear() and AddWithWeight().
struct Point {
    double p[3];
    void Clear() { p[0] = p[1] = p[2] = 0.0; }
    void AddWithWeight(Point const& src, double w) {
        for (int c = 0; c < 3; ++c)
            p[c] += w * src.p[c];
    }
};

int main(int argc, char** argv) {
    char const* in = argc > 1 ? argv[1] : "data/catmark_bishop.obj";
    char const* out = argc > 2 ? argv[2] : "tutorial_1_3.fps";
    int level = 2;
    try {
        far_polar::ControlMesh mesh = far_polar::ReadObj(in);
        far_polar::PolarRefiner refiner(mesh);
        refiner.RefineUniform(level);

        // Export: the per-level chain with limit stencils, in double.
        far_polar::StencilExportOptions options;
        options.layout = far_polar::StencilFileLayout::PerLevel;
        options.limit = true;
        far_polar::WriteStencils(out,
                                 far_polar::CreateStencilFile<double>(refiner, level, options));
        far_polar::StencilFileInfo info = far_polar::ReadStencilFileInfo(out);
        std::printf(
            "wrote %s: version %u, %d tables, buffer %d, %d level-%d vertices, %d faces, "
            "%llu bytes\n",
            out, info.version, info.numTables, info.bufferSize, info.numOutputVertices, info.level,
            info.numFaces, (unsigned long long)info.fileSize);

        // Import, and evaluate what was read with Far alone.
        far_polar::StencilFileReal<double> file = far_polar::ReadStencils<double>(out);
        std::vector<Point> buffer(file.chain.bufferSize);
        for (int v = 0; v < mesh.numVertices; ++v)
            for (int c = 0; c < 3; ++c)
                buffer[v].p[c] = mesh.positions[3 * v + c];
        for (auto const& stage : file.chain.stages)
            stage.table->UpdateValues(&buffer[stage.srcOffset], &buffer[stage.dstOffset]);

        int n = file.chain.numOutputVertices;
        std::vector<Point> limit(n), du(n), dv(n);
        file.chain.limit->UpdateValues(&buffer[file.chain.limitSrcOffset], limit.data());
        file.chain.limit->UpdateDerivs(&buffer[file.chain.limitSrcOffset], du.data(), dv.data());

        // Check 1: the level-L vertices against the refiner in double.
        std::vector<double> reference = far_polar::RefinePositions(refiner, mesh.positions, level);
        double lo = *std::min_element(mesh.positions.begin(), mesh.positions.end());
        double hi = *std::max_element(mesh.positions.begin(), mesh.positions.end());
        double error = reference.size() == 3 * size_t(n) ? 0.0 : INFINITY;
        for (int v = 0; v < n && 3 * size_t(v) < reference.size(); ++v)
            for (int c = 0; c < 3; ++c)
                error = std::max(error, std::fabs(buffer[file.chain.outputOffset + v].p[c] -
                                                  reference[3 * v + c]));
        bool ok = error <= 1e-12 * (hi - lo);
        std::printf("level %d from the file vs RefinePositions: max difference %.3g %s\n", level,
                    error, ok ? "ok" : "WRONG");

        // Check 2: the limit stencils at the poles against eq. (32).
        std::vector<far_polar::PoleJet> jets = far_polar::ComputePoleJets(refiner, mesh.positions);
        far_polar::internal::PolarLevel const& last = refiner.GetLevelData(level);
        for (size_t i = 0; i < jets.size(); ++i) {
            int v = last.poles[i].pole;
            double const *a = du[v].p, *b = dv[v].p;
            double nrm[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                             a[0] * b[1] - a[1] * b[0]};
            double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
            double dPos = 0.0, dNormal = 0.0;
            for (int c = 0; c < 3; ++c) {
                dPos = std::max(dPos, std::fabs(limit[v].p[c] - jets[i].limit[c]));
                dNormal = std::max(dNormal, std::fabs(nrm[c] / len - jets[i].normal[c]));
            }
            bool poleOk = dPos <= 1e-12 * (hi - lo) && dNormal <= 1e-9;
            std::printf(
                "pole %zu (valence %d at level %d): limit (%.6f, %.6f, %.6f), "
                "|limit - eq. 32| %.2g, |normal - eq. 32| %.2g %s\n",
                i, last.poles[i].GetValence(), level, limit[v].p[0], limit[v].p[1], limit[v].p[2],
                dPos, dNormal, poleOk ? "ok" : "WRONG");
            ok = ok && poleOk;
        }
        if (jets.empty())
            std::printf("%s has no poles\n", in);
        std::printf(ok ? "all checks passed\n" : "checks FAILED\n");
        return ok ? 0 : 1;
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "tutorial_1_3_export: %s\n", e.what());
        return 2;
    }
}
