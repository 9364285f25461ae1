//
// far_polar osd_viewer -- GL buffers of the scene, uploaded when dirty.
//
#include "meshBuffers.h"
#include "glApi.h"
#include "osdGlCompute.h"
#include "scene.h"

#include <opensubdiv/far/patchDescriptor.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

namespace far_polar {
namespace viewer {

namespace Osd = OpenSubdiv::Osd;

namespace {

unsigned makeBuffer(GLenum target, size_t bytes, void const* data) {
    unsigned b = 0;
    gl.GenBuffers(1, &b);
    gl.BindBuffer(target, b);
    gl.BufferData(target, GLsizeiptr(bytes), data, GL_DYNAMIC_DRAW);
    return b;
}

void attrib(unsigned index, unsigned buffer, int size, size_t byteOffset = 0) {
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.EnableVertexAttribArray(index);
    gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, 0,
                           reinterpret_cast<void const*>(byteOffset));
}

void deleteBuffer(unsigned* b) {
    if (*b)
        gl.DeleteBuffers(1, b);
    *b = 0;
}

}  // namespace

SurfaceBuffers::SurfaceBuffers() = default;
SurfaceBuffers::~SurfaceBuffers() = default;

MeshBuffers::~MeshBuffers() {
    release();
}

void MeshBuffers::release() {
    for (auto& s : _surfaces) {
        s->gpu.reset();
        for (unsigned* b :
             {&s->positions, &s->normals, &s->curvature, &s->triangles, &s->edges, &s->limitPoints,
              &s->limitIndices, &s->limitParams, &s->limitLevels, &s->cornerPositions,
              &s->cornerNormals, &s->cornerCurvature, &s->cornerUVs, &s->cornerTriangles})
            deleteBuffer(b);
        for (unsigned* t :
             {&s->limitPointsTex, &s->limitIndicesTex, &s->limitParamsTex, &s->limitLevelsTex})
            if (*t) {
                gl.DeleteTextures(1, t);
                *t = 0;
            }
        gl.DeleteVertexArrays(1, &s->vao);
        gl.DeleteVertexArrays(1, &s->lineVao);
        if (s->cornerVao)
            gl.DeleteVertexArrays(1, &s->cornerVao);
    }
    _surfaces.clear();
    if (_cageVao)
        gl.DeleteVertexArrays(1, &_cageVao);
    _cageVao = 0;
    deleteBuffer(&_cagePositions);
    deleteBuffer(&_cageEdges);
}

void MeshBuffers::uploadTopology(Scene const& scene) {
    release();
    _limitNote.clear();
    _limitRefused = false;
    _limitDrawCount = 0;
    _limitVertices = 0;
    for (int i = 0; i < scene.GetNumSurfaces(); ++i) {
        Surface const& surf = scene.GetSurface(i);
        auto b = std::make_unique<SurfaceBuffers>();
        size_t n = size_t(surf.GetNumVertices());
        b->positions = makeBuffer(GL_ARRAY_BUFFER, n * 12, nullptr);
        b->normals = makeBuffer(GL_ARRAY_BUFFER, n * 12, nullptr);
        b->curvature = makeBuffer(GL_ARRAY_BUFFER, n * 12, nullptr);
        auto const& tri = surf.GetTriangles();
        auto const& edges = surf.GetEdges();
        b->numTriangleIndices = (int)tri.size();
        b->numEdgeIndices = (int)edges.size();
        gl.GenVertexArrays(1, &b->vao);
        gl.BindVertexArray(b->vao);
        b->triangles = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, tri.size() * 4, tri.data());
        attrib(0, b->positions, 3);
        attrib(1, b->normals, 3);
        attrib(2, b->curvature, 3);
        gl.GenVertexArrays(1, &b->lineVao);
        gl.BindVertexArray(b->lineVao);
        b->edges = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, edges.size() * 4, edges.data());
        attrib(0, b->positions, 3);
        if (surf.HasUVs()) {
            size_t nc = surf.GetCornerVertices().size();
            auto const& ct = surf.GetCornerTriangles();
            b->numCornerTriangleIndices = (int)ct.size();
            gl.GenVertexArrays(1, &b->cornerVao);
            gl.BindVertexArray(b->cornerVao);
            b->cornerTriangles = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, ct.size() * 4, ct.data());
            b->cornerPositions = makeBuffer(GL_ARRAY_BUFFER, nc * 12, nullptr);
            b->cornerNormals = makeBuffer(GL_ARRAY_BUFFER, nc * 12, nullptr);
            b->cornerCurvature = makeBuffer(GL_ARRAY_BUFFER, nc * 12, nullptr);
            b->cornerUVs = makeBuffer(GL_ARRAY_BUFFER, nc * 8, surf.GetCornerUVs().data());
            attrib(0, b->cornerPositions, 3);
            attrib(1, b->cornerNormals, 3);
            attrib(2, b->cornerCurvature, 3);
            attrib(3, b->cornerUVs, 2);
        }
        if (surf.IsLimit() && gl.HasTessellation())
            uploadPatchTable(surf, b.get());
        _surfaces.push_back(std::move(b));
    }
    auto const& cage = scene.GetCageEdges();
    _numCageIndices = (int)cage.size();
    _numCageVertices = scene.GetMesh().numVertices;
    gl.GenVertexArrays(1, &_cageVao);
    gl.BindVertexArray(_cageVao);
    _cageEdges = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, cage.size() * 4, cage.data());
    _cagePositions = makeBuffer(GL_ARRAY_BUFFER, size_t(_numCageVertices) * 12, nullptr);
    attrib(0, _cagePositions, 3);
    gl.BindVertexArray(0);
    if (_limitDrawCount > 0 && !_limitRefused) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "GLSL: %d draws of <= %d tessellated vertices each (%lld in all)",
                      _limitDrawCount, kMaxTessVerticesPerDraw, _limitVertices);
        _limitNote = buf;
    }
    CheckGl("MeshBuffers::uploadTopology");
}

