//
// far_polar -- Python module (pybind11): numpy in and out over the C++ API.
//
//   import far_polar as fp
//   mesh = fp.read_obj("data/globe.obj")
//   r = fp.Refiner(mesh, scheme="c2ps")
//   r.refine(3)
//   r.positions(3), r.faces(3), r.stencils(3), r.limit(3), r.poles(), r.rejected()
//   r.refine_uvs(3), r.stencils(3, interpolation="face-varying")   # UVs (OBJ vt)
//   r.limit_uvs(3)                                                  # their limits
//
// Option names and defaults are the library's (far_polar/names.h: the names
// polar_refine and osd_viewer take), and report() is far_polar/report.h's
// PolarReport, the object polar_refine --report prints, as a dict.
//
// The binding is thin: every number comes from the library (RefinePositions,
// RefineFaceVarying, the stencil factory, CreateLimitRows + EvaluateLimits,
// ComputePoleJets).
// far_polar::Error becomes ValueError with the library's one-line message,
// the text polar_refine prints after "polar_refine: ". Every call holds the
// GIL (refine() mutates the refiner that the other calls read).
//
#include "far_polar/controlMesh.h"
#include "far_polar/error.h"
#include "far_polar/fvarLimits.h"
#include "far_polar/meshFile.h"
#include "far_polar/names.h"
#include "far_polar/objIO.h"
#include "far_polar/polarLimit.h"
#include "far_polar/polarPatchTableFactory.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/polarStencilTableFactory.h"
#include "far_polar/polarSurfaceFactory.h"
#include "far_polar/primvarRefiner.h"
#include "far_polar/report.h"
#include "far_polar/surfaceTessellation.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace far_polar;
using Sdc = OpenSubdiv::Sdc::Options;

