//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// (Internal) The steps of PolarPatchTableFactory::Create (see
// polarPatchTableFactory.h for the construction): options, the rings of every
// pole, Far's adaptive patches on the other faces and their points over
// [control | moments], the polar ring and cap points, the ptex regions, and
// the polar patches. Create runs them in this order.
//
#ifndef FAR_POLAR_SRC_POLAR_PATCH_TABLE_BUILDER_H
#define FAR_POLAR_SRC_POLAR_PATCH_TABLE_BUILDER_H

#include "far_polar/internal/polarPatchData.h"
#include "far_polar/polarPatchTableFactory.h"

#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

namespace far_polar {
namespace internal {

/// Level-0 rows of one pole: links 1, 2, 3 and the faces between them.
struct PoleRings {
    std::vector<int> link1, link2, link3;
    std::vector<int> fan, quad12;  // fan triangle h, quad (q1h, q1h+1, q2h+1, q2h)
};

/// A polar patch's cell: pole p, level m, band k, column j, and the (row,
/// column) of the level-m grid (rows -1..5) of each of its 16 control points.
struct PolarCell {
    int p = 0, m = 0, k = 0, j = 0;
    int cp[16][2];
};

struct FanFace;

/// The point indices of one level's grid (rows -1..5, columns wrapped).
struct LevelGrid {
    int N = 0, ringBase = 0, capBase = 0;
    bool capLevel = false;  // the level-D grid: rows -1 and 0 are the cap's
    int operator()(int k, int j) const;
};

/// A level's ring grid (polarRings.h): its rows in head, or rows 0..5 (pole,
/// moments) in head and rows 6.. those of \p body from bodyFirst.
struct RingGrid {
    SparseRows head;
    SparseRows const* body = nullptr;
    int bodyFirst = 0, bodyRows = 0;
    int GetNumRows() const { return head.GetNumRows() + bodyRows; }
};

/// Compose(A, B) of the ring steps with a reused accumulator.
struct RingComposer {
    struct Slot {
        double acc;
        unsigned mark;
    };
    std::vector<Slot> slots;
    std::vector<int> touched;
    unsigned gen = 0;
    void Compose(SparseRows const& A, RingGrid const& B, SparseRows& head, int headRows,
                 SparseRows* tail);
};

class PolarPatchTableBuilder {
public:
    using Options = PolarPatchTableOptions;

    PolarPatchTableBuilder(PolarRefiner const& refiner, Options const& options);
    ~PolarPatchTableBuilder();

    /// Throws far_polar::Error for options out of range.
    void CheckOptions() const;
    /// The rings of every pole, which poles are irregular, the polar faces.
    void FindPoleRings();
    /// Far's adaptive patches on the other faces, their points, their arrays.
    void BuildFarPatches();
    /// The local points: Far's, then the rings and cap rows of every pole.
    void BuildPolarPoints();
    /// The ptex regions of every pole's faces (PtexRegion, PolePatches).
    void BuildPtexRegions();
    /// The polar patches: one REGULAR array after Far's.
    void BuildPolarPatches();
    /// The face-varying patches of every channel (Options::generateFVarTables).
    void BuildFVarPatches();
    /// The table (the builder is spent).
    std::unique_ptr<PolarPatchTable const> Finish();

private:
    void checkIsolation(int p, std::string const& why) const;
    OpenSubdiv::Far::PatchTableFactory::Options farOptions() const;
    std::vector<int> farFaces() const;
    void farStencilRows();
    void copyFarArrays();
    void reservePolarPoints();
    std::vector<int> gridColumns(int p) const;
    void appendOwnGridRows(int p, SparseRows& local);
    SparseRows levelZeroGrid(int p) const;
    RingGrid appendRingRows(int p, SparseRows grid, SparseRows& local, int localBase,
                            std::vector<int>& ringBase) const;
    SparseRows const& ringStep(int N, bool uniform, int numColumns) const;
    int appendCapRows(int p, RingGrid const& lev, SparseRows& local, int localBase) const;
    void quadRegion(int p, int h, PolePatches& pp);
    void fanRegions(int p, int h, PolePatches& pp);
    void appendPolePatches(int p);
    LevelGrid levelGrid(int p, int m) const;
    /// One level's cells: pole p, level m, 2^-m, 2^m, the level's grid.
    struct CellLevel {
        int p, m;
        double delta, scale;
        LevelGrid grid;
    };
    void appendPatch(CellLevel const& L, int k, int j);
    void affinePatch(CellLevel const& L, int k, int j, int region);
    void keepCell(int p, int m, int k, int j, int const cp[16][2]);
    void copyFarFVar(int c, PolarPatchTable::FVarChannel& F);
    SparseRows c2psFarFVarRows(int c, PolarPatchTable::FVarChannel const& F) const;
    SparseRows fvarGrid(int c, int p, PolarPatchTable::FVarChannel const& F) const;
    void appendFVarPolarPoints(int c, PolarPatchTable::FVarChannel& F);
    void appendFVarPolarPatches(int c, PolarPatchTable::FVarChannel& F);
    void appendLinearFanPoints(int c, PolarCell const& cell, PolarPatchTable::FVarChannel& F);
    void fanFace(int c, PolarCell const& cell, FanFace& F) const;

    PolarRefiner const& _refiner;
    Options _options;
    ControlMesh const& _mesh;
    PolarLevel const& _L0;
    int _D = 0, _V0 = 0, _P = 0, _M = 0;
    std::unique_ptr<PolarPatchTable> _T;
    std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> _far;   // refined for Far's patches
    OpenSubdiv::Far::TopologyRefiner const* _topo = nullptr;  // level 0: _far's or the refiner's
    std::unique_ptr<OpenSubdiv::Far::PtexIndices> _ptex;
    std::vector<PoleRings> _rings;
    std::vector<uint8_t> _polarFace;  // per control face: a fan triangle or regular 1-2 quad
    std::vector<uint8_t> _irregular;  // per pole: the 2-link is not regular
    bool _anyIrregular = false;
    SparseRows _farRows;                      // Far's points over [control | moments]
    std::vector<std::vector<int>> _ringBase;  // per pole per level: point index of row 1
    std::vector<int> _capBase;                // per pole: point index of cap row -1
    int _firstPolarPatch = 0, _firstPolarIndex = 0;
    mutable RingComposer _ring;                                     // appendRingRows' scratch
    mutable std::map<std::pair<int, bool>, SparseRows> _ringSteps;  // ringStep()'s cache
    struct {  // affinePatch's last region: its axes in grid steps
        int region = -1;
        double sR = 0.0;
        int Ar = 0, At = 0, Br = 0, Bt = 0;
    } _axes;
    std::vector<PolarCell> _cells;  // per polar patch, kept for face-varying patches
    // Per face-varying channel being built: per pole its ring and cap bases.
    std::vector<std::vector<int>> _fvarRingBase;
    std::vector<int> _fvarCapBase;
    struct KeyHash {
        size_t operator()(std::array<uint64_t, 2> const& k) const {
            return std::hash<uint64_t>()(k[0] * 0x9E3779B97F4A7C15ull ^ k[1]);
        }
    };
    // Seam-pole samples of the channel being built: (face, row, column) -> point.
    std::unordered_map<std::array<uint64_t, 2>, int, KeyHash> _fanPoints;
    std::vector<std::vector<std::array<double, 3>>> _fanLinks;  // fanLinks(), per level
};

}  // namespace internal
}  // namespace far_polar

#endif  // FAR_POLAR_SRC_POLAR_PATCH_TABLE_BUILDER_H