int TessellatedVertices(float level) {
    int const n = int(std::ceil(level)) + 1;
    return (n * n + 3) / 4 * 4;
}

std::vector<int> SplitByTessellatedVertices(std::vector<float> const& levels, int budget) {
    std::vector<int> runs;
    int count = 0, vertices = 0;
    for (float level : levels) {
        int const v = TessellatedVertices(level);
        if (count > 0 && vertices + v > budget) {
            runs.push_back(count);
            count = 0, vertices = 0;
        }
        ++count, vertices += v;
    }
    if (count > 0)
        runs.push_back(count);
    return runs;
}

namespace {

// Tessellation level per patch: the rate of its ptex face (N on a quad's,
// N/2 on a sub-face of a non-quad) over the patch's extent in it: 2^depth
// (Far's depth counts the sub-face as one level); a pole-corner patch of
// level m (depth 0, its own (s, t)) spans 2^(1-m) of its corner's ptex square.
std::vector<float> patchLevels(PolarPatchTable const& T, int N) {
    std::vector<float> levels(T.GetNumPatches());
    for (int k = 0; k < T.GetNumPatches(); ++k) {
        Osd::PatchParam const& pp = T.GetPatchParams()[k];
        int depth = pp.GetDepth();
        float level = 0;
        if (T.GetPatchKind(k) != PolarPatchKind::Far && depth == 0)
            level = std::ldexp(float(N), -T.GetPatchLevel(k));  // a pole corner's
        else if (pp.NonQuadRoot())
            level = std::ldexp(float(N) / 2.0f, 1 - depth);  // a sub-face's N/2
        else
            level = std::ldexp(float(N), -depth);
        levels[k] = std::max(1.0f, level);
    }
    return levels;
}

// Which of this context's limits the patch table exceeds ("" when none).
std::string exceededLimit(PolarPatchTable const& T, float maxLevel) {
    int maxTexels = 0, maxTess = 0;
    gl.GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    gl.GetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxTess);
    char buf[200];
    struct Need {
        char const* what;
        long long texels;
    };
    for (Need n : {Need{"point texels", 2LL * T.GetNumPoints()},
                   Need{"patch indices", (long long)T.GetPatchIndices().size()},
                   Need{"patch params", (long long)T.GetNumPatches()}})
        if (n.texels > maxTexels) {
            std::snprintf(buf, sizeof buf, "%lld %s > GL_MAX_TEXTURE_BUFFER_SIZE %d", n.texels,
                          n.what, maxTexels);
            return buf;
        }
    if (maxLevel > float(maxTess)) {
        std::snprintf(buf, sizeof buf, "tessellation level %.0f > GL_MAX_TESS_GEN_LEVEL %d",
                      maxLevel, maxTess);
        return buf;
    }
    return "";
}

}  // namespace