namespace {

// ---------------------------------------------------------------------------
// Option names: far_polar/names.h; here only the deprecated spellings.

/// Warns (DeprecationWarning) that \p old is spelled \p now.
void WarnDeprecated(std::string const& old, std::string const& now) {
    std::string msg = old + " is deprecated: use " + now;
    if (PyErr_WarnEx(PyExc_DeprecationWarning, msg.c_str(), 2) != 0)
        throw py::error_already_set();  // warnings turned into errors
}

/// The Mesh's face-varying interpolation from fvar_interpolation= and the
/// deprecated fvar_linear= (None when not given).
SdcOptions::FVarLinearInterpolation FVarFromKeywords(std::string const& fvarInterpolation,
                                                     py::object const& fvarLinear) {
    if (fvarLinear.is_none())
        return ParseOrThrow<SdcOptions::FVarLinearInterpolation>(fvarInterpolation,
                                                                 "fvar_interpolation");
    WarnDeprecated("Mesh(fvar_linear=...)", "fvar_interpolation=...");
    std::string old = py::cast<std::string>(fvarLinear);
    auto mode = ParseOrThrow<SdcOptions::FVarLinearInterpolation>(old, "fvar_linear");
    if (fvarInterpolation != ToString(FrontEndDefaults::FVarInterpolation()) &&
        fvarInterpolation != old)
        throw Error("fvar_linear='" + old + "' and fvar_interpolation='" + fvarInterpolation +
                    "' disagree (fvar_linear is the deprecated spelling of fvar_interpolation)");
    return mode;
}

/// A stencil layout name; "per_level", the former spelling of "per-level", warns.
StencilLayout LayoutFromName(std::string const& layout) {
    if (layout == "per_level") {
        WarnDeprecated("layout='per_level'", "layout='per-level'");
        return StencilLayout::PerLevel;
    }
    return ParseOrThrow<StencilLayout>(layout, "stencil layout");
}

// ---------------------------------------------------------------------------
// numpy conversion.

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An integer array-like (list, tuple or numpy integer array) as int, checked
// to fit; floats and bools are refused rather than truncated.
std::vector<int> ToIntVector(py::handle obj, char const* what, bool matrix2 = false) {
    py::array arr = py::array::ensure(obj);
    if (!arr)
        throw Error(std::string(what) + ": expected an array of integers");
    if (arr.size() > 0 && arr.dtype().kind() != 'i' && arr.dtype().kind() != 'u')
        throw Error(std::string(what) + ": expected integers, got dtype " +
                    std::string(py::str(arr.dtype())));
    if (matrix2 ? !(arr.ndim() == 2 && arr.shape(1) == 2) && arr.size() > 0 : arr.ndim() > 1)
        throw Error(std::string(what) + (matrix2 ? ": expected shape (K, 2)" : ": expected 1-D"));
    auto a = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(arr);
    std::vector<int> out((size_t)a.size());
    int64_t const* p = a.data();
    for (size_t i = 0; i < out.size(); ++i) {
        if (p[i] < std::numeric_limits<int>::min() || p[i] > std::numeric_limits<int>::max())
            throw Error(std::string(what) + ": value " + std::to_string(p[i]) +
                        " out of range at entry " + std::to_string(i));
        out[i] = (int)p[i];
    }
    return out;
}

std::vector<float> ToFloatVector(py::handle obj, size_t n, char const* what) {
    DoubleArray a = DoubleArray::ensure(obj);
    if (!a)
        throw Error(std::string(what) + ": expected numbers");
    if (a.ndim() == 0 || (a.ndim() == 1 && a.size() == 1 && n != 1))
        return std::vector<float>(n, (float)a.data()[0]);
    if (a.ndim() != 1 || (size_t)a.size() != n)
        throw Error(std::string(what) + ": expected " + std::to_string(n) +
                    " values (one per element) or one");
    std::vector<float> out(n);
    for (size_t i = 0; i < n; ++i)
        out[i] = (float)a.data()[i];
    return out;
}

std::vector<double> ToPoints(py::handle obj, char const* what) {
    DoubleArray a = DoubleArray::ensure(obj);
    if (!a || a.ndim() != 2 || a.shape(1) != 3)
        throw Error(std::string(what) + ": expected an array of shape (N, 3)");
    return std::vector<double>(a.data(), a.data() + a.size());
}

// UV values: an array-like of shape (N, 2), converted to double.
std::vector<double> ToUVs(py::handle obj, char const* what) {
    DoubleArray a = DoubleArray::ensure(obj);
    if (!a || a.ndim() != 2 || a.shape(1) != 2)
        throw Error(std::string(what) + ": expected an array of shape (N, 2)");
    return std::vector<double>(a.data(), a.data() + a.size());
}

py::array_t<double> Rows(std::vector<double> const& v, int width) {
    py::array_t<double> out({(py::ssize_t)(v.size() / (size_t)width), (py::ssize_t)width});
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

py::array_t<double> Points(std::vector<double> const& xyz) {
    py::array_t<double> out({(py::ssize_t)(xyz.size() / 3), (py::ssize_t)3});
    std::copy(xyz.begin(), xyz.end(), out.mutable_data());
    return out;
}

template <typename T>
py::array_t<T> Array1(std::vector<T> const& v) {
    py::array_t<T> out((py::ssize_t)v.size());
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

py::object NumberOrNone(double x) {
    return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
}

py::list Vec3List(std::array<double, 3> const& v) {
    py::list l;
    for (double x : v)
        l.append(NumberOrNone(x));
    return l;
}

// ---------------------------------------------------------------------------
// Mesh: a ControlMesh plus the warnings of the OBJ reader.

struct PyMesh {
    ControlMesh mesh;
    std::vector<std::string> warnings;
};

// uvs: one (N, 2) array (channel 0) or a list of them (one channel each);
// uv_indices: parallel to it, one value index per face-vertex, or None for one
// value per vertex (indices = face_vertices); uv_names: a name per channel.
void AddUVChannels(ControlMesh& c, py::handle uvs, py::handle uvIndices, py::handle uvNames) {
    if (uvs.is_none()) {
        if (!uvIndices.is_none())
            throw Error("uv_indices: given without uvs");
        if (!uvNames.is_none())
            throw Error("uv_names: given without uvs");
        return;
    }
    bool several = py::isinstance<py::list>(uvs) || py::isinstance<py::tuple>(uvs);
    if (several) {  // a list of (N, 2) arrays, or one (N, 2) array as nested lists
        py::sequence seq = py::reinterpret_borrow<py::sequence>(uvs);
        py::array first = seq.size() > 0 ? py::array::ensure(seq[0]) : py::array();
        several = first && first.ndim() == 2;
    }
    py::list values, indices, names;
    if (several) {
        values = py::list(py::reinterpret_borrow<py::object>(uvs));
        if (!uvIndices.is_none()) {
            if (!py::isinstance<py::list>(uvIndices) && !py::isinstance<py::tuple>(uvIndices))
                throw Error("uv_indices: expected a list of index arrays, one per uvs array");
            indices = py::list(py::reinterpret_borrow<py::object>(uvIndices));
            if (indices.size() != values.size())
                throw Error("uv_indices: " + std::to_string(indices.size()) + " index arrays for " +
                            std::to_string(values.size()) + " uvs arrays");
        }
    } else {
        values.append(uvs);
        if (!uvIndices.is_none())
            indices.append(uvIndices);
    }
    if (!uvNames.is_none()) {
        if (py::isinstance<py::str>(uvNames))
            names.append(uvNames);
        else
            names = py::list(py::reinterpret_borrow<py::object>(uvNames));
        if (names.size() != values.size())
            throw Error("uv_names: " + std::to_string(names.size()) + " names for " +
                        std::to_string(values.size()) + " UV channels");
    }
    for (size_t k = 0; k < values.size(); ++k) {
        std::string what = values.size() == 1 ? "uvs" : "uvs[" + std::to_string(k) + "]";
        FVarChannel ch;
        ch.width = 2;
        ch.values = ToUVs(values[k], what.c_str());
        ch.numValues = (int)(ch.values.size() / 2);
        if (!names.empty())
            ch.name = py::cast<std::string>(names[k]);
        else if (values.size() > 1)
            ch.name = "uv" + std::to_string(k);
        if (indices.empty() || indices[k].is_none()) {
            if (ch.numValues != c.numVertices)
                throw Error(what + ": " + std::to_string(ch.numValues) +
                            " values need uv_indices (one per face-vertex); without them uvs " +
                            "needs one row per vertex (" + std::to_string(c.numVertices) + ")");
            ch.valueIndices = c.faceVertices;
        } else {
            std::string iw =
                values.size() == 1 ? "uv_indices" : "uv_indices[" + std::to_string(k) + "]";
            ch.valueIndices = ToIntVector(indices[k], iw.c_str());
        }
        c.fvarChannels.push_back(std::move(ch));
    }
}

PyMesh MakeMesh(py::handle points, py::handle faceSizes, py::handle faceVertices,
                py::handle creases, py::handle corners, py::handle holes, py::handle uvs,
                py::handle uvIndices, py::handle uvNames, std::string const& boundary,
                std::string const& fvarInterpolation, std::string const& creasing,
                std::string const& triangles, std::string const& name, py::object fvarLinear) {
    PyMesh m;
    ControlMesh& c = m.mesh;
    c.positions = ToPoints(points, "points");
    c.numVertices = (int)(c.positions.size() / 3);
    c.faceSizes = ToIntVector(faceSizes, "face_sizes");
    c.faceVertices = ToIntVector(faceVertices, "face_vertices");
    if (!creases.is_none()) {
        py::tuple t = py::cast<py::tuple>(creases);
        if (t.size() != 2)
            throw Error("creases: expected (edge_pairs (K, 2), sharpness)");
        c.creaseVertexPairs = ToIntVector(t[0], "creases edge_pairs", true);
        c.creaseSharpness =
            ToFloatVector(t[1], c.creaseVertexPairs.size() / 2, "creases sharpness");
    }
    if (!corners.is_none()) {
        py::tuple t = py::cast<py::tuple>(corners);
        if (t.size() != 2)
            throw Error("corners: expected (vertices (K,), sharpness)");
        c.cornerVertices = ToIntVector(t[0], "corners vertices");
        c.cornerSharpness = ToFloatVector(t[1], c.cornerVertices.size(), "corners sharpness");
    }
    if (!holes.is_none())
        c.holeFaces = ToIntVector(holes, "holes");
    AddUVChannels(c, uvs, uvIndices, uvNames);
    c.sdcOptions.SetVtxBoundaryInterpolation(
        ParseOrThrow<SdcOptions::VtxBoundaryInterpolation>(boundary, "boundary"));
    c.sdcOptions.SetFVarLinearInterpolation(FVarFromKeywords(fvarInterpolation, fvarLinear));
    c.sdcOptions.SetCreasingMethod(ParseOrThrow<SdcOptions::CreasingMethod>(creasing, "creasing"));
    c.sdcOptions.SetTriangleSubdivision(
        ParseOrThrow<SdcOptions::TriangleSubdivision>(triangles, "triangle_subdivision"));
    c.name = name;
    ValidateControlMesh(c);
    return m;
}

// ---------------------------------------------------------------------------
// Refiner.

struct PyRefiner {
    std::shared_ptr<PolarRefiner> refiner;
    /// surface()'s factory, made on first use (the refiner must outlive it).
    mutable std::shared_ptr<PolarSurfaceFactory> factory;

    PolarRefiner const& r() const { return *refiner; }

    void CheckLevel(int level) const {
        if (level < 0 || level > r().GetMaxLevel())
            throw Error("level " + std::to_string(level) + " is not refined (refined to level " +
                        std::to_string(r().GetMaxLevel()) + "; call refine(" +
                        std::to_string(level) + ") first)");
    }
    int Level(py::object level) const {
        int l = level.is_none() ? r().GetMaxLevel() : py::cast<int>(level);
        CheckLevel(l);
        return l;
    }
    std::vector<double> Control(py::object points) const {
        if (points.is_none())
            return r().GetControlMesh().positions;
        std::vector<double> p = ToPoints(points, "points");
        if (p.size() != r().GetControlMesh().positions.size())
            throw Error("points: expected " + std::to_string(r().GetNumControlVertices()) +
                        " control points, got " + std::to_string(p.size() / 3));
        return p;
    }
};

// A double-precision Far stencil table as a scipy.sparse.csr_matrix
// (numStencils x numControlVertices).
py::object ToCsr(OpenSubdiv::Far::StencilTableReal<double> const& t) {
    int rows = t.GetNumStencils(), cols = t.GetNumControlVertices();
    auto const& sizes = t.GetSizes();
    auto const& offs = t.GetOffsets();
    auto const& idx = t.GetControlIndices();
    auto const& w = t.GetWeights();
    size_t nnz = 0;
    for (int s = 0; s < rows; ++s)
        nnz += (size_t)sizes[s];
    py::array_t<int32_t> indptr((py::ssize_t)rows + 1), indices((py::ssize_t)nnz);
    py::array_t<double> data((py::ssize_t)nnz);
    int32_t* ip = indptr.mutable_data();
    int32_t* ii = indices.mutable_data();
    double* dd = data.mutable_data();
    size_t k = 0;
    ip[0] = 0;
    for (int s = 0; s < rows; ++s) {
        for (int j = 0; j < sizes[s]; ++j, ++k) {
            ii[k] = idx[(size_t)offs[s] + j];
            dd[k] = w[(size_t)offs[s] + j];
        }
        ip[s + 1] = (int32_t)k;
    }
    py::object csr = py::module_::import("scipy.sparse").attr("csr_matrix");
    return csr(py::make_tuple(data, indices, indptr),
               py::arg("shape") = py::make_tuple(rows, cols));
}

// The stencils of one layout as scipy.sparse.csr_matrix, in evaluation order:
// P_L = (M_k ... M_1 P0)[:V_L]. All stencil-table calls of the binding are
// here: the factory's chain (PolarStencilTableFactoryReal<double>::Create),
// each stage's Far table converted as it is, except that the Fourier stage
// (control -> moments, written right after the control points) becomes
// E = [I; Fourier] so that the matrices multiply without buffer offsets.
//   "flattened": [S]                S: control -> level L
//   "composed":  [E, C]             C: S_0 = [control | moments] -> level L
//   "per-level": [E, T_0..T_{L-1}]  T_m: S_m -> S_{m+1} (vertices, then moments)
// Names of the chains' data (Far::StencilTableFactory::Mode).
using StencilMode = OpenSubdiv::Far::StencilTableFactoryReal<double>::Mode;
StencilMode StencilModeFromName(std::string const& s) {
    if (s == "vertex")
        return StencilMode::INTERPOLATE_VERTEX;
    if (s == "varying")
        return StencilMode::INTERPOLATE_VARYING;
    if (s == "face-varying")
        return StencilMode::INTERPOLATE_FACE_VARYING;
    throw Error("unknown interpolation '" + s + "' (vertex, varying or face-varying)");
}

py::list StencilMatrices(PolarRefiner const& refiner, int level, StencilLayout layout,
                         double dropTolerance, std::string const& interpolation, int channel) {
    using Factory = PolarStencilTableFactoryReal<double>;
    Factory::Options o;
    o.level = level;
    o.dropTolerance = dropTolerance;
    o.layout = layout;
    o.interpolationMode = StencilModeFromName(interpolation);
    o.fvarChannel = channel;
    if (o.interpolationMode == StencilMode::INTERPOLATE_VARYING && !refiner.GetOptions().varying)
        throw Error("stencils: interpolation='varying' needs Refiner(..., varying=True)");
    Factory::Chain chain = Factory::Create(refiner, o);
    // The moments the Fourier stage writes: the poles' (vertex data), the
    // continuous poles' of the channel (face-varying), none (varying).
    int fourierRows = 0;
    if (o.interpolationMode == StencilMode::INTERPOLATE_VERTEX)
        fourierRows = refiner.GetFourierOperator().GetNumRows();
    else if (o.interpolationMode == StencilMode::INTERPOLATE_FACE_VARYING)
        fourierRows = refiner.GetFVarFourierOperator(channel).GetNumRows();
    py::list out;
    size_t k = 0;
    if (o.layout != StencilLayout::Flattened) {
        py::module_ sp = py::module_::import("scipy.sparse");
        int n0 = chain.numControlVertices;
        py::object E = sp.attr("identity")(n0, py::arg("dtype") = py::dtype::of<double>(),
                                           py::arg("format") = "csr");
        // With a pole preparation the first stage takes the control points to
        // the prepared level-0 points (P), and the Fourier stage reads those.
        int fourierSrc = 0, prepared = 0;
        if (refiner.GetPreparation()) {
            E = ToCsr(*chain.stages.at(0).table);
            fourierSrc = n0;
            prepared = chain.stages.at(0).table->GetNumStencils();
            k = 1;
        }
        // The chain leaves out an empty Fourier stage (no moments).
        if (fourierRows > 0) {
            Factory::Chain::Stage const& f = chain.stages.at(k);
            int fourierDst = fourierSrc + (prepared ? prepared : n0);
            if (f.srcOffset != fourierSrc || f.dstOffset != fourierDst ||
                f.table->GetNumStencils() != fourierRows)
                throw Error("stencils: unexpected first stage of the chain");
            py::object F = ToCsr(*f.table);
            if (prepared)
                F = F.attr("dot")(E);
            E = sp.attr("vstack")(py::make_tuple(E, F), py::arg("format") = "csr");
            k += 1;
        }
        out.append(E);
    }
    for (; k < chain.stages.size(); ++k)
        out.append(ToCsr(*chain.stages[k].table));
    return out;
}

py::dict PoleDict(PolarReport::Pole const& pole) {
    py::dict d;
    d["vertex"] = pole.vertex;
    d["valence"] = pole.valence;
    d["limit"] = Vec3List(pole.limit);
    d["normal"] = Vec3List(pole.normal);
    d["gaussian"] = NumberOrNone(pole.gaussian);
    d["mean"] = NumberOrNone(pole.mean);
    return d;
}

py::list PoleList(PolarReport const& report) {
    py::list out;
    for (PolarReport::Pole const& p : report.poles)
        out.append(PoleDict(p));
    return out;
}

py::list RejectedList(PolarReport const& report) {
    py::list out;
    for (PolarReport::Rejection const& c : report.rejected) {
        py::dict d;
        d["vertex"] = c.vertex;
        d["reason"] = c.reason;
        out.append(d);
    }
    return out;
}

py::list IntList(std::vector<int> const& v) {
    py::list l;
    for (int x : v)
        l.append(x);
    return l;
}

/// ToJson(report) as a dict: the same keys, None for JSON's null.
py::dict ReportDict(PolarReport const& report) {
    py::dict d;
    d["poles"] = PoleList(report);
    d["rejected"] = RejectedList(report);
    d["level"] = report.level;
    d["vertices"] = report.vertices;
    d["faces"] = report.faces;
    py::list channels;
    for (PolarReport::FVarChannel const& c : report.fvarChannels) {
        py::dict ch;
        ch["name"] = c.name;
        ch["width"] = c.width;
        ch["fvarInterpolation"] = ToString(c.fvarInterpolation);
        ch["values"] = IntList(c.values);
        ch["continuousPoles"] = IntList(c.continuousPoles);
        channels.append(ch);
    }
    d["fvarChannels"] = channels;
    return d;
}

py::list Poles(PyRefiner const& self, py::object points) {
    return PoleList(CreatePolarReport(self.r(), 0, self.Control(points)));
}

py::list Rejected(PyRefiner const& self) {
    return RejectedList(CreatePolarReport(self.r(), 0));
}

}  // namespace

namespace {

/// Mesh: the control mesh class.
/// Throws far_polar::Error when \p channel is not one of the refiner's UV channels.
void CheckUVChannel(PolarRefiner const& r, int channel) {
    if (channel < 0 || channel >= r.GetNumFVarChannels())
        throw Error("UV channel " + std::to_string(channel) + " does not exist (the mesh has " +
                    std::to_string(r.GetNumFVarChannels()) + ")");
}

void bindMesh(py::module_& m) {
    py::class_<PyMesh>(
        m, "Mesh",
        "A control mesh: points (N, 3), faces as Far::TopologyDescriptor arrays,\n"
        "crease/corner tags, UV channels and Sdc options. Validated on construction.")
        .def(py::init(&MakeMesh), py::arg("points"), py::arg("face_sizes"),
             py::arg("face_vertices"), py::kw_only(), py::arg("creases") = py::none(),
             py::arg("corners") = py::none(), py::arg("holes") = py::none(),
             py::arg("uvs") = py::none(), py::arg("uv_indices") = py::none(),
             py::arg("uv_names") = py::none(),
             py::arg("boundary") = ToString(FrontEndDefaults::Boundary()),
             py::arg("fvar_interpolation") = ToString(FrontEndDefaults::FVarInterpolation()),
             py::arg("creasing") = ToString(FrontEndDefaults::Creasing()),
             py::arg("triangle_subdivision") = ToString(FrontEndDefaults::TriangleSubdivision()),
             py::arg("name") = "<mesh>", py::arg("fvar_linear") = py::none(),
             "Mesh(points, face_sizes, face_vertices, *, creases=(edge_pairs, sharpness),\n"
             "     corners=(vertices, sharpness), holes=faces,\n"
             "     uvs=values (N, 2), uv_indices=one per face-vertex, uv_names=None,\n"
             "     boundary='edge-only'|'edge-and-corner'|'none',\n"
             "     fvar_interpolation='all'|'none'|'corners-only'|'corners-plus1'|\n"
             "                        'corners-plus2'|'boundaries',\n"
             "     creasing='uniform'|'chaikin',\n"
             "     triangle_subdivision='catmark'|'smooth', name='<mesh>')\n"
             "Faces wind counter-clockwise seen from outside; indices 0-based.\n"
             "Sharpness may be one number for all.\n"
             "uvs: texture coordinates as a face-varying channel (Far's FVarChannel):\n"
             "  values (N, 2) float64 and uv_indices, one value index per face-vertex\n"
             "  (parallel to face_vertices; faces sharing a vertex and an index are\n"
             "  continuous there, different indices make a seam); without uv_indices\n"
             "  uvs has one row per vertex. A list of such arrays (and of index arrays)\n"
             "  gives several channels; uv_names names them ('uv' by default).\n"
             "fvar_interpolation: Sdc's face-varying linear interpolation, as\n"
             "  polar_refine --fvar-interpolation (Far's default 'all': UVs interpolated\n"
             "  linearly; 'none': smooth everywhere). fvar_linear= is its former,\n"
             "  deprecated spelling (DeprecationWarning).\n"
             "The defaults are the library's (those of a file without tags).")
        .def_property_readonly("points", [](PyMesh const& s) { return Points(s.mesh.positions); })
        .def_property_readonly("holes",
                               [](PyMesh const& s) { return Array1<int32_t>(s.mesh.holeFaces); })
        .def_property_readonly("face_sizes",
                               [](PyMesh const& s) { return Array1<int32_t>(s.mesh.faceSizes); })
        .def_property_readonly("face_vertices",
                               [](PyMesh const& s) { return Array1<int32_t>(s.mesh.faceVertices); })
        .def_property_readonly(
            "creases",
            [](PyMesh const& s) {
                py::array_t<int32_t> pairs(
                    {(py::ssize_t)s.mesh.creaseSharpness.size(), (py::ssize_t)2});
                std::copy(s.mesh.creaseVertexPairs.begin(), s.mesh.creaseVertexPairs.end(),
                          pairs.mutable_data());
                return py::make_tuple(pairs, Array1<float>(s.mesh.creaseSharpness));
            })
        .def_property_readonly("corners",
                               [](PyMesh const& s) {
                                   return py::make_tuple(Array1<int32_t>(s.mesh.cornerVertices),
                                                         Array1<float>(s.mesh.cornerSharpness));
                               })
        .def_property_readonly("boundary",
                               [](PyMesh const& s) {
                                   return ToString(s.mesh.sdcOptions.GetVtxBoundaryInterpolation());
                               })
        .def_property_readonly("fvar_interpolation",
                               [](PyMesh const& s) {
                                   return ToString(s.mesh.sdcOptions.GetFVarLinearInterpolation());
                               })
        .def_property_readonly(
            "fvar_linear",
            [](PyMesh const& s) {
                WarnDeprecated("Mesh.fvar_linear", "Mesh.fvar_interpolation");
                return ToString(s.mesh.sdcOptions.GetFVarLinearInterpolation());
            },
            "Deprecated spelling of fvar_interpolation (DeprecationWarning).")
        .def_property_readonly(
            "creasing",
            [](PyMesh const& s) { return ToString(s.mesh.sdcOptions.GetCreasingMethod()); })
        .def_property_readonly(
            "triangle_subdivision",
            [](PyMesh const& s) { return ToString(s.mesh.sdcOptions.GetTriangleSubdivision()); })
        .def_property_readonly("num_uv_channels",
                               [](PyMesh const& s) { return (int)s.mesh.fvarChannels.size(); })
        .def_property_readonly("uv_names",
                               [](PyMesh const& s) {
                                   std::vector<std::string> names;
                                   for (FVarChannel const& ch : s.mesh.fvarChannels)
                                       names.push_back(ch.name);
                                   return names;
                               })
        .def(
            "uvs",
            [](PyMesh const& s, int channel) {
                if (channel < 0 || channel >= (int)s.mesh.fvarChannels.size())
                    throw Error("UV channel " + std::to_string(channel) +
                                " does not exist (the mesh has " +
                                std::to_string(s.mesh.fvarChannels.size()) + ")");
                FVarChannel const& ch = s.mesh.fvarChannels[(size_t)channel];
                return py::make_tuple(Rows(ch.values, ch.width), Array1<int32_t>(ch.valueIndices));
            },
            py::arg("channel") = 0,
            "(values (N, 2) float64, uv_indices int32 one per face-vertex) of a UV\n"
            "channel (an OBJ's vt / f v/vt is channel 0).")
        .def_property_readonly("name", [](PyMesh const& s) { return s.mesh.name; })
        .def_property_readonly(
            "warnings", [](PyMesh const& s) { return s.warnings; },
            "Lines the OBJ reader ignored (empty for meshes built in Python).")
        .def_property_readonly("num_vertices", [](PyMesh const& s) { return s.mesh.numVertices; })
        .def_property_readonly("num_faces", [](PyMesh const& s) { return s.mesh.GetNumFaces(); })
        .def("__repr__", [](PyMesh const& s) {
            return "<far_polar.Mesh '" + s.mesh.name + "': " + std::to_string(s.mesh.numVertices) +
                   " vertices, " + std::to_string(s.mesh.GetNumFaces()) + " faces>";
        });
}

/// read_obj, read_obj_string.
void bindReaders(py::module_& m) {
    m.def(
        "read_obj",
        [](std::string const& path) {
            PyMesh pm;
            pm.mesh = ReadObj(path, &pm.warnings);
            return pm;
        },
        py::arg("path"),
        "Reads an OBJ file (v, vt, f v/vt, OpenSubdiv's t crease/corner/\n"
        "interpolateboundary/facevaryinginterpolateboundary tags) into a Mesh (vt as\n"
        "UV channel 0); ValueError 'PATH:LINE: problem' on bad input.");
    m.def(
        "read_obj_string",
        [](std::string const& text, std::string const& name) {
            PyMesh pm;
            pm.mesh = ReadObjFromString(text, name, &pm.warnings);
            return pm;
        },
        py::arg("text"), py::arg("name") = "<string>", "As read_obj, from OBJ text in memory.");
    m.def(
        "read_mesh",
        [](std::string const& path) {
            PyMesh pm;
            pm.mesh = ReadMeshFile(path, &pm.warnings);
            return pm;
        },
        py::arg("path"),
        "Reads a mesh file by its extension: .obj as read_obj; .off, .ply, .stl, .om\n"
        "through OpenMesh::IO when built with OpenMesh (mesh_file_extensions()).");
    m.def("mesh_file_extensions", &GetMeshFileExtensions, "Extensions read_mesh reads.");
}

/// Refiner: construction, refinement and counts.
void bindRefinerCore(py::class_<PyRefiner>& cls) {
    cls.def(py::init([](PyMesh const& mesh, std::string const& scheme, bool uniformFirstStep,
                        int minValence, int64_t maxBytes, bool varying, bool preparePoles) {
                PolarRefiner::Options o;
                o.scheme = ParseOrThrow<SubdivisionScheme>(scheme, "scheme");
                o.uniformFirstStep = uniformFirstStep;
                o.minValence = minValence;
                o.maxBytes = maxBytes;
                o.varying = varying;
                o.preparePoles = preparePoles;
                return PyRefiner{std::make_shared<PolarRefiner>(mesh.mesh, o), nullptr};
            }),
            py::arg("mesh"), py::kw_only(),
            py::arg("scheme") = ToString(FrontEndDefaults::Scheme()),
            py::arg("uniform_first_step") = true, py::arg("min_valence") = 3,
            py::arg("max_bytes") = PolarRefiner::Options().maxBytes, py::arg("varying") = false,
            py::arg("prepare_poles") = false,
            "Refiner(mesh, *, scheme='c2ps'|'catmark', uniform_first_step=True,\n"
            "        min_valence=3, max_bytes=2 GiB, varying=False, prepare_poles=False)\n"
            "prepare_poles=True makes pole-like spots polar first (polar_refine\n"
            "--prepare-poles: n-gon caps poked, quad poles split, new links); every\n"
            "method still takes the original control points (spots() lists the edits).\n"
            "varying=True also records Far's varying (linear) weights of every level\n"
            "(stencils(interpolation='varying')).")
        .def(
            "refine",
            [](PyRefiner& s, int level) {
                s.factory.reset();  // surface()'s factory is remade on the refined refiner
                s.refiner->RefineUniform(level);
            },
            py::arg("level"),
            "Refines uniformly to level (0..MAX_LEVEL); levels already built are kept.")
        .def_property_readonly("max_level", [](PyRefiner const& s) { return s.r().GetMaxLevel(); })
        .def_property_readonly("num_poles", [](PyRefiner const& s) { return s.r().GetNumPoles(); })
        .def_property_readonly(
            "scheme", [](PyRefiner const& s) { return ToString(s.r().GetOptions().scheme); })
        .def_property_readonly(
            "uniform_first_step",
            [](PyRefiner const& s) { return s.r().GetOptions().uniformFirstStep; })
        .def(
            "estimate",
            [](PyRefiner const& s, int level) {
                RefinementEstimate e = s.r().EstimateRefinement(level);
                py::dict d;
                d["vertices"] = e.vertices;
                d["faces"] = e.faces;
                d["weights"] = e.weights;
                d["bytes"] = e.bytes;
                return d;
            },
            py::arg("level"), "Size of a refinement to level, before any of it is built.")
        .def(
            "num_vertices",
            [](PyRefiner const& s, py::object level) {
                return s.r().GetLevelData(s.Level(level)).numVertices;
            },
            py::arg("level") = py::none())
        .def(
            "num_faces",
            [](PyRefiner const& s, py::object level) {
                std::vector<int> sizes, verts;  // visible faces, as faces()
                GetVisibleFaces(s.r().GetLevelData(s.Level(level)), sizes, verts);
                return (int)sizes.size();
            },
            py::arg("level") = py::none(), "Faces of level L that are not holes.");
}

/// Refiner: positions, faces, stencils, limits and the report.
void bindRefinerResults(py::class_<PyRefiner>& cls) {
    cls.def(
           "positions",
           [](PyRefiner const& s, py::object level, py::object points) {
               int l = s.Level(level);
               std::vector<double> control = s.Control(points);
               return Points(RefinePositions(s.r(), control, l));
           },
           py::arg("level") = py::none(), py::arg("points") = py::none(),
           "Level-L positions (V_L, 3) float64 from the mesh's points (or other\n"
           "control points of the same mesh), through the per-level operators.")
        .def(
            "faces",
            [](PyRefiner const& s, py::object level, bool holes) {
                internal::PolarLevel const& L = s.r().GetLevelData(s.Level(level));
                if (holes)
                    return py::make_tuple(Array1<int32_t>(L.faceSizes),
                                          Array1<int32_t>(L.faceVertices));
                std::vector<int> sizes, verts;
                GetVisibleFaces(L, sizes, verts);
                return py::make_tuple(Array1<int32_t>(sizes), Array1<int32_t>(verts));
            },
            py::arg("level") = py::none(), py::arg("holes") = false,
            "(face_sizes, face_vertices) int32 arrays of level L, pole triangles included;\n"
            "hole faces left out (as polar_refine --out) unless holes=True.")
        .def(
            "pole_faces",
            [](PyRefiner const& s, py::object level, bool holes) {
                internal::PolarLevel const& L = s.r().GetLevelData(s.Level(level));
                std::vector<bool> flags;
                for (size_t f = 0; f < L.poleTriangle.size(); ++f)
                    if (holes || f >= L.faceHole.size() || !L.faceHole[f])
                        flags.push_back(L.poleTriangle[f] != 0);
                py::array_t<bool> out((py::ssize_t)flags.size());
                for (size_t i = 0; i < flags.size(); ++i)
                    out.mutable_data()[i] = flags[i];
                return out;
            },
            py::arg("level") = py::none(), py::arg("holes") = false,
            "True for the faces of level L that are polar fans (in the order of faces()).")
        .def(
            "hole_faces",
            [](PyRefiner const& s, py::object level) {
                internal::PolarLevel const& L = s.r().GetLevelData(s.Level(level));
                py::array_t<bool> out((py::ssize_t)L.GetNumFaces());
                for (int f = 0; f < L.GetNumFaces(); ++f)
                    out.mutable_data()[f] = f < (int)L.faceHole.size() && L.faceHole[f];
                return out;
            },
            py::arg("level") = py::none(),
            "True for the hole faces of level L (in the order of faces(holes=True)).")
        .def(
            "stencils",
            [](PyRefiner const& s, py::object level, std::string const& layout,
               double dropTolerance, std::string const& interpolation, int channel) -> py::object {
                StencilLayout chain = LayoutFromName(layout);
                py::list mats = StencilMatrices(s.r(), s.Level(level), chain, dropTolerance,
                                                interpolation, channel);
                if (chain == StencilLayout::Flattened)
                    return mats[0];
                return std::move(mats);
            },
            py::arg("level") = py::none(), py::arg("layout") = ToString(FrontEndDefaults::Layout()),
            py::arg("drop_tolerance") = 0.0, py::kw_only(), py::arg("interpolation") = "vertex",
            py::arg("channel") = 0,
            "Stencils of level L as scipy.sparse.csr_matrix in double precision.\n"
            "layout='composed' (the default, as polar_refine --stencils and the C++\n"
            "  factory): [E, C], E = [I; F] (|S_0| x V_0: the control points, then five\n"
            "  1-link moments per pole), C (V_L x |S_0|); P_L = C @ (E @ P0).\n"
            "layout='flattened': one matrix S (V_L x V_0), P_L = S @ P0 (dense rows at\n"
            "  the poles: O(valence) weights each).\n"
            "layout='per-level': [E, T_0, ..., T_{L-1}], T_m (|S_{m+1}| x |S_m|) maps\n"
            "  level m's vertices and moments to level m+1's;\n"
            "  P_L = (T_{L-1} @ ... @ T_0 @ E @ P0)[:V_L].\n"
            "drop_tolerance: composed tables drop weights with |w| <= it.\n"
            "interpolation='vertex' (positions), 'varying' (Far's linear weights; needs\n"
            "  Refiner(..., varying=True)) or 'face-varying': UV channel `channel`'s\n"
            "  values, numbered as refine_uvs() numbers them (V_0, V_L: the channel's\n"
            "  control and level-L values; moments only at poles where it is continuous):\n"
            "  refine_uvs(L)[0] = S @ mesh.uvs()[0] (S: the flattened matrix).\n"
            "'per_level' is the former, deprecated spelling of 'per-level'.")
        .def(
            "refine_uvs",
            [](PyRefiner const& s, py::object level, int channel, bool holes) {
                int l = s.Level(level);
                CheckUVChannel(s.r(), channel);
                internal::PolarLevel const& L = s.r().GetLevelData(l);
                std::vector<double> values = RefineFaceVarying(s.r(), channel, l);
                int width = s.r().GetControlMesh().fvarChannels[(size_t)channel].width;
                std::vector<int> indices;
                if (holes)
                    indices = L.fvar[(size_t)channel].valueIndices;
                else
                    GetVisibleFaceValues(L, channel, indices);
                return py::make_tuple(Rows(values, width), Array1<int32_t>(indices));
            },
            py::arg("level") = py::none(), py::arg("channel") = 0, py::arg("holes") = false,
            "Level-L UVs of a channel: (values (N_L, 2) float64, uv_indices int32), one\n"
            "index per face-vertex of faces(level, holes) (hole faces left out unless\n"
            "holes=True). Far's face-varying rules (the mesh's fvar_interpolation) on the\n"
            "level's topology, and where the channel is continuous at a pole and\n"
            "fvar_interpolation is not 'all', the C2PS rules on the UVs as on the positions.")
        .def(
            "refine_varying",
            [](PyRefiner const& s, py::handle data, py::object level) {
                int l = s.Level(level);
                if (!s.r().GetOptions().varying)
                    throw Error("refine_varying: needs Refiner(..., varying=True)");
                DoubleArray a = DoubleArray::ensure(data);
                int nv = s.r().GetNumControlVertices();
                if (!a || a.ndim() != 2 || a.shape(0) != nv || a.shape(1) < 1)
                    throw Error("refine_varying: expected an array of shape (" +
                                std::to_string(nv) + ", K), one row per control vertex");
                int width = (int)a.shape(1);
                std::vector<double> control(a.data(), a.data() + a.size());
                return Rows(RefineVarying(s.r(), control, width, l), width);
            },
            py::arg("data"), py::arg("level") = py::none(),
            "Varying data (V_0, K) refined to level L (V_L, K) by Far's varying\n"
            "(linear) weights, as stencils(interpolation='varying'); needs\n"
            "Refiner(..., varying=True).")
        .def(
            "limit_uvs",
            [](PyRefiner const& s, py::object level, int channel, bool holes) {
                int l = s.Level(level);
                CheckUVChannel(s.r(), channel);
                PolarPatchTableOptions po;
                po.generateFVarTables = true;
                auto table = PolarPatchTableFactory::Create(s.r(), po);
                std::vector<double> values = LimitFaceVarying(s.r(), *table, l, channel);
                internal::PolarLevel const& L = s.r().GetLevelData(l);
                std::vector<int> indices;
                if (holes)
                    indices = L.fvar[(size_t)channel].valueIndices;
                else
                    GetVisibleFaceValues(L, channel, indices);
                return py::make_tuple(Rows(values, table->GetFVarValueWidth(channel)),
                                      Array1<int32_t>(indices));
            },
            py::arg("level") = py::none(), py::arg("channel") = 0, py::arg("holes") = false,
            "Limits of the level-L UVs of a channel: (values (N_L, 2) float64,\n"
            "uv_indices int32), numbered and indexed as refine_uvs(level, channel, holes).\n"
            "Each value is the channel's face-varying patch at a face corner using it, in\n"
            "that face (seams keep both sides; at a seam pole each fan triangle its own\n"
            "value): the vt of polar_refine --limit-positions, the UVs that go with\n"
            "limit(level)['positions']. Values of hole faces only keep refine_uvs'.")
        .def(
            "uv_pole_continuous",
            [](PyRefiner const& s, int channel) {
                CheckUVChannel(s.r(), channel);
                internal::PolarFVarLevel const& f = s.r().GetLevelData(0).fvar[(size_t)channel];
                py::array_t<bool> out((py::ssize_t)f.poleConfig.size());
                for (size_t p = 0; p < f.poleConfig.size(); ++p)
                    out.mutable_data()[p] = f.poleConfig[p] >= 0;
                return out;
            },
            py::arg("channel") = 0,
            "Per pole (order of poles()): True where the C2PS rules refine the UV\n"
            "channel there (it is continuous over links 0-2 as Far's face-varying\n"
            "topology sees it, and fvar_interpolation is not 'all'); False where Far's\n"
            "face-varying rules do (a seam at the pole or on links 1-2, links made\n"
            "linear by the mode, or fvar_interpolation='all').")
        .def(
            "limit",
            [](PyRefiner const& s, py::object level, py::object points) {
                int l = s.Level(level);
                std::vector<double> control = s.Control(points);
                VertexLimits lim =
                    EvaluateLimits(CreateLimitRows(s.r(), l), RefineExtended(s.r(), control, l));
                size_t n = lim.kind.size();
                py::array_t<double> K((py::ssize_t)n), H((py::ssize_t)n);
                py::array_t<uint8_t> kind((py::ssize_t)n);
                double const nan = std::numeric_limits<double>::quiet_NaN();
                for (size_t i = 0; i < n; ++i) {
                    bool has = lim.kind[i] != LimitKind::Catmark;
                    K.mutable_data()[i] = has ? lim.gaussian[i] : nan;
                    H.mutable_data()[i] = has ? lim.mean[i] : nan;
                    kind.mutable_data()[i] = (uint8_t)lim.kind[i];
                }
                py::dict d;
                d["positions"] = Points(lim.position);
                d["normals"] = Points(lim.normal);
                d["gaussian"] = K;
                d["mean"] = H;
                d["kind"] = kind;
                return d;
            },
            py::arg("level") = py::none(), py::arg("points") = py::none(),
            "Limit of every level-L vertex: dict of 'positions' (V_L, 3), 'normals'\n"
            "(V_L, 3, unit), 'gaussian' and 'mean' (V_L,; NaN where kind is\n"
            "LIMIT_CATMARK: Far's limit masks give no curvature), 'kind' (V_L,) uint8.")
        .def("poles", &Poles, py::arg("points") = py::none(),
             "The accepted poles as polar_refine --report lists them: dicts with vertex,\n"
             "valence, limit [x, y, z], normal [x, y, z], gaussian, mean (eq. 32).")
        .def(
            "candidates",
            [](PyRefiner const& s) {
                py::list out;
                for (PoleCandidate const& c : s.r().GetCandidates()) {
                    py::dict d;
                    d["vertex"] = c.vertex;
                    d["valence"] = c.valence;
                    d["accepted"] = c.accepted;
                    d["reason"] = c.reason;
                    out.append(d);
                }
                return out;
            },
            "Every vertex polar detection examined: dicts with vertex, valence, accepted\n"
            "and reason (empty when accepted). With scheme='catmark' detection still runs\n"
            "but poles() is empty: every vertex is refined by Catmull-Clark.")
        .def(
            "spots",
            [](PyRefiner const& s) {
                py::list out;
                for (PoleSpot const& p : ReportPoleSpots(s.r())) {
                    py::dict d;
                    d["kind"] = PoleSpotKindName(p.kind);
                    d["face"] = p.face;
                    d["vertex"] = p.vertex;
                    d["valence"] = p.valence;
                    d["reason"] = p.reason;
                    d["remedy"] = p.remedy;
                    d["edits"] = p.edits;
                    d["polar"] = p.polar;
                    d["remaining"] = p.remaining;
                    out.append(d);
                }
                return out;
            },
            "Pole-like spots (n-gon caps, quad poles, fans a new link fixes) as\n"
            "polar_refine --report's \"spots\": dicts with kind, face, vertex, valence,\n"
            "reason, remedy, edits, polar and remaining; with prepare_poles=True what\n"
            "the preparation did, else what it would do.")
        .def("rejected", &Rejected,
             "Rejected pole candidates as polar_refine --report lists them: dicts with\n"
             "vertex and reason.")
        .def(
            "report",
            [](PyRefiner const& s, py::object level) {
                return ReportDict(CreatePolarReport(s.r(), s.Level(level)));
            },
            py::arg("level") = py::none(),
            "The whole polar_refine --report object for level L as a dict.")
        .def("__repr__", [](PyRefiner const& s) {
            return "<far_polar.Refiner " + std::string(ToString(s.r().GetOptions().scheme)) + ": " +
                   std::to_string(s.r().GetNumPoles()) + " poles, refined to level " +
                   std::to_string(s.r().GetMaxLevel()) + ">";
        });
}

// ---------------------------------------------------------------------------
// Limit surfaces: Refiner.surface(face) (Surface<double>) and
// Refiner.tessellate(n) (TessellateSurfaces).

/// One face's limit surface with its patch points (far_polar::Surface<double>).
struct PySurface {
    std::shared_ptr<PolarRefiner> refiner;  // keeps the mesh alive
    int face = -1;
    Surface<double> surface;
    std::vector<double> patch;  // 3 per patch point
};

/// (P, Du, Dv) at (u, v): scalars give arrays of shape (3,), arrays of K
/// coordinates arrays of shape (K, 3).
py::tuple Evaluate(PySurface const& s, py::object u, py::object v) {
    DoubleArray U = DoubleArray::ensure(u), V = DoubleArray::ensure(v);
    if (!U || !V || U.size() != V.size())
        throw Error("evaluate: u and v must be numbers or arrays of the same size");
    size_t k = (size_t)U.size();
    std::vector<double> P(3 * k), Du(3 * k), Dv(3 * k);
    for (size_t i = 0; i < k; ++i) {
        double uv[2] = {U.data()[i], V.data()[i]};
        s.surface.Evaluate(uv, s.patch.data(), 3, &P[3 * i], &Du[3 * i], &Dv[3 * i]);
    }
    if (U.ndim() == 0 && V.ndim() == 0)
        return py::make_tuple(Array1(P), Array1(Du), Array1(Dv));
    return py::make_tuple(Points(P), Points(Du), Points(Dv));
}

void bindSurface(py::module_& m) {
    py::class_<PySurface>(m, "Surface",
                          "The limit surface of one control face (far_polar::Surface<double>,\n"
                          "Bfr's interface: C2PS on the faces of links 0-2 of a pole, Bfr's\n"
                          "surface elsewhere), with its patch points. Made by Refiner.surface().")
        .def("evaluate", &Evaluate, py::arg("u"), py::arg("v"),
             "(P, Du, Dv) at (u, v) of the face's Bfr parameterization (a quad's unit\n"
             "square; the tiled sub-faces of other faces): shape (3,) each for numbers,\n"
             "(K, 3) for arrays of K coordinates.")
        .def_property_readonly("face", [](PySurface const& s) { return s.face; })
        .def_property_readonly("is_polar", [](PySurface const& s) { return s.surface.IsPolar(); })
        .def_property_readonly("is_regular",
                               [](PySurface const& s) { return s.surface.IsRegular(); })
        .def_property_readonly("face_size",
                               [](PySurface const& s) { return s.surface.GetFaceSize(); })
        .def(
            "control_points",
            [](PySurface const& s) {
                std::vector<int> idx((size_t)s.surface.GetNumControlPoints());
                s.surface.GetControlPointIndices(idx.data());
                return Array1<int32_t>(std::vector<int32_t>(idx.begin(), idx.end()));
            },
            "Indices of the control points (mesh vertices) the surface depends on.")
        .def("__repr__", [](PySurface const& s) {
            return "<far_polar.Surface of face " + std::to_string(s.face) +
                   (s.surface.IsPolar() ? " (C2PS)>" : " (Bfr)>");
        });
}

/// Refiner.surface(face, points=None).
PySurface MakeSurface(PyRefiner const& s, int face, py::object points) {
    if (!s.factory)
        s.factory = std::make_shared<PolarSurfaceFactory>(s.r());
    if (face < 0 || face >= s.factory->GetNumFaces())
        throw Error("face " + std::to_string(face) + " out of range (" +
                    std::to_string(s.factory->GetNumFaces()) + " faces)");
    PySurface out;
    out.refiner = s.refiner;
    out.face = face;
    if (!s.factory->InitVertexSurface(face, &out.surface))
        throw Error("face " + std::to_string(face) + " is a hole: it has no limit surface");
    std::vector<double> control = PrepareControlPoints(s.r(), s.Control(points));
    out.patch.resize(3 * (size_t)out.surface.GetNumPatchPoints());
    out.surface.PreparePatchPoints(control.data(), 3, out.patch.data(), 3);
    return out;
}

/// Refiner.tessellate(n, points=None, normals=True, uv_channel=0).
py::dict Tessellate(PyRefiner const& s, int n, py::object points, bool normals, int uvChannel) {
    SurfaceTessellationOptions o;
    o.rate = n;
    o.normals = normals;
    o.uvChannel = uvChannel;
    SurfaceTessellation t = TessellateSurfaces(s.r(), s.Control(points), o);
    py::dict d;
    d["rate"] = t.rate;
    d["positions"] = Points(t.positions);
    if (normals)
        d["normals"] = Points(t.normals);
    d["face_sizes"] = Array1<int32_t>(std::vector<int32_t>(t.faceSizes.begin(), t.faceSizes.end()));
    d["face_vertices"] =
        Array1<int32_t>(std::vector<int32_t>(t.faceVertices.begin(), t.faceVertices.end()));
    d["control_face"] =
        Array1<int32_t>(std::vector<int32_t>(t.controlFace.begin(), t.controlFace.end()));
    if (!t.faceUVs.empty()) {
        d["uvs"] = Rows(t.uvs, 2);
        d["face_uvs"] = Array1<int32_t>(std::vector<int32_t>(t.faceUVs.begin(), t.faceUVs.end()));
        d["polar_uv_faces"] = t.numPolarUVFaces;
    }
    return d;
}

void bindRefinerSurfaces(py::class_<PyRefiner>& cls) {
    cls.def("surface", &MakeSurface, py::arg("face"), py::arg("points") = py::none(),
            "The limit surface of control face `face` (a Surface; ValueError for a hole\n"
            "face), its patch points from the mesh's points or `points` (V0, 3).")
        .def("tessellate", &Tessellate, py::arg("n"), py::arg("points") = py::none(), py::kw_only(),
             py::arg("normals") = true, py::arg("uv_channel") = 0,
             "polar_refine --tessellate n: every non-hole control face tessellated with\n"
             "Bfr::Tessellation at rate n rounded up to even (n x n on quads, n/2 x n/2 on\n"
             "each quad sub-face of other faces) on its Surface, welded exactly. A dict:\n"
             "rate, positions (V, 3), normals (V, 3, unit Du x Dv), face_sizes,\n"
             "face_vertices, control_face (int32, per facet); when the mesh has UV channel\n"
             "uv_channel: uvs (T, 2) (the face-varying limit: Bfr's off the poles, the\n"
             "patch table's face-varying patches on the polar faces), face_uvs (parallel\n"
             "to face_vertices) and polar_uv_faces (faces evaluated by the patches).");
}

/// Refiner: detection, refinement and every result.
void bindRefiner(py::module_& m) {
    py::class_<PyRefiner> cls = py::class_<PyRefiner>(
        m, "Refiner", "Detects the polar configurations of a Mesh and refines it uniformly.");
    bindRefinerCore(cls);
    bindRefinerResults(cls);
    bindRefinerSurfaces(cls);
}

}  // namespace

PYBIND11_MODULE(far_polar, m) {
    m.doc() =
        "far_polar: Bi-3 C2 polar subdivision (Myles & Peters 2009) on OpenSubdiv Far.\n\n"
        "read_obj / Mesh give a control mesh, Refiner refines it (C2PS at poles,\n"
        "Catmull-Clark elsewhere, or plain Catmull-Clark); results are numpy arrays\n"
        "(float64 positions and UVs, int32 faces) and scipy.sparse.csr_matrix\n"
        "stencils (vertex, varying or face-varying).\n"
        "Errors raise ValueError with polar_refine's one-line message.";

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (Error const& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });

    m.attr("LIMIT_POLE") = (int)LimitKind::Pole;
    m.attr("LIMIT_BICUBIC") = (int)LimitKind::Bicubic;
    m.attr("LIMIT_CATMARK") = (int)LimitKind::Catmark;
    m.attr("MAX_LEVEL") = PolarRefiner::kMaxLevel;
    // The option names and defaults (far_polar/names.h), for front ends such
    // as the Blender add-on: the keywords' values, in the enums' order.
    py::dict names, defaults;
    names["scheme"] = GetNames<SubdivisionScheme>();
    names["stencil_layout"] = GetNames<StencilLayout>();
    names["fvar_interpolation"] = GetNames<SdcOptions::FVarLinearInterpolation>();
    names["boundary"] = GetNames<SdcOptions::VtxBoundaryInterpolation>();
    names["creasing"] = GetNames<SdcOptions::CreasingMethod>();
    names["triangle_subdivision"] = GetNames<SdcOptions::TriangleSubdivision>();
    defaults["scheme"] = ToString(FrontEndDefaults::Scheme());
    defaults["stencil_layout"] = ToString(FrontEndDefaults::Layout());
    defaults["fvar_interpolation"] = ToString(FrontEndDefaults::FVarInterpolation());
    defaults["boundary"] = ToString(FrontEndDefaults::Boundary());
    defaults["creasing"] = ToString(FrontEndDefaults::Creasing());
    defaults["triangle_subdivision"] = ToString(FrontEndDefaults::TriangleSubdivision());
    m.attr("NAMES") = names;
    m.attr("DEFAULTS") = defaults;

    bindMesh(m);
    bindReaders(m);
    bindSurface(m);
    bindRefiner(m);
}
