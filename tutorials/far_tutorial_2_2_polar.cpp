//
// far_polar tutorial: OpenSubdiv's far_tutorial_2_2 on a mesh with poles.
//
//------------------------------------------------------------------------------
// Tutorial description:
//
// OpenSubdiv's face-varying tutorial -- refine a mesh uniformly and
// interpolate 'vertex' and 'face-varying' primvar data (a uv layout and a
// colour per face-vertex), print the last level as OBJ with the uvs as 'vt'
// -- on a globe with two valence-6 poles. The containers (Vertex,
// FVarVertexUV, FVarVertexColor), the buffers and the interpolation loop are
// Far's, and so is the descriptor with its two face-varying channels; the
// type changes are:
//
//   Far::TopologyRefiner                   -> far_polar::PolarRefiner
//   Far::TopologyRefinerFactory<Descriptor> -> far_polar::PolarRefinerFactory
//   Far::PrimvarRefiner                    -> far_polar::PrimvarRefiner
//   Far::TopologyLevel                     -> far_polar::TopologyLevel
//
// (the factory returns a std::unique_ptr: release() gives Far's raw pointer),
// errors are far_polar::Error exceptions, fullTopologyInLastLevel changes
// nothing (every level is complete) and the faces include triangles. The
// uv channel has a seam through each pole (one value per fan triangle, as
// Blender's UV sphere), so its fans are refined linearly; the colour channel
// has one value per vertex, continuous over both poles, so the C^2PS rules
// refine it as they refine the positions. The program checks all three
// buffers against double-precision references -- RefinePositions() for the
// positions, far_polar::StencilTableFactoryReal<double> face-varying tables
// for the two channels -- and exits 1 when they differ by more than float
// rounding.
//
#include <far_polar/error.h>
#include <far_polar/polarRefinerFactory.h>
#include <far_polar/primvarRefiner.h>
#include <far_polar/stencilTableFactory.h>

#include <opensubdiv/far/topologyDescriptor.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "globeGeometry.h"

using namespace OpenSubdiv;

//------------------------------------------------------------------------------
// Vertex container implementation (as Far's tutorial's).
//
struct Vertex {
    // Minimal required interface ----------------------
    Vertex() {}

    void Clear(void* = 0) { _position[0] = _position[1] = _position[2] = 0.0f; }

    void AddWithWeight(Vertex const& src, float weight) {
        _position[0] += weight * src._position[0];
        _position[1] += weight * src._position[1];
        _position[2] += weight * src._position[2];
    }

    // Public interface ------------------------------------
    void SetPosition(float x, float y, float z) {
        _position[0] = x;
        _position[1] = y;
        _position[2] = z;
    }

    const float* GetPosition() const { return _position; }

private:
    float _position[3];
};

//------------------------------------------------------------------------------
// Face-varying containers (as Far's tutorial's): (u, v) and (r, g, b, a).
//
struct FVarVertexUV {
    // Minimal required interface ----------------------
    void Clear() { u = v = 0.0f; }

    void AddWithWeight(FVarVertexUV const& src, float weight) {
        u += weight * src.u;
        v += weight * src.v;
    }

    // Basic 'uv' layout channel
    float u, v;
};

struct FVarVertexColor {
    // Minimal required interface ----------------------
    void Clear() { r = g = b = a = 0.0f; }

    void AddWithWeight(FVarVertexColor const& src, float weight) {
        r += weight * src.r;
        g += weight * src.g;
        b += weight * src.b;
        a += weight * src.a;
    }

    // Basic 'color' layout channel
    float r, g, b, a;
};

// 'face-varying' colours: one per vertex (the channel's value indices are the
// vertex indices), red in the north fading to blue in the south.
static void GlobeColor(int vert, float rgba[4]) {
    float t = 0.5f * (1.0f - g_verts[vert][2] / 0.9f);
    rgba[0] = 1.0f - t;
    rgba[1] = 0.2f;
    rgba[2] = t;
    rgba[3] = 1.0f;
}

// Channel \p channel's last-level values from its control values through a
// double-precision face-varying stencil table (the reference of the check).
static std::vector<double> ReferenceFVar(far_polar::PolarRefiner const& refiner, int channel,
                                         std::vector<double> const& control, int width) {
    using Factory = far_polar::StencilTableFactoryReal<double>;
    Factory::Options options;
    options.interpolationMode = Factory::INTERPOLATE_FACE_VARYING;
    options.fvarChannel = channel;
    options.generateIntermediateLevels = false;
    std::unique_ptr<Factory::Table const> table(Factory::Create(refiner, options));
    std::vector<double> out((size_t)width * table->GetNumStencils(), 0.0);
    for (int s = 0; s < table->GetNumStencils(); ++s) {
        int o = table->GetOffsets()[s];
        for (int k = 0; k < table->GetSizes()[s]; ++k)
            for (int c = 0; c < width; ++c)
                out[width * s + c] += table->GetWeights()[o + k] *
                                      control[width * table->GetControlIndices()[o + k] + c];
    }
    return out;
}