// The patch table as Osd::GLPatchTable holds it: the index and patch-param
// arrays as texture buffers (bytes unchanged), the point space (re-uploaded
// with the values) and each patch's tessellation level; the draws split so
// that none makes more than kMaxTessVerticesPerDraw vertices. Where the table
// exceeds one of the context's limits no textures are made: the CPU
// tessellation is drawn and the HUD says why.
void MeshBuffers::uploadPatchTable(Surface const& surf, SurfaceBuffers* b) {
    PolarPatchTable const& T = *surf.GetPatchTable();
    std::vector<float> levels = patchLevels(T, surf.GetTessellationRate());
    float const maxLevel = levels.empty() ? 0.0f : *std::max_element(levels.begin(), levels.end());
    std::string const refused = exceededLimit(T, maxLevel);
    if (!refused.empty()) {
        _limitRefused = true;
        _limitNote = "GLSL limit draw off (" + refused + "): CPU tessellation drawn";
        std::fprintf(stderr, "osd_viewer: %s\n", _limitNote.c_str());
        return;
    }
    auto texture = [](unsigned buffer, GLenum format) {
        unsigned t = 0;
        gl.GenTextures(1, &t);
        gl.BindTexture(GL_TEXTURE_BUFFER, t);
        gl.TexBuffer(GL_TEXTURE_BUFFER, format, buffer);
        return t;
    };
    b->limitIndices =
        makeBuffer(GL_TEXTURE_BUFFER, T.GetPatchIndices().size() * 4, T.GetPatchIndices().data());
    b->limitParams =
        makeBuffer(GL_TEXTURE_BUFFER, T.GetPatchParams().size() * sizeof(Osd::PatchParam),
                   T.GetPatchParams().data());
    b->limitPoints = makeBuffer(GL_TEXTURE_BUFFER, size_t(T.GetNumPoints()) * 24, nullptr);
    b->limitLevels = makeBuffer(GL_TEXTURE_BUFFER, levels.size() * 4, levels.data());
    b->limitLevelsTex = texture(b->limitLevels, GL_R32F);
    b->limitIndicesTex = texture(b->limitIndices, GL_R32I);
    b->limitParamsTex = texture(b->limitParams, GL_RGB32I);
    b->limitPointsTex = texture(b->limitPoints, GL_RGB32F);
    gl.BindTexture(GL_TEXTURE_BUFFER, 0);

    long long vertices = 0;
    using Descriptor = OpenSubdiv::Far::PatchDescriptor;
    for (Osd::PatchArray const& a : T.GetPatchArrays()) {
        Descriptor::Type const type = a.GetDescriptor().GetType();
        if (type != Descriptor::REGULAR && type != Descriptor::GREGORY_BASIS)
            continue;  // (the factory makes no other kinds)
        int const base = a.GetPrimitiveIdBase();
        std::vector<float> arrayLevels(levels.begin() + base,
                                       levels.begin() + base + a.GetNumPatches());
        int first = 0;
        for (int count : SplitByTessellatedVertices(arrayLevels, kMaxTessVerticesPerDraw)) {
            b->limitDraws.push_back({int(type), a.GetStride(),
                                     a.GetIndexBase() + first * a.GetStride(), base + first,
                                     count});
            first += count;
        }
        for (float l : arrayLevels)
            vertices += TessellatedVertices(l);
    }
    _limitDrawCount += (int)b->limitDraws.size();
    _limitVertices += vertices;
}

