//
// far_polar osd_viewer -- draws the scene's buffers and the HUD.
//
#include "renderer.h"
#include "camera.h"
#include "fontData.h"
#include "glApi.h"
#include "meshBuffers.h"
#include "scene.h"
#include "shaderSources.h"  // generated from osd_viewer/shaders/ by CMake

#include <opensubdiv/osd/glslPatchShaderSource.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

namespace {

unsigned compile(GLenum type, std::string const& source, char const* name) {
    unsigned s = gl.CreateShader(type);
    char const* src = source.c_str();
    gl.ShaderSource(s, 1, &src, nullptr);
    gl.CompileShader(s);
    int ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("shader ") + name + ": " + log);
    }
    return s;
}

unsigned link(std::string const& vs, std::string const& fs, char const* name) {
    std::string const header = "#version 330 core\n";
    unsigned v = compile(GL_VERTEX_SHADER, header + vs, name);
    unsigned f = compile(GL_FRAGMENT_SHADER, header + kShaderColormapGlsl + fs, name);
    unsigned p = gl.CreateProgram();
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    int ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("program ") + name + ": " + log);
    }
    return p;
}

// The limit display's GLSL program: vertex, tessellation control and
// evaluation shaders (Osd's patch basis, OSD_PATCH_BASIS_GLSL), surface.frag.
unsigned linkLimit() {
    std::string const header = "#version 400 core\n";
    std::string const basis = "#define OSD_PATCH_BASIS_GLSL\n" +
                              OpenSubdiv::Osd::GLSLPatchShaderSource::GetPatchBasisShaderSource();
    unsigned v = compile(GL_VERTEX_SHADER, header + kShaderLimitVert, "limit.vert");
    unsigned c = compile(GL_TESS_CONTROL_SHADER, header + kShaderLimitTesc, "limit.tesc");
    unsigned e =
        compile(GL_TESS_EVALUATION_SHADER, header + basis + kShaderLimitTese, "limit.tese");
    unsigned f = compile(GL_FRAGMENT_SHADER, header + kShaderColormapGlsl + kShaderSurfaceFrag,
                         "surface.frag");
    unsigned p = gl.CreateProgram();
    for (unsigned s : {v, c, e, f})
        gl.AttachShader(p, s);
    gl.LinkProgram(p);
    for (unsigned s : {v, c, e, f})
        gl.DeleteShader(s);
    int ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("program limit: ") + log);
    }
    return p;
}

int loc(unsigned program, char const* name) {
    return gl.GetUniformLocation(program, name);
}

// Surface fragment modes (shaders/surface.frag).
enum SurfaceMode { kShaded = 0, kGauss = 1, kMean = 2, kLines = 3, kFlat = 4, kTexture = 5 };

// The texture display's checker: squares of 1/16 of UV space.
constexpr float kChecksPerUnit = 16.0f;

}  // namespace

Renderer::Renderer() {
    _surfaceProgram = link(kShaderSurfaceVert, kShaderSurfaceFrag, "surface");
    _lineProgram = link(kShaderLineVert, kShaderLineFrag, "line");
    _overlayProgram = link(kShaderOverlayVert, kShaderOverlayFrag, "overlay");
    if (gl.HasTessellation()) {
        _limitProgram = linkLimit();
    }
    // Font atlas: the 95 glyphs side by side, one byte per texel.
    int const w = 95 * kFontWidth, h = kFontHeight;
    std::vector<unsigned char> texels(size_t(w) * h);
    for (int g = 0; g < 95; ++g)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < kFontWidth; ++x)
                texels[size_t(y) * w + g * kFontWidth + x] =
                    (kFontBits[g][y] >> (7 - x)) & 1 ? 255 : 0;
    gl.GenTextures(1, &_fontTexture);
    gl.BindTexture(GL_TEXTURE_2D, _fontTexture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, texels.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.GenVertexArrays(1, &_patchVao);
    gl.GenVertexArrays(1, &_overlayVao);
    gl.GenBuffers(1, &_overlayVbo);
    gl.BindVertexArray(_overlayVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, _overlayVbo);
    GLsizei const stride = sizeof(OverlayVertex);
    int const sizes[4] = {2, 2, 4, 1}, offsets[4] = {0, 2, 4, 8};
    for (int a = 0; a < 4; ++a) {
        gl.EnableVertexAttribArray(a);
        gl.VertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                               reinterpret_cast<void const*>(sizeof(float) * offsets[a]));
    }
    gl.BindVertexArray(0);
    CheckGl("Renderer::Renderer");
}

Renderer::~Renderer() {
    gl.DeleteProgram(_surfaceProgram);
    gl.DeleteProgram(_lineProgram);
    gl.DeleteProgram(_overlayProgram);
    if (_limitProgram)
        gl.DeleteProgram(_limitProgram);
    gl.DeleteTextures(1, &_fontTexture);
    gl.DeleteBuffers(1, &_overlayVbo);
    gl.DeleteVertexArrays(1, &_overlayVao);
    gl.DeleteVertexArrays(1, &_patchVao);
}

