//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far. (private header)
//
// Building a Far::TopologyRefiner for one level, and recording the weights
// Far's PrimvarRefiner applies, as rows.
//
#ifndef FAR_POLAR_SRC_FAR_LEVEL_H
#define FAR_POLAR_SRC_FAR_LEVEL_H

#include "far_polar/error.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/sparseRows.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefiner.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
#include <string>
#include <vector>

namespace far_polar {
namespace internal {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

/// While alive, the Far errors of this thread are kept here instead of going
/// to the host (far_polar/farErrors.h); the first one is GetMessage().
/// Scopes nest (the inner one keeps the messages of its own calls).
class FarErrorCapture {
public:
    FarErrorCapture();
    ~FarErrorCapture();
    FarErrorCapture(FarErrorCapture const&) = delete;
    FarErrorCapture& operator=(FarErrorCapture const&) = delete;
    /// Far's first message since the scope began (empty: none).
    std::string const& GetMessage() const { return _message; }

private:
    std::string _message;
    std::string* _previous;
};

/// A Catmull-Clark refiner over one level's faces and sharpness: given the
/// level's full topology where the level carries Far's edges
/// (PolarLevel::farEdges, farTopology.h), else rebuilt by Far from the face
/// list (level 0, or where the full topology cannot be given, see
/// BuildFarTopology()). Far's reason for a rejection (FarErrorCapture) is in
/// the far_polar::Error.
std::unique_ptr<Far::TopologyRefiner> CreateFarRefiner(internal::PolarLevel const& level,
                                                       Sdc::Options const& sdc,
                                                       std::string const& name);

/// Private access to a PolarRefiner's Far refiner of the control mesh.
struct RefinerAccess {
    /// The control mesh's Far refiner: level 0 only before the first step,
    /// then refined once (Far's level 1 is the Catmull-Clark step of level 0).
    static Far::TopologyRefiner const& BaseRefiner(PolarRefiner const& r) {
        if (!r._farBase)  // only after a first step that threw
            throw Error(r.GetControlMesh().name, 0,
                        "the control mesh's Far refiner was lost by a failed refinement step");
        return *r._farBase;
    }
};

/// Records the weights of PrimvarRefiner::Interpolate / Limit: rows arrive one
/// at a time (Clear, then its AddWithWeight calls), may refer to rows recorded
/// earlier (edge and vertex points use face points), and are merged so that
/// each source column appears once.
class RowRecorder {
public:
    struct Src {
        int index;
    };
    struct SrcArray {
        Src operator[](int i) const { return Src{i}; }
    };
    struct Row {
        RowRecorder* rec;
        int row;
        void Clear() { rec->open(row); }
        void AddWithWeight(Src const& s, double w) { rec->add(row, s.index, w); }
        void AddWithWeight(Row const& other, double w) { rec->addRow(row, other.row, w); }
    };
    struct RowArray {
        RowRecorder* rec;
        Row operator[](int i) { return Row{rec, i}; }
    };

    /// \p capacity: an upper bound on the merged weights of all rows (reserved
    /// up front: growth would copy the arrays and touch twice the pages, while
    /// reserved pages that are never written cost nothing).
    RowRecorder(int numRows, int numColumns, size_t capacity)
        : _start(numRows, -1), _size(numRows, 0), _mark(numColumns, -1), _pos(numColumns, 0) {
        _idx.reserve(capacity);
        _w.reserve(capacity);
    }

    RowArray Rows() { return RowArray{this}; }

    /// Row r's entries (valid after Finish()).
    int Size(int r) const { return _size[r]; }
    int const* Indices(int r) const { return _idx.data() + _start[r]; }
    double const* Weights(int r) const { return _w.data() + _start[r]; }
    bool Has(int r) const { return _start[r] >= 0; }

    void Finish() { close(); }

private:
    void open(int r) {
        close();
        _open = r;
        ++_generation;
        _start[r] = (int)_idx.size();
        _size[r] = 0;
    }
    // Duplicates merge as they arrive, into the column's first entry and in
    // arrival order: the sums of the former merge-at-close pass, bit for bit,
    // without its second sweep over the row.
    void put(int c, double w) {
        if (_mark[c] == _generation) {
            _w[_pos[c]] += w;
        } else {
            _mark[c] = _generation;
            _pos[c] = (int)_idx.size();
            _idx.push_back(c);
            _w.push_back(w);
        }
    }
    void add(int r, int c, double w) {
        FAR_POLAR_CHECK(r == _open, "PrimvarRefiner wrote rows out of order");
        put(c, w);
    }
    void addRow(int r, int other, double w) {
        FAR_POLAR_CHECK(r == _open && other != r && _start[other] >= 0,
                        "PrimvarRefiner referred to a row not yet recorded");
        int b = _start[other], n = _size[other];
        for (int k = 0; k < n; ++k)
            put(_idx[b + k], _w[b + k] * w);
    }
    void close() {
        if (_open < 0)
            return;
        _size[_open] = (int)_idx.size() - _start[_open];
        _open = -1;
    }

    std::vector<int> _start, _size;
    std::vector<int> _idx;
    std::vector<double> _w;
    std::vector<int> _mark, _pos;  // per column: generation of its row, its entry
    int _open = -1;
    int _generation = 0;
};

}  // namespace internal
}  // namespace far_polar

#endif
