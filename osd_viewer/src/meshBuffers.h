//
// far_polar osd_viewer -- GL buffers of the scene, uploaded when dirty.
//
// Positions come from Osd: the level-L block of the Osd::CpuVertexBuffer the
// Surface evaluated (uploaded here), or the Osd::GLVertexBuffer that
// Osd::GLComputeEvaluator wrote (bound directly, no copy). Normals and
// curvature come from the Osd-evaluated limit stencils. Nothing here
// computes geometry. The texture display's corner buffers copy the CPU
// evaluation's values of each corner's vertex (also with the GL evaluator).
//
#ifndef FAR_POLAR_VIEWER_MESH_BUFFERS_H
#define FAR_POLAR_VIEWER_MESH_BUFFERS_H

#include "state.h"

#include <memory>
#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

class Scene;
class Surface;
class OsdGlCompute;

/// \brief One glDrawArrays(GL_PATCHES) of the GLSL limit draw: \p count
/// patches of one patch array from its patch \p first.
struct PatchDraw {
    int type = 0;             ///< Far::PatchDescriptor::Type of the array
    int stride = 0;           ///< control points per patch
    int indexBase = 0;        ///< the first patch's first index
    int primitiveIdBase = 0;  ///< the first patch's index in the table
    int count = 0;            ///< patches drawn
};

/// \brief The most tessellated vertices one GLSL limit draw may make. Mesa's
/// draw module (llvmpipe, softpipe) numbers the tessellation evaluation
/// output of one draw with 16-bit indices (draw_tess.c: uint16_t elts), so a
/// draw of more than 65,536 domain points wraps them onto other patches'
/// vertices: the sheets across a 64 x 32 UV sphere. Half of that keeps a margin.
constexpr int kMaxTessVerticesPerDraw = 32768;

/// \brief Domain points of a quad patch tessellated at \p level (equal
/// spacing, all levels equal), rounded up to 4 as Mesa stores them.
int TessellatedVertices(float level);

/// \brief Splits \p levels (one tessellation level per patch) of the patch
/// array [\p first, \p first + levels.size()) into runs of at most \p budget
/// tessellated vertices (a patch alone over the budget is a run of its own);
/// returns the runs' patch counts.
std::vector<int> SplitByTessellatedVertices(std::vector<float> const& levels, int budget);

/// \brief The GL objects of one surface.
struct SurfaceBuffers {
    unsigned vao = 0, lineVao = 0;
    unsigned positions = 0, normals = 0, curvature = 0, triangles = 0, edges = 0;
    int numTriangleIndices = 0, numEdgeIndices = 0;
    std::unique_ptr<OsdGlCompute> gpu;  ///< set while the GL compute evaluator is in use
    // Texture display (Surface::HasUVs()): one vertex per corner (a vertex split
    // at UV seams), its position, normal and curvature gathered from the
    // vertex's, its UV from the face-varying chain.
    unsigned cornerVao = 0;
    unsigned cornerPositions = 0, cornerNormals = 0, cornerCurvature = 0, cornerUVs = 0,
             cornerTriangles = 0;
    int numCornerTriangleIndices = 0;
    // Limit surfaces, GLSL patch drawing: the patch table as texture buffers.
    unsigned limitPoints = 0, limitIndices = 0, limitParams = 0, limitLevels = 0;  ///< buffers
    unsigned limitPointsTex = 0, limitIndicesTex = 0, limitParamsTex = 0,
             limitLevelsTex = 0;        ///< their textures
    std::vector<PatchDraw> limitDraws;  ///< the draws of the GLSL path (empty: CPU path)
    SurfaceBuffers();
    ~SurfaceBuffers();
};

class MeshBuffers {
public:
    /// \param osdGL  whether libosdGPU's GL classes work in this context (GLX, GL >= 4.3)
    explicit MeshBuffers(bool osdGL) : _osdGL(osdGL) {}
    ~MeshBuffers();
    MeshBuffers(MeshBuffers const&) = delete;
    MeshBuffers& operator=(MeshBuffers const&) = delete;

    /// \brief Uploads what changed since the last call (topology or positions
    /// versions of \p scene, or the evaluator choice in \p state).
    void Update(Scene const& scene, ViewerState& state);

    int GetNumSurfaces() const { return (int)_surfaces.size(); }
    SurfaceBuffers const& GetSurface(int i) const { return *_surfaces[i]; }
    unsigned GetCageVao() const { return _cageVao; }
    int GetNumCageIndices() const { return _numCageIndices; }
    int GetNumCageVertices() const { return _numCageVertices; }

    /// Milliseconds of the last GL compute evaluation (< 0 when not used).
    double GetGpuEvalMs() const { return _gpuMs; }
    /// Why the GL compute evaluator is not available ("" when it is).
    std::string const& GetGpuNote() const { return _gpuNote; }
    /// How the GLSL limit draw was split into draws, or which GL limit made it
    /// fall back to the CPU tessellation ("" outside the limit display).
    std::string const& GetLimitDrawNote() const { return _limitNote; }
    /// Whether a GL limit of this context ruled the GLSL limit draw out.
    bool IsGlslLimitRefused() const { return _limitRefused; }

private:
    void release();
    void uploadTopology(Scene const& scene);
    void uploadValues(Scene const& scene, ViewerState& state);
    void uploadPatchTable(Surface const& surf, SurfaceBuffers* b);

    bool _osdGL;
    std::vector<std::unique_ptr<SurfaceBuffers>> _surfaces;
    unsigned _cageVao = 0, _cagePositions = 0, _cageEdges = 0;
    int _numCageIndices = 0, _numCageVertices = 0;
    int _topologyVersion = -1, _positionsVersion = -1;
    EvaluatorKind _evaluator = EvaluatorKind::Cpu;
    double _gpuMs = -1;
    std::string _gpuNote;
    std::string _limitNote;
    bool _limitRefused = false;
    int _limitDrawCount = 0;       // GLSL limit draws of all surfaces
    long long _limitVertices = 0;  // their tessellated vertices
};

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_MESH_BUFFERS_H
