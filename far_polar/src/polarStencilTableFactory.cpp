//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#include "far_polar/polarStencilTableFactory.h"

#include "farTables.h"
#include "far_polar/error.h"
#include "far_polar/polarScheme.h"

namespace far_polar {

namespace {

namespace Far = OpenSubdiv::Far;

}  // namespace

PolarBufferLayout::PolarBufferLayout(PolarRefiner const& refiner, int level) {
    if (level < 0)
        level = refiner.GetMaxLevel();
    FAR_POLAR_CHECK(level <= refiner.GetMaxLevel(), "PolarBufferLayout: refine first");
    int offset = 0;
    for (int m = 0; m <= level; ++m) {
        PolarLevel const& L = refiner.GetLevel(m);
        levelOffset.push_back(offset);
        numVertices.push_back(L.numVertices);
        numMoments.push_back(L.GetNumMoments());
        offset += L.GetExtendedSize();
    }
    totalSize = offset;
}

SparseRows ExtendedControlOperator(PolarRefiner const& refiner) {
    SparseRows const& F = refiner.GetFourierOperator();
    SparseRows E;
    int nv = refiner.GetLevel(0).numVertices;
    E.numColumns = nv;
    E.offsets.reserve(nv + F.GetNumRows() + 1);
    for (int v = 0; v < nv; ++v) {
        E.Add(v, 1.0);
        E.EndRow();
    }
    for (int r = 0; r < F.GetNumRows(); ++r) {
        for (int k = F.offsets[r]; k < F.offsets[r + 1]; ++k)
            E.Add(F.indices[k], F.weights[k]);
        E.EndRow();
    }
    return E;
}

SparseRows ComposeLevels(PolarRefiner const& refiner, int level, double dropTolerance) {
    FAR_POLAR_CHECK(level >= 0 && level <= refiner.GetMaxLevel(), "ComposeLevels: refine first");
    // Identity on S_0, then each level's operator.
    SparseRows W;
    int n0 = refiner.GetLevel(0).GetExtendedSize();
    W.numColumns = n0;
    for (int i = 0; i < n0; ++i) {
        W.Add(i, 1.0);
        W.EndRow();
    }
    for (int m = 0; m < level; ++m)
        W = Compose(refiner.GetLevelOperator(m), W, dropTolerance);
    return W;
}

template <typename REAL>
std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::Table const>
PolarStencilTableFactoryReal<REAL>::FromRows(SparseRows const& rows) {
    std::vector<int> sizes, offsets;
    internal::FarRowLayout(rows, &sizes, &offsets);
    return std::unique_ptr<Table const>(new internal::OwnedStencilTable<REAL>(
        rows.numColumns, std::move(sizes), std::move(offsets), std::vector<int>(rows.indices),
        internal::ToReal<REAL>(rows.weights)));
}

template <typename REAL>
std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::LimitTable const>
PolarStencilTableFactoryReal<REAL>::FromLimitRows(SparseRows const& value,
                                                  std::vector<double> const& du,
                                                  std::vector<double> const& dv,
                                                  std::vector<double> const& duu,
                                                  std::vector<double> const& duv,
                                                  std::vector<double> const& dvv) {
    size_t n = value.weights.size();
    auto fits = [n](std::vector<double> const& d) { return d.size() == n; };
    auto fitsOrEmpty = [n](std::vector<double> const& d) { return d.empty() || d.size() == n; };
    FAR_POLAR_CHECK(fits(du) && fits(dv) && fitsOrEmpty(duu) && fitsOrEmpty(duv) &&
                        fitsOrEmpty(dvv) && duu.empty() == dvv.empty() &&
                        duu.empty() == duv.empty(),
                    "FromLimitRows: derivative weights must match the value weights");
    std::vector<int> sizes, offsets;
    internal::FarRowLayout(value, &sizes, &offsets);
    using internal::ToReal;
    return std::unique_ptr<LimitTable const>(new internal::OwnedLimitStencilTable<REAL>(
        value.numColumns, sizes, offsets, value.indices, ToReal<REAL>(value.weights),
        ToReal<REAL>(du), ToReal<REAL>(dv), ToReal<REAL>(duu), ToReal<REAL>(duv),
        ToReal<REAL>(dvv)));
}

template <typename REAL>
std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::Table const>
PolarStencilTableFactoryReal<REAL>::CreateFourierTable(PolarRefiner const& refiner) {
    return FromRows(refiner.GetFourierOperator());
}

template <typename REAL>
std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::Table const>
PolarStencilTableFactoryReal<REAL>::CreateLevelTable(PolarRefiner const& refiner, int m) {
    FAR_POLAR_CHECK(m >= 0 && m < refiner.GetMaxLevel(), "CreateLevelTable: refine first");
    return FromRows(refiner.GetLevelOperator(m));
}

template <typename REAL>
std::vector<std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::Table const>>
PolarStencilTableFactoryReal<REAL>::CreateLevelTables(PolarRefiner const& refiner) {
    std::vector<std::unique_ptr<Table const>> tables;
    for (int m = 0; m < refiner.GetMaxLevel(); ++m)
        tables.push_back(CreateLevelTable(refiner, m));
    return tables;
}

template <typename REAL>
std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::Table const>
PolarStencilTableFactoryReal<REAL>::CreateComposedTable(PolarRefiner const& refiner, int level,
                                                        Options options) {
    if (level < 0)
        level = refiner.GetMaxLevel();
    SparseRows W = ComposeLevels(refiner, level, options.dropTolerance);
    // Keep the level-L vertex rows only.
    int nv = refiner.GetLevel(level).numVertices;
    W.offsets.resize(nv + 1);
    W.indices.resize(W.offsets.back());
    W.weights.resize(W.offsets.back());
    if (options.flattenMoments)
        W = Compose(W, ExtendedControlOperator(refiner), options.dropTolerance);
    return FromRows(W);
}

template <typename REAL>
std::unique_ptr<typename PolarStencilTableFactoryReal<REAL>::LimitTable const>
PolarStencilTableFactoryReal<REAL>::CreatePoleLimitTable(PolarRefiner const& refiner) {
    // Rows over S_0 (pole + moments), then flattened onto the control vertices.
    PolarLevel const& L0 = refiner.GetLevel(0);
    int np = (int)L0.poles.size();
    std::array<std::vector<double>, 6> d;  // value, du, dv, duu, duv, dvv per entry
    SparseRows pattern;
    pattern.numColumns = L0.GetExtendedSize();
    std::array<FourierRow, 6> jet;  // value, du, dv, duu, duv, dvv of eq. (32)
    for (int w = 0; w < 6; ++w)
        jet[w] = PoleJet::DerivativeRow(w);
    for (int c = 0; c < np; ++c) {
        // entries: pole, then the five moments
        pattern.Add(L0.poles[c].pole, 0.0);
        for (int w = 0; w < 6; ++w)
            d[w].push_back(jet[w].pole);
        for (int k = 0; k < kNumMoments; ++k) {
            pattern.Add(L0.GetMomentIndex(c, k), 0.0);
            for (int w = 0; w < 6; ++w)
                d[w].push_back(jet[w].moment[k]);
        }
        pattern.EndRow();
    }
    // Flatten each derivative onto the control vertices with the same sparsity.
    SparseRows E = ExtendedControlOperator(refiner);
    std::array<SparseRows, 6> flat;
    for (int w = 0; w < 6; ++w) {
        SparseRows rows = pattern;
        rows.weights = d[w];
        flat[w] = Compose(rows, E, -1.0);  // keep zeros: one sparsity for all six
    }
    return FromLimitRows(flat[0], flat[1].weights, flat[2].weights, flat[3].weights,
                         flat[4].weights, flat[5].weights);
}

template class PolarStencilTableFactoryReal<float>;
template class PolarStencilTableFactoryReal<double>;

}  // namespace far_polar
