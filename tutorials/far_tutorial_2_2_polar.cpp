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
// Far's; the type changes are:
//
//   Far::TopologyRefiner         -> far_polar::PolarRefiner
//   Far::PrimvarRefiner          -> far_polar::PrimvarRefiner
//   Far::TopologyDescriptor      -> far_polar::ControlMesh, whose
//     ::FVarChannel                 far_polar::FVarChannel also holds the
//                                   values (width components each)
//
// fullTopologyInLastLevel has no counterpart (every level is complete). The
// uv channel has a seam through each pole (one value per fan triangle, as
// Blender's UV sphere), so its fans are refined linearly; the colour channel
// has one value per vertex, continuous over both poles, so the C^2PS rules
// refine it as they refine the positions. The program checks all three
// buffers against far_polar::RefinePositions() and RefineFaceVarying() (double,
// whole arrays) and exits 1 when they differ by more than float rounding.
//
#include <far_polar/controlMesh.h>
#include <far_polar/error.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/primvarRefiner.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "globeGeometry.h"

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

// Colours: one per vertex, red in the north fading to blue in the south.
static void GlobeColor(int vert, float rgba[4]) {
    float t = 0.5f * (1.0f - g_verts[vert][2] / 0.9f);
    rgba[0] = 1.0f - t;
    rgba[1] = 0.2f;
    rgba[2] = t;
    rgba[3] = 1.0f;
}

static double MaxDiff(float const* x, int stride, int n, std::vector<double> const& ref) {
    double err = ref.size() == (size_t)stride * n ? 0.0 : INFINITY;
    for (int i = 0; i < stride * n && i < (int)ref.size(); ++i)
        err = std::fmax(err, std::fabs(x[i] - ref[i]));
    return err;
}

//------------------------------------------------------------------------------
int main(int, char**) {
    int maxlevel = 3;

    far_polar::ControlMesh desc;  // Far: a TopologyDescriptor
    desc.name = "globe";
    desc.sdcOptions.SetVtxBoundaryInterpolation(OpenSubdiv::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    desc.sdcOptions.SetFVarLinearInterpolation(OpenSubdiv::Sdc::Options::FVAR_LINEAR_NONE);

    // Populate the control mesh with our raw data
    int nfacevertices = (int)(sizeof(g_vertIndices) / sizeof(int));
    desc.numVertices = g_nverts;
    desc.faceSizes.assign(g_vertsperface, g_vertsperface + g_nfaces);
    desc.faceVertices.assign(g_vertIndices, g_vertIndices + nfacevertices);
    desc.positions.assign(&g_verts[0][0], &g_verts[0][0] + 3 * g_nverts);

    int channelUV = 0;
    int channelColor = 1;

    // Create the face-varying channels (Far's FVarChannel, plus the values)
    desc.fvarChannels.resize(2);
    far_polar::FVarChannel& uvs = desc.fvarChannels[channelUV];
    uvs.numValues = g_nuvs;
    uvs.width = 2;
    uvs.valueIndices.assign(g_uvIndices, g_uvIndices + nfacevertices);
    uvs.values.assign(&g_uvs[0][0], &g_uvs[0][0] + 2 * g_nuvs);
    far_polar::FVarChannel& colors = desc.fvarChannels[channelColor];
    colors.name = "color";
    colors.numValues = g_nverts;
    colors.width = 4;
    colors.valueIndices = desc.faceVertices;
    for (int i = 0; i < g_nverts; ++i) {
        float c[4];
        GlobeColor(i, c);
        colors.values.insert(colors.values.end(), c, c + 4);
    }

    bool failed = false;
    try {
        // Instantiate a PolarRefiner and refine uniformly up to 'maxlevel'
        far_polar::PolarRefiner* refiner = new far_polar::PolarRefiner(desc);
        refiner->RefineUniform(maxlevel);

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
                OpenSubdiv::Far::ConstIndexArray fverts = refLastLevel.GetFaceVertices(face);
                OpenSubdiv::Far::ConstIndexArray fuvs =
                    refLastLevel.GetFaceFVarValues(face, channelUV);
                printf("f ");
                for (int vert = 0; vert < fverts.size(); ++vert) {
                    // OBJ uses 1-based arrays...
                    printf("%d/%d ", fverts[vert] + 1, fuvs[vert] + 1);
                }
                printf("\n");
            }

            // Check the three buffers against the whole-array refinement in double
            double ep = MaxDiff(verts[firstOfLastVerts].GetPosition(), 3, nverts,
                                far_polar::RefinePositions(*refiner, desc.positions, maxlevel));
            double eu = MaxDiff(&fvVertsUV[firstOfLastUvs].u, 2, nuvs,
                                far_polar::RefineFaceVarying(*refiner, channelUV, maxlevel));
            double ec = MaxDiff(&fvVertsColor[firstOfLastColors].r, 4, ncolors,
                                far_polar::RefineFaceVarying(*refiner, channelColor, maxlevel));
            bool ok = ep <= 1e-5 && eu <= 1e-5 && ec <= 1e-5;
            fprintf(stderr,
                    "%d poles, level %d: %d vertices, %d uvs, %d colors; max difference from "
                    "RefinePositions/RefineFaceVarying: %.3g %.3g %.3g: %s\n",
                    refiner->GetNumPoles(), maxlevel, nverts, nuvs, ncolors, ep, eu, ec,
                    ok ? "ok" : "WRONG");
            failed = !ok || refiner->GetNumPoles() != 2;
        }
        delete refiner;
    } catch (far_polar::Error const& e) {
        fprintf(stderr, "far_tutorial_2_2_polar: %s\n", e.what());
        return 2;
    }
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