static double MaxDiff(float const* x, int stride, int n, std::vector<double> const& ref) {
    double err = ref.size() == (size_t)stride * n ? 0.0 : INFINITY;
    for (int i = 0; i < stride * n && i < (int)ref.size(); ++i)
        err = std::fmax(err, std::fabs(x[i] - ref[i]));
    return err;
}

// The last level's positions, uvs and colours against the double references:
// RefinePositions() and the channels' face-varying stencil tables.
static bool CheckLastLevel(far_polar::PolarRefiner const& refiner, int maxlevel,
                           float const* positions, float const* uvs, float const* colors) {
    far_polar::TopologyLevel const& last = refiner.GetLevel(maxlevel);
    int nverts = last.GetNumVertices(), nuvs = last.GetNumFVarValues(0),
        ncolors = last.GetNumFVarValues(1);
    std::vector<double> control(&g_verts[0][0], &g_verts[0][0] + 3 * g_nverts);
    std::vector<double> uvControl(&g_uvs[0][0], &g_uvs[0][0] + 2 * g_nuvs);
    std::vector<double> colorControl;
    for (int i = 0; i < g_nverts; ++i) {
        float c[4];
        GlobeColor(i, c);
        colorControl.insert(colorControl.end(), c, c + 4);
    }
    double ep =
        MaxDiff(positions, 3, nverts, far_polar::RefinePositions(refiner, control, maxlevel));
    double eu = MaxDiff(uvs, 2, nuvs, ReferenceFVar(refiner, 0, uvControl, 2));
    double ec = MaxDiff(colors, 4, ncolors, ReferenceFVar(refiner, 1, colorControl, 4));
    bool ok = ep <= 1e-5 && eu <= 1e-5 && ec <= 1e-5;
    fprintf(stderr,
            "%d poles, level %d: %d vertices, %d uvs, %d colors; max difference from the "
            "double references: %.3g %.3g %.3g: %s\n",
            refiner.GetNumPoles(), maxlevel, nverts, nuvs, ncolors, ep, eu, ec,
            ok ? "ok" : "WRONG");
    return ok;
}

