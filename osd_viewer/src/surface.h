//
// far_polar osd_viewer -- one scheme's refined surface, evaluated through Osd (no GL).
//
// A Surface owns a far_polar::PolarRefiner for one control mesh, scheme and
// level, the Far stencil tables built from it, and Osd::CpuVertexBuffers.
// Evaluate() runs Osd::CpuEvaluator::EvalStencils over the chained layout
// [S_0 | S_1 | ... | S_L] (PolarBufferLayout): control points, the Fourier
// table (moments of S_0), then one table per level. The limit stencils of the
// level-L vertices (CreateLimitRows -> FromLimitRows, a Far::LimitStencilTable
// over S_L) are evaluated by the same evaluator into position, du, dv, duu,
// duv and dvv buffers; curvature comes from those derivatives.
//
// With UVs (the --display texture mode, a mesh with face-varying channel 0)
// a second chain of the same layout refines the channel's values
// (PolarStencilTableFactory with Far's INTERPOLATE_FACE_VARYING: Far's
// face-varying rules, C2PS where the channel is continuous at a pole),
// evaluated once by Osd::CpuEvaluator (2 floats per value). The drawn corners
// are the distinct (vertex, value) pairs of the visible level-L faces: a vertex
// on a UV seam is split into one corner per value, each with the vertex's
// position, normal and curvature, so seams stay seams.
//
// A limit Surface (the --display limit mode, and --display texture with
// --texture-surface limit) instead builds the scheme's
// patch table (far_polar::PolarPatchTableFactory; for Catmark, Far's own
// patches through the same factory) and tessellates every ptex face on an
// N x N grid on the CPU: Osd::CpuEvaluator::EvalStencils fills the patch
// table's point space, Osd::CpuEvaluator::EvalPatches evaluates position and
// first and second derivatives at the grid's patch coordinates, so curvature
// exists everywhere (Far's Gregory end caps and boundary patches included).
// With UVs its samples are also the UV corners: channel 0's face-varying
// patches evaluated at each sample (Osd::CpuEvaluator::EvalPatchesFaceVarying).
//
#ifndef FAR_POLAR_VIEWER_SURFACE_H
#define FAR_POLAR_VIEWER_SURFACE_H

#include <far_polar/controlMesh.h>
#include <far_polar/polarPatchMap.h>
#include <far_polar/polarPatchTable.h>
#include <far_polar/polarRefiner.h>
#include <far_polar/polarStencilTableFactory.h>

#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

namespace far_polar {
namespace viewer {

/// \brief Milliseconds of the steady clock since \p t0 (the HUD's timings).
inline double MsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// \brief One stencil pass in the chained buffer (offsets in elements of 3 floats).
struct EvalStep {
    OpenSubdiv::Far::StencilTable const* table = nullptr;
    int srcOffset = 0;  ///< first element the table's control indices count from
    int dstOffset = 0;  ///< first element written
};

/// \brief The per-vertex values of level L, all from Osd evaluation.
struct SurfaceValues {
    std::vector<float> positions;  ///< refined level-L positions (3 per vertex)
    std::vector<float> normals;    ///< unit limit normals (du x dv), 3 per vertex
    std::vector<float> gaussian;   ///< limit Gaussian curvature
    std::vector<float> mean;       ///< limit mean curvature, > 0 where convex (sphere > 0)
    std::vector<unsigned char> hasCurvature;  ///< 0 at Catmark-kind vertices (no 2nd derivatives)
};

class Surface {
public:
    /// \brief Refines \p mesh to \p level with \p scheme and builds the tables;
    /// with \p withUVs and a face-varying channel 0, also its UV corners.
    /// With \p preparePoles the refiner prepares the poles first
    /// (PolarRefinerOptions::preparePoles): its levels are over the prepared
    /// cage, Evaluate() still takes \p mesh's (the original) control points.
    /// \note Throws far_polar::Error for a mesh the refiner rejects.
    Surface(ControlMesh const& mesh, PolarRefiner::Scheme scheme, int level, bool withUVs = false,
            bool preparePoles = false);