void MeshBuffers::uploadValues(Scene const& scene, ViewerState& state) {
    auto const& control = scene.GetControlPositions();
    gl.BindBuffer(GL_ARRAY_BUFFER, _cagePositions);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(control.size() * 4), control.data());
    bool useGpu = state.evaluator == EvaluatorKind::GLCompute;
    if (useGpu && !_osdGL) {
        _gpuNote = "GLComputeEvaluator needs a GLX context with GL 4.3 (CPU used)";
        std::fprintf(stderr, "osd_viewer: %s\n", _gpuNote.c_str());
        state.evaluator = EvaluatorKind::Cpu;
        useGpu = false;
    }
    _gpuMs = -1;
    for (int i = 0; i < scene.GetNumSurfaces(); ++i) {
        Surface const& surf = scene.GetSurface(i);
        SurfaceValues const& v = surf.GetValues();
        SurfaceBuffers& b = *_surfaces[i];
        size_t n = size_t(surf.GetNumVertices());
        std::vector<float> curv(3 * n);
        for (size_t k = 0; k < n; ++k) {
            curv[3 * k] = v.gaussian[k];
            curv[3 * k + 1] = v.mean[k];
            curv[3 * k + 2] = v.hasCurvature[k] ? 1.0f : 0.0f;
        }
        if (b.limitPoints) {
            gl.BindBuffer(GL_TEXTURE_BUFFER, b.limitPoints);
            gl.BufferSubData(GL_TEXTURE_BUFFER, 0,
                             GLsizeiptr(size_t(surf.GetPatchTable()->GetNumPoints()) * 24),
                             surf.GetLimitPoints());
            gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
        }
        gl.BindBuffer(GL_ARRAY_BUFFER, b.normals);
        gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(n * 12), v.normals.data());
        gl.BindBuffer(GL_ARRAY_BUFFER, b.curvature);
        gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(n * 12), curv.data());
        if (b.cornerVao) {
            // Each corner takes its vertex's values (the CPU evaluation's).
            auto const& cv = surf.GetCornerVertices();
            std::vector<float> gathered(3 * cv.size());
            using Source = std::pair<unsigned, std::vector<float> const*>;
            for (auto [buffer, source] :
                 {Source{b.cornerPositions, &v.positions}, Source{b.cornerNormals, &v.normals},
                  Source{b.cornerCurvature, &curv}}) {
                for (size_t k = 0; k < cv.size(); ++k)
                    for (int c = 0; c < 3; ++c)
                        gathered[3 * k + c] = (*source)[3 * size_t(cv[k]) + c];
                gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
                gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(gathered.size() * 4),
                                 gathered.data());
            }
        }
        if (useGpu && surf.IsLimit()) {
            // The limit display evaluates patches on the CPU (no GL stencil chain).
            _gpuNote = "limit display: Osd::CpuEvaluator::EvalPatches (GL compute not used)";
            useGpu = false;
        }
        if (useGpu && !b.gpu) {
            try {
                b.gpu = std::make_unique<OsdGlCompute>(surf);
            } catch (std::exception const& e) {
                _gpuNote = e.what();
                std::fprintf(stderr, "osd_viewer: %s (CPU used)\n", _gpuNote.c_str());
                state.evaluator = EvaluatorKind::Cpu;
                useGpu = false;
            }
        }
        if (useGpu) {
            gl.Finish();
            auto t0 = std::chrono::steady_clock::now();
            b.gpu->Evaluate(control.data());
            gl.Finish();
            _gpuMs = std::max(_gpuMs, 0.0) + std::chrono::duration<double, std::milli>(
                                                 std::chrono::steady_clock::now() - t0)
                                                 .count();
            // Draw straight from Osd's GL buffer: the level-L block of the chain.
            for (unsigned vao : {b.vao, b.lineVao}) {
                gl.BindVertexArray(vao);
                attrib(0, b.gpu->GetVBO(), 3, b.gpu->GetLevelByteOffset());
            }
        } else {
            b.gpu.reset();
            gl.BindBuffer(GL_ARRAY_BUFFER, b.positions);
            gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(n * 12), v.positions.data());
            for (unsigned vao : {b.vao, b.lineVao}) {
                gl.BindVertexArray(vao);
                attrib(0, b.positions, 3);
            }
        }
    }
    gl.BindVertexArray(0);
    CheckGl("MeshBuffers::uploadValues");
}

void MeshBuffers::Update(Scene const& scene, ViewerState& state) {
    bool topology = scene.GetTopologyVersion() != _topologyVersion;
    bool values = topology || scene.GetPositionsVersion() != _positionsVersion ||
                  state.evaluator != _evaluator;
    if (topology)
        uploadTopology(scene);
    if (values)
        uploadValues(scene, state);
    _topologyVersion = scene.GetTopologyVersion();
    _positionsVersion = scene.GetPositionsVersion();
    _evaluator = state.evaluator;
}

}  // namespace viewer
}  // namespace far_polar