//------------------------------------------------------------------------------
int main(int, char**) {
    int maxlevel = 3;

    typedef Far::TopologyDescriptor Descriptor;

    Sdc::SchemeType type = OpenSubdiv::Sdc::SCHEME_CATMARK;

    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    options.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_NONE);

    // Populate a topology descriptor with our raw data
    Descriptor desc;
    desc.numVertices = g_nverts;
    desc.numFaces = g_nfaces;
    desc.numVertsPerFace = g_vertsperface;
    desc.vertIndicesPerFace = g_vertIndices;

    int channelUV = 0;
    int channelColor = 1;

    // Create a face-varying channel descriptor
    Descriptor::FVarChannel channels[2];
    channels[channelUV].numValues = g_nuvs;
    channels[channelUV].valueIndices = g_uvIndices;
    channels[channelColor].numValues = g_nverts;  // one colour per vertex
    channels[channelColor].valueIndices = g_vertIndices;

    // Add the channel topology to the main descriptor
    desc.numFVarChannels = 2;
    desc.fvarChannels = channels;

    bool failed = false;
    try {
        // Instantiate a far_polar::PolarRefiner from the descriptor
        far_polar::PolarRefiner* refiner =
            far_polar::PolarRefinerFactory::Create(
                desc, far_polar::PolarRefinerFactory::Options(type, options))
                .release();

        // Uniformly refine the topology up to 'maxlevel'
        {
            Far::TopologyRefiner::UniformOptions refineOptions(maxlevel);
            refineOptions.fullTopologyInLastLevel = true;
            refiner->RefineUniform(refineOptions);
        }

        // Allocate and initialize the 'vertex' primvar data
        std::vector<Vertex> vbuffer(refiner->GetNumVerticesTotal());
        Vertex* verts = &vbuffer[0];
        for (int i = 0; i < g_nverts; ++i)
            verts[i].SetPosition(g_verts[i][0], g_verts[i][1], g_verts[i][2]);

        // Allocate and initialize the first channel of 'face-varying' data (UVs)
        std::vector<FVarVertexUV> fvBufferUV(refiner->GetNumFVarValuesTotal(channelUV));
        FVarVertexUV* fvVertsUV = &fvBufferUV[0];
        for (int i = 0; i < g_nuvs; ++i) {
            fvVertsUV[i].u = g_uvs[i][0];
            fvVertsUV[i].v = g_uvs[i][1];
        }

        // Allocate and initialize the second channel (colors)
        std::vector<FVarVertexColor> fvBufferColor(refiner->GetNumFVarValuesTotal(channelColor));
        FVarVertexColor* fvVertsColor = &fvBufferColor[0];
        for (int i = 0; i < g_nverts; ++i)
            GlobeColor(i, &fvVertsColor[i].r);

        // Interpolate both vertex and face-varying primvar data
        far_polar::PrimvarRefiner primvarRefiner(*refiner);

        Vertex* srcVert = verts;
        FVarVertexUV* srcFVarUV = fvVertsUV;
        FVarVertexColor* srcFVarColor = fvVertsColor;

        for (int level = 1; level <= maxlevel; ++level) {
            Vertex* dstVert = srcVert + refiner->GetLevel(level - 1).GetNumVertices();
            FVarVertexUV* dstFVarUV =
                srcFVarUV + refiner->GetLevel(level - 1).GetNumFVarValues(channelUV);
            FVarVertexColor* dstFVarColor =
                srcFVarColor + refiner->GetLevel(level - 1).GetNumFVarValues(channelColor);

            primvarRefiner.Interpolate(level, srcVert, dstVert);
            primvarRefiner.InterpolateFaceVarying(level, srcFVarUV, dstFVarUV, channelUV);
            primvarRefiner.InterpolateFaceVarying(level, srcFVarColor, dstFVarColor, channelColor);

            srcVert = dstVert;
            srcFVarUV = dstFVarUV;
            srcFVarColor = dstFVarColor;
        }

        {  // Output OBJ of the highest level refined -----------
            far_polar::TopologyLevel const& refLastLevel = refiner->GetLevel(maxlevel);

            int nverts = refLastLevel.GetNumVertices();
            int nuvs = refLastLevel.GetNumFVarValues(channelUV);
            int ncolors = refLastLevel.GetNumFVarValues(channelColor);
            int nfaces = refLastLevel.GetNumFaces();

            // Print vertex positions
            int firstOfLastVerts = refiner->GetNumVerticesTotal() - nverts;
            for (int vert = 0; vert < nverts; ++vert) {
                float const* pos = verts[firstOfLastVerts + vert].GetPosition();
                printf("v %f %f %f\n", pos[0], pos[1], pos[2]);
            }

            // Print uvs
            int firstOfLastUvs = refiner->GetNumFVarValuesTotal(channelUV) - nuvs;
            for (int fvvert = 0; fvvert < nuvs; ++fvvert) {
                FVarVertexUV const& uv = fvVertsUV[firstOfLastUvs + fvvert];
                printf("vt %f %f\n", uv.u, uv.v);
            }

            // Print colors
            int firstOfLastColors = refiner->GetNumFVarValuesTotal(channelColor) - ncolors;
            for (int fvvert = 0; fvvert < ncolors; ++fvvert) {
                FVarVertexColor const& c = fvVertsColor[firstOfLastColors + fvvert];
                printf("c %f %f %f %f\n", c.r, c.g, c.b, c.a);
            }

            // Print faces: quads, and the triangles of the polar fans
            for (int face = 0; face < nfaces; ++face) {
                if (refLastLevel.IsFaceHole(face))
                    continue;
                Far::ConstIndexArray fverts = refLastLevel.GetFaceVertices(face);
                Far::ConstIndexArray fuvs = refLastLevel.GetFaceFVarValues(face, channelUV);
                printf("f ");
                for (int vert = 0; vert < fverts.size(); ++vert) {
                    // OBJ uses 1-based arrays...
                    printf("%d/%d ", fverts[vert] + 1, fuvs[vert] + 1);
                }
                printf("\n");
            }

            // Check the three buffers against double-precision references
            bool ok =
                CheckLastLevel(*refiner, maxlevel, verts[firstOfLastVerts].GetPosition(),
                               &fvVertsUV[firstOfLastUvs].u, &fvVertsColor[firstOfLastColors].r);
            failed = !ok || refiner->GetNumPoles() != 2;
        }
        delete refiner;
    } catch (far_polar::Error const& e) {
        fprintf(stderr, "far_tutorial_2_2_polar: %s\n", e.what());
        return 2;
    }
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