    /// \brief The limit surface of \p mesh with \p scheme from its patch
    /// table, tessellated on a \p rate x \p rate grid of every ptex face
    /// (CPU tessellation through Osd::CpuEvaluator::EvalPatches).
    /// \note Throws far_polar::Error when the patch table cannot be built.
    /// With \p preparePoles: the patch table of the prepared cage, evaluated
    /// from the original control points (PrepareControlPoints()). With
    /// \p withUVs and a face-varying channel 0: the table's face-varying
    /// patches too, and one UV corner per sample (the channel's limit there,
    /// Osd::CpuEvaluator::EvalPatchesFaceVarying at the sample's PatchCoord;
    /// each ptex face's grid is its own, so seams stay seams).
    static std::unique_ptr<Surface> CreateLimit(ControlMesh const& mesh,
                                                PolarRefiner::Scheme scheme, int rate,
                                                bool preparePoles = false, bool withUVs = false);
    ~Surface();

    /// \brief Evaluates everything from \p control (3 floats per control vertex).
    ///
    /// Near a C2PS pole the level-L rings are tiny (2^-L of the control
    /// rings), so second derivatives of positions of size 1 in float are
    /// rounding noise there. The derivatives of the level-L vertices within
    /// the pole's control 2-link radius are therefore taken from a second
    /// evaluation of the same chain about the level-L pole (control points
    /// minus its position: coordinates of the rings' own size), the limit
    /// stencils summed in double; the drawn positions are the plain chain's.
    void Evaluate(float const* control);

    SurfaceValues const& GetValues() const { return _values; }
    PolarRefiner const& GetRefiner() const { return *_refiner; }
    int GetLevelData() const { return _level; }
    int GetNumControlVertices() const { return _numControl; }
    int GetNumVertices() const { return _numVertices; }
    int GetNumFaces() const { return _numFaces; }
    int GetNumPoles() const { return _refiner->GetNumPoles(); }

    /// Whether this is a limit (patch table) surface; then the steps are empty.
    bool IsLimit() const { return _patches != nullptr; }
    /// The patch table of a limit surface (null otherwise).
    PolarPatchTable const* GetPatchTable() const { return _patches.get(); }
    /// The tessellation rate of a limit surface (segments per ptex face edge).
    int GetTessellationRate() const { return _rate; }
    /// A limit surface's point space as last evaluated, in double split into
    /// two floats: GetNumPoints() high parts (3 floats each), then the low
    /// parts (the double minus the high part): what the GLSL patch drawing reads.
    float const* GetLimitPoints() const { return _pointsHiLo.data(); }

    /// Triangles of the level-L faces (quads split in two, pole triangles as they are).
    std::vector<uint32_t> const& GetTriangles() const { return _triangles; }
    /// Unique edges of the level-L faces, 2 indices each.
    std::vector<uint32_t> const& GetEdges() const { return _edges; }

    /// Whether the UV corners were built (withUVs and a channel 0).
    bool HasUVs() const { return !_cornerVertex.empty(); }
    /// Level-L values of channel 0 (internal::PolarLevel::fvar[0].numValues).
    int GetNumUVValues() const { return _numUVValues; }
    /// The drawn corners: the level-L vertex of each (its position, normal, curvature).
    std::vector<uint32_t> const& GetCornerVertices() const { return _cornerVertex; }
    /// The UV of each corner (2 floats), from the face-varying chain through Osd.
    std::vector<float> const& GetCornerUVs() const { return _cornerUV; }
    /// Triangles over the corners (the same triangles as GetTriangles()).
    std::vector<uint32_t> const& GetCornerTriangles() const { return _cornerTriangles; }
    /// Milliseconds of the UV chain's Osd evaluation.
    double GetUVMs() const { return _uvMs; }