void Renderer::Draw(ViewerState const& state, Scene const& scene, MeshBuffers const& buffers,
                    HudTimings const& timings, int width, int height, float uiScale) {
    gl.Viewport(0, 0, width, height);
    gl.ClearColor(0.16f, 0.17f, 0.2f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.Enable(GL_PROGRAM_POINT_SIZE);

    Mat4 const view = ViewMatrix(state.camera);
    float const radius = scene.GetBounds().Radius();
    DisplayMode const d = state.display;
    if (d == DisplayMode::Limit && state.limitDraw == LimitDraw::Glsl && !_limitProgram &&
        !_warnedNoTessellation) {
        std::fprintf(stderr,
                     "osd_viewer: no tessellation shaders in this GL %d.%d context: the limit "
                     "display uses the CPU tessellation\n",
                     gl.majorVersion, gl.minorVersion);
        _warnedNoTessellation = true;
    }
    auto views = LayoutViewports(buffers.GetNumSurfaces(), width, height);
    for (int i = 0; i < buffers.GetNumSurfaces(); ++i) {
        ViewportRect const& vp = views[i];
        gl.Viewport(vp.x, vp.y, vp.width, vp.height);
        Mat4 const proj =
            ProjectionMatrix(state.camera, float(vp.width) / float(vp.height), radius);
        SurfaceBuffers const& b = buffers.GetSurface(i);

        // Faces: every mode but wire/cage shades them; wire and cage fill in a flat
        // colour behind the lines (hidden-line look), pushed back by polygon offset.
        gl.UseProgram(_surfaceProgram);
        gl.UniformMatrix4fv(loc(_surfaceProgram, "modelView"), 1, GL_FALSE, view.data());
        gl.UniformMatrix4fv(loc(_surfaceProgram, "projection"), 1, GL_FALSE, proj.data());
        int mode = kShaded;
        float scale = 1.0f;
        if (d == DisplayMode::Gauss)
            mode = kGauss, scale = scene.GetGaussScale();
        if (d == DisplayMode::Mean)
            mode = kMean, scale = scene.GetMeanScale();
        if (d == DisplayMode::Lines)
            mode = kLines;
        if (d == DisplayMode::Wire)
            mode = kFlat;
        if (d == DisplayMode::Limit && state.limitColor == LimitColor::Gauss)
            mode = kGauss, scale = scene.GetGaussScale();
        if (d == DisplayMode::Limit && state.limitColor == LimitColor::Mean)
            mode = kMean, scale = scene.GetMeanScale();
        // The texture display on a surface without UVs falls back to the shaded
        // one (the HUD says "no UVs").
        bool const textured = d == DisplayMode::Texture && b.cornerVao;
        if (textured)
            mode = kTexture;
        gl.Uniform1i(loc(_surfaceProgram, "mode"), mode);
        gl.Uniform1f(loc(_surfaceProgram, "checks"), kChecksPerUnit);
        gl.Uniform1f(loc(_surfaceProgram, "scale"), scale);
        gl.Uniform1f(loc(_surfaceProgram, "stripes"), 18.0f);
        if (d == DisplayMode::Wire)
            gl.Uniform3f(loc(_surfaceProgram, "baseColor"), 0.9f, 0.9f, 0.88f);
        else if (d == DisplayMode::Cage)
            gl.Uniform3f(loc(_surfaceProgram, "baseColor"), 0.55f, 0.6f, 0.7f);
        else
            gl.Uniform3f(loc(_surfaceProgram, "baseColor"), 0.78f, 0.74f, 0.66f);
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PolygonOffset(1.0f, 1.0f);
        if (UsesGlslPatches(state, scene, buffers, i)) {
            drawPatches(state, scene.GetSurface(i), b, view, proj, mode, scale);
        } else if (textured) {
            gl.BindVertexArray(b.cornerVao);
            gl.DrawElements(GL_TRIANGLES, b.numCornerTriangleIndices, GL_UNSIGNED_INT, nullptr);
        } else {
            gl.BindVertexArray(b.vao);
            gl.DrawElements(GL_TRIANGLES, b.numTriangleIndices, GL_UNSIGNED_INT, nullptr);
        }
        gl.Disable(GL_POLYGON_OFFSET_FILL);

        gl.UseProgram(_lineProgram);
        gl.UniformMatrix4fv(loc(_lineProgram, "modelView"), 1, GL_FALSE, view.data());
        gl.UniformMatrix4fv(loc(_lineProgram, "projection"), 1, GL_FALSE, proj.data());
        if (d == DisplayMode::Wire) {
            gl.Uniform4f(loc(_lineProgram, "color"), 0.1f, 0.12f, 0.2f, 1.0f);
            gl.BindVertexArray(b.lineVao);
            gl.DrawElements(GL_LINES, b.numEdgeIndices, GL_UNSIGNED_INT, nullptr);
        }
        if (d == DisplayMode::Cage || state.showCageOverlay) {
            // The cage may lie outside the surface: draw it on top, dimmed where hidden.
            gl.BindVertexArray(buffers.GetCageVao());
            gl.Uniform4f(loc(_lineProgram, "color"), 0.95f, 0.75f, 0.2f, 1.0f);
            gl.Uniform1f(loc(_lineProgram, "pointSize"), 4.0f * uiScale);
            gl.DrawElements(GL_LINES, buffers.GetNumCageIndices(), GL_UNSIGNED_INT, nullptr);
            gl.DrawArrays(GL_POINTS, 0, buffers.GetNumCageVertices());
            gl.DepthFunc(GL_GREATER);
            gl.Uniform4f(loc(_lineProgram, "color"), 0.6f, 0.45f, 0.15f, 1.0f);
            gl.DrawElements(GL_LINES, buffers.GetNumCageIndices(), GL_UNSIGNED_INT, nullptr);
            gl.DepthFunc(GL_LEQUAL);
        }
    }
    gl.BindVertexArray(0);
    gl.Viewport(0, 0, width, height);

    Overlay overlay(uiScale);
    HudTimings t = timings;
    t.limitDrawNote = buffers.GetLimitDrawNote();
    t.glslLimitRefused = buffers.IsGlslLimitRefused();
    BuildHud(&overlay, state, scene, t, width, height, buffers.GetGpuNote());
    drawOverlay(overlay, width, height);
    CheckGl("Renderer::Draw");
}

bool Renderer::UsesGlslPatches(ViewerState const& state, Scene const& scene,
                               MeshBuffers const& buffers, int i) const {
    return state.display == DisplayMode::Limit && state.limitDraw == LimitDraw::Glsl &&
           _limitProgram && i < scene.GetNumSurfaces() && scene.GetSurface(i).IsLimit() &&
           buffers.GetSurface(i).limitPointsTex;
}

void Renderer::drawPatches(ViewerState const& state, Surface const& surface,
                           SurfaceBuffers const& b, Mat4 const& view, Mat4 const& proj, int mode,
                           float scale) {
    unsigned const p = _limitProgram;
    gl.UseProgram(p);
    gl.UniformMatrix4fv(loc(p, "modelView"), 1, GL_FALSE, view.data());
    gl.UniformMatrix4fv(loc(p, "projection"), 1, GL_FALSE, proj.data());
    gl.Uniform1i(loc(p, "mode"), mode);
    gl.Uniform1f(loc(p, "scale"), scale);
    gl.Uniform1f(loc(p, "stripes"), 18.0f);
    gl.Uniform3f(loc(p, "baseColor"), 0.78f, 0.74f, 0.66f);
    gl.Uniform1i(loc(p, "numPoints"), surface.GetPatchTable()->GetNumPoints());
    unsigned const textures[4] = {b.limitPointsTex, b.limitIndicesTex, b.limitParamsTex,
                                  b.limitLevelsTex};
    char const* const names[4] = {"points", "patchIndices", "patchParams", "tessLevels"};
    for (int k = 0; k < 4; ++k) {
        gl.ActiveTexture(GL_TEXTURE1 + k);
        gl.BindTexture(GL_TEXTURE_BUFFER, textures[k]);
        gl.Uniform1i(loc(p, names[k]), 1 + k);
    }
    gl.BindVertexArray(_patchVao);
    gl.PatchParameteri(GL_PATCH_VERTICES, 1);
    // The draws MeshBuffers planned: runs of one patch array of at most
    // kMaxTessVerticesPerDraw tessellated vertices (Mesa's draw module wraps
    // its 16-bit indices past 65,536 in one draw).
    for (PatchDraw const& d : b.limitDraws) {
        gl.Uniform1i(loc(p, "patchType"), d.type);
        gl.Uniform1i(loc(p, "stride"), d.stride);
        gl.Uniform1i(loc(p, "indexBase"), d.indexBase);
        gl.Uniform1i(loc(p, "primitiveIdBase"), d.primitiveIdBase);
        gl.DrawArrays(GL_PATCHES, 0, d.count);
    }
    for (int k = 0; k < 4; ++k) {
        gl.ActiveTexture(GL_TEXTURE1 + k);
        gl.BindTexture(GL_TEXTURE_BUFFER, 0);
    }
    gl.ActiveTexture(GL_TEXTURE0);
    (void)state;
}

void Renderer::drawOverlay(Overlay const& overlay, int width, int height) {
    auto const& v = overlay.GetVertices();
    if (v.empty())
        return;
    gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.UseProgram(_overlayProgram);
    gl.Uniform2f(loc(_overlayProgram, "viewport"), float(width), float(height));
    gl.Uniform1i(loc(_overlayProgram, "font"), 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, _fontTexture);
    gl.BindVertexArray(_overlayVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, _overlayVbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(OverlayVertex)), v.data(),
                  GL_STREAM_DRAW);
    gl.DrawArrays(GL_TRIANGLES, 0, (GLsizei)v.size());
    gl.BindVertexArray(0);
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
}

}  // namespace viewer
}  // namespace far_polar
