//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// PrimvarRefinerReal: Far::PrimvarRefinerReal's interface over a PolarRefiner
// (client buffers, one level at a time). The whole-array functions
// (RefinePositions, RefineFaceVarying, ...) are in refinePrimvars.h, included
// here as before.
//
#ifndef FAR_POLAR_PRIMVAR_REFINER_H
#define FAR_POLAR_PRIMVAR_REFINER_H

#include "far_polar/error.h"
#include "far_polar/polarRefiner.h"
#include "far_polar/refinePrimvars.h"
#include "far_polar/sparseRows.h"

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace far_polar {

namespace internal {

/// \brief The rows one PrimvarRefiner call applies: \p rows (its first
/// numRows rows) over a source space of numPoints points followed by
/// moments; moments holds the source moments as rows over the points (the
/// five Fourier rows of each configuration's 1-link).
struct PrimvarRows {
    SparseRows const* shared = nullptr;  ///< the refiner's operator, or null: owned
    SparseRows owned;                    ///< the operator when built for the call
    int numRows = 0;                     ///< destination elements written
    int numPoints = 0;                   ///< source points (columns below are points)
    SparseRows moments;                  ///< source moments over the source points
    std::vector<double> tan1;            ///< Limit: du weights aligned with Rows()
    std::vector<double> tan2;            ///< Limit: dv weights aligned with Rows()

    /// \brief The operator over [points | moments].
    SparseRows const& Rows() const { return shared ? *shared : owned; }
};

/// \brief The five Fourier rows (Moment order) of each configuration's 1-link
/// over \p numPoints points (PolarScheme::MomentWeight).
SparseRows MomentRows(int numPoints, std::vector<PolarConfig> const& configs);

/// \brief The first \p numRows rows of \p rows (with \p weights instead of
/// rows.weights when given) with every moment column replaced by its Fourier
/// row: an operator over the points alone, each row's columns distinct.
/// Weights with |w| <= \p dropTolerance are dropped (the default -1 keeps
/// explicit zeros, so that rows with other weights share the sparsity).
SparseRows ExpandMoments(SparseRows const& rows, int numRows, SparseRows const& moments,
                         std::vector<double> const* weights = nullptr, double dropTolerance = -1.0);

/// \brief Rows of PrimvarRefinerReal::Interpolate*(): level-1 -> level
/// (\p kind 0 vertex, 1 varying, 2 face-varying channel \p channel).
PrimvarRows InterpolationRows(PolarRefiner const& refiner, int level, int kind, int channel);

/// \brief Limit rows over the last level: its vertices (\p channel < 0, with
/// the tangents) or face-varying channel \p channel's values.
PrimvarRows LimitRowsOfLastLevel(PolarRefiner const& refiner, int channel);

/// \brief std::void_t (C++17), for the C++14 clients the headers support.
template <class...>
struct MakeVoid {
    using type = void;  ///< always void
};
/// \brief void for any well-formed list of types.
template <class... T>
using VoidT = typename MakeVoid<T...>::type;

/// \brief True when a U buffer's elements can hold a moment: dst[i] is an
/// lvalue of a default-constructible type E with E::AddWithWeight(E const&, R).
template <class U, class R, class = void>
struct HoldsMoments : std::false_type {};
template <class U, class R>
struct HoldsMoments<
    U, R,
    VoidT<decltype(std::declval<U&>()[0]),
          decltype(std::declval<std::decay_t<decltype(std::declval<U&>()[0])>&>().AddWithWeight(
              std::declval<std::decay_t<decltype(std::declval<U&>()[0])> const&>(), R()))>>
    : std::integral_constant<
          bool,
          std::is_lvalue_reference<decltype(std::declval<U&>()[0])>::value &&
              std::is_default_constructible<std::decay_t<decltype(std::declval<U&>()[0])>>::value> {
};

}  // namespace internal

/// \brief Far::PrimvarRefinerReal's interface on a PolarRefiner: refines
/// client primvar buffers one level at a time, C^2PS rules at the poles and
/// Far's Catmull-Clark (vertex, varying, face-varying) rules elsewhere.
///
/// Buffers follow Far's concept: src[i] is read, dst[i].Clear() and
/// dst[i].AddWithWeight(src[j], REAL w) are called (any element type: float
/// or double, any number of components). The C^2PS rows at level m read five
/// moments of each pole's level-(m-1) 1-link; Interpolate() forms them from
/// the level-(m-1) values it is given, so the caller passes level-(m-1)
/// values only, exactly as with Far. When dst's elements are default
/// constructible and can add one another (Far's tutorials' Vertex), the
/// moments are held in five temporaries per pole (every row costs what
/// Far's rows cost); otherwise (proxies such as stencil builders) each moment
/// is expanded into its 1-link weights, O(n) per polar row.
///
/// Results equal RefinePositions(), RefineFaceVarying(), RefineVarying() and
/// polar_refine's --out / --limit-positions (to round-off).
///
/// \note Every method throws far_polar::Error for a level that is not
/// refined, a missing face-varying channel, or InterpolateVarying() on a
/// refiner built without PolarRefiner::Options::varying. The refiner must
/// outlive this object.
template <typename REAL>
class PrimvarRefinerReal {
public:
    /// \brief Refines primvars over \p refiner (refined with RefineUniform()).
    /// @param refiner kept by reference; it must outlive this object
    explicit PrimvarRefinerReal(PolarRefiner const& refiner) : _refiner(refiner) {}

    /// \brief The refiner whose levels this object interpolates.
    PolarRefiner const& GetTopologyRefiner() const { return _refiner; }

    /// \brief Vertex data of level \p level from level \p level - 1.
    /// @param level 1 <= level <= refiner.GetMaxLevel()
    /// @param src   level-1 vertex values (GetLevel(level - 1).GetNumVertices())
    /// @param[out] dst level vertex values (GetLevel(level).GetNumVertices())
    template <class T, class U>
    void Interpolate(int level, T const& src, U& dst) const {
        apply(internal::InterpolationRows(_refiner, level, 0, 0), src, dst);
    }

    /// \brief Varying data (Far's linear weights) of level \p level from
    /// level \p level - 1; needs PolarRefiner::Options::varying.
    /// @param level 1 <= level <= refiner.GetMaxLevel()
    /// @param src   level-1 varying values (GetLevel(level - 1).GetNumVertices())
    /// @param[out] dst level varying values (GetLevel(level).GetNumVertices())
    template <class T, class U>
    void InterpolateVarying(int level, T const& src, U& dst) const {
        apply(internal::InterpolationRows(_refiner, level, 1, 0), src, dst);
    }

    /// \brief Face-varying channel \p channel's values of level \p level from
    /// level \p level - 1 (values numbered as GetLevel(m).GetFaceFVarValues()).
    /// @param level 1 <= level <= refiner.GetMaxLevel()
    /// @param src   level-1 values (GetLevel(level - 1).GetNumFVarValues(channel))
    /// @param[out] dst level values (GetLevel(level).GetNumFVarValues(channel))
    /// @param channel 0 <= channel < refiner.GetNumFVarChannels()
    template <class T, class U>
    void InterpolateFaceVarying(int level, T const& src, U& dst, int channel = 0) const {
        apply(internal::InterpolationRows(_refiner, level, 2, channel), src, dst);
    }

    /// \brief Limit positions of the last level's vertices (CreateLimitRows()).
    /// @param src    the last level's vertex values
    /// @param[out] dstPos one limit position per last-level vertex
    template <class T, class U>
    void Limit(T const& src, U& dstPos) const {
        apply(internal::LimitRowsOfLastLevel(_refiner, -1), src, dstPos);
    }

    /// \brief Limit positions and the two tangents (du, dv of CreateLimitRows())
    /// of the last level's vertices.
    /// @param src    the last level's vertex values
    /// @param[out] dstPos  one limit position per last-level vertex
    /// @param[out] dstTan1 one du per last-level vertex
    /// @param[out] dstTan2 one dv per last-level vertex
    template <class T, class U, class U1, class U2>
    void Limit(T const& src, U& dstPos, U1& dstTan1, U2& dstTan2) const {
        internal::PrimvarRows rows = internal::LimitRowsOfLastLevel(_refiner, -1);
        apply(rows, src, dstPos);
        rows.owned.weights.swap(rows.tan1);
        apply(rows, src, dstTan1);
        rows.owned.weights.swap(rows.tan2);
        apply(rows, src, dstTan2);
    }

    /// \brief Limit values of channel \p channel at the last level: Far's
    /// PrimvarRefiner::LimitFaceVarying on the last level's topology, and the
    /// C^2PS limit (eq. 32) at the value of every pole where the channel is
    /// continuous.
    /// @param src the last level's values of the channel
    /// @param[out] dst one limit value per last-level value
    /// @param channel 0 <= channel < refiner.GetNumFVarChannels()
    template <class T, class U>
    void LimitFaceVarying(T const& src, U& dst, int channel = 0) const {
        apply(internal::LimitRowsOfLastLevel(_refiner, channel), src, dst);
    }

private:
    template <class T, class U>
    static void apply(internal::PrimvarRows const& r, T const& src, U& dst) {
        if (r.moments.GetNumRows() == 0) {
            applyPoints(r.Rows(), r.numRows, src, dst);
            return;
        }
        applyWithMoments(r, src, dst, internal::HoldsMoments<U, REAL>());
    }

    // Rows whose columns are all points.
    template <class T, class U>
    static void applyPoints(SparseRows const& rows, int numRows, T const& src, U& dst) {
        for (int i = 0; i < numRows; ++i) {
            dst[i].Clear();
            for (int k = rows.offsets[i]; k < rows.offsets[i + 1]; ++k)
                dst[i].AddWithWeight(src[rows.indices[k]], REAL(rows.weights[k]));
        }
    }

    // The moments in temporaries of dst's element type.
    template <class T, class U>
    static void applyWithMoments(internal::PrimvarRows const& r, T const& src, U& dst,
                                 std::true_type) {
        using Elem = std::decay_t<decltype(dst[0])>;
        std::vector<Elem> mom(r.moments.GetNumRows());
        applyPoints(r.moments, r.moments.GetNumRows(), src, mom);
        SparseRows const& A = r.Rows();
        for (int i = 0; i < r.numRows; ++i) {
            dst[i].Clear();
            for (int k = A.offsets[i]; k < A.offsets[i + 1]; ++k) {
                int c = A.indices[k];
                if (c < r.numPoints)
                    dst[i].AddWithWeight(src[c], REAL(A.weights[k]));
                else
                    dst[i].AddWithWeight(mom[c - r.numPoints], REAL(A.weights[k]));
            }
        }
    }

    // The moments expanded into their 1-link weights.
    template <class T, class U>
    static void applyWithMoments(internal::PrimvarRows const& r, T const& src, U& dst,
                                 std::false_type) {
        SparseRows flat = internal::ExpandMoments(r.Rows(), r.numRows, r.moments);
        applyPoints(flat, r.numRows, src, dst);
    }

    PolarRefiner const& _refiner;
};

/// \brief PrimvarRefinerReal with float weights, as Far::PrimvarRefiner.
using PrimvarRefiner = PrimvarRefinerReal<float>;

}  // namespace far_polar

#endif  // FAR_POLAR_PRIMVAR_REFINER_H