    /// The stencil passes that take control points to level L, in order.
    std::vector<EvalStep> const& GetSteps() const { return _steps; }
    int GetChainSize() const { return _chainSize; }      ///< elements of [S_0 | ... | S_L]
    int GetLevelOffset() const { return _levelOffset; }  ///< first element of level L

    /// Milliseconds of the last Evaluate(): refinement stencils, limit stencils.
    double GetRefineMs() const { return _refineMs; }
    double GetLimitMs() const { return _limitMs; }
    double GetBuildMs() const { return _buildMs; }  ///< refiner + tables
    /// Level-L vertices whose derivatives the last Evaluate() took from the
    /// chain evaluated about their pole (see Evaluate()), and its milliseconds.
    int GetNumPoleRegionVertices() const { return _numPoleRegionVertices; }
    double GetPoleRegionMs() const { return _poleMs; }

private:
    struct LimitTag {};
    Surface(LimitTag, ControlMesh const& mesh, PolarRefiner::Scheme scheme, int rate,
            bool preparePoles, bool withUVs);
    void buildTopology();
    void buildUVs(ControlMesh const& mesh);
    void buildLimitSamples();
    void buildLimitUVs();
    void evaluateLimit(float const* control);
    void refinePoleRegions(float const* control, std::vector<int>* slot,
                           std::vector<std::array<double, 15>>* derivs);

    int _level = 0;
    int _numControl = 0, _numVertices = 0, _numFaces = 0;
    std::unique_ptr<PolarRefiner> _refiner;
    PolarStencilChain _stencils;  // per-level chain with limit stencils over S_L
    std::vector<EvalStep> _steps;
    int _chainSize = 0, _levelOffset = 0, _extendedSize = 0;
    int _level0Offset = 0;  // first element of S_0 (behind the control points when prepared)
    std::unique_ptr<OpenSubdiv::Osd::CpuVertexBuffer> _chain;
    std::unique_ptr<OpenSubdiv::Osd::CpuVertexBuffer> _limit[6];  // P, du, dv, duu, duv, dvv
    std::unique_ptr<OpenSubdiv::Osd::CpuVertexBuffer> _local;     // the chain about a pole
    int _numPoleRegionVertices = 0;  // last Evaluate(): vertices re-evaluated about a pole
    double _poleMs = 0;              // and its milliseconds
    std::vector<uint32_t> _triangles, _edges;
    SurfaceValues _values;
    double _refineMs = 0, _limitMs = 0, _buildMs = 0;
    // UV corners (withUVs).
    int _numUVValues = 0;
    std::vector<uint32_t> _cornerVertex, _cornerTriangles;
    std::vector<float> _cornerUV;
    double _uvMs = 0;

    // Limit surfaces only.
    struct CoordBuffer {
        std::vector<OpenSubdiv::Osd::PatchCoord> coords;
        OpenSubdiv::Osd::PatchCoord* BindCpuBuffer() { return coords.data(); }
    };
    int _rate = 0;
    std::unique_ptr<PolarPatchTable const> _patches;
    std::unique_ptr<OpenSubdiv::Far::StencilTableReal<float> const> _momentTable, _localTable;
    std::unique_ptr<OpenSubdiv::Osd::CpuVertexBuffer> _points;
    std::vector<float> _pointsHiLo;  // the double point space as high and low floats
    struct NudgedCoord {
        PolarPatchTable::PatchHandle handle;
        double s, t;
    };
    CoordBuffer _coords;                     // one per sample
    std::vector<int> _nudged;                // polar samples: derivatives from _nudgedCoords
    std::vector<NudgedCoord> _nudgedCoords;  // evaluated in double (beside the pole at a pole)
    std::vector<int> _gridStart;             // first sample of each tessellated ptex face
    std::vector<int> _gridRate;              // its rate
};

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_SURFACE_H
