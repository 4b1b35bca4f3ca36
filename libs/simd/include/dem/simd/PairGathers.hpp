#pragma once
/// \file PairGathers.hpp
/// The pair loop's gathers of a batch's pairs with AVX-512 or AVX2 (DEM_PAIR_SCAN_ROWS).

#include "dem/core/ParticleArrays.hpp"
#include "dem/simd/GatherOps.hpp"
#include "dem/simd/Lanes.hpp"
#include "dem/simd/PairScan.hpp"
#include "dem/simd/PairScanAvx512.hpp"

#ifdef DEM_PAIR_SCAN_ROWS
#include <immintrin.h>

#include <algorithm>
#include <cstdint>

namespace dem::simd {

static_assert(GatherOps::width == lanes::width);

/// What the pair loop gathers of each pair of a batch, lanes::width pairs at a time with gathers
/// and whole-lane stores: radii, v_i - v_j and the law's per-pair constants (Law::constantColumns
/// columns per listed pair, given: `constants` not null, or a law without any); for a contact
/// batch also w_i, w_j, the spring and, for a law that acts apart, the bridge flag. The same
/// numbers as the pair loop's scalar gathers; the lanes past the batch's end get pad()'s. For a
/// contact batch, `prefetch` takes the partners of the pairs 8 on, as the scalar loop does, and
/// `geometry` (m, R_i, R_j, v_i - v_j, w_i, w_j) gets each group's numbers as they are gathered
/// (no round trip through the batch); a bridge batch calls neither. With AVX-512, the row grains'
/// radii, v and w come from plain loads where the 8 rows lie within 8 grains (NearbyRows, as the
/// scan takes their positions). A law with rolling resistance (Law::hasRolling) also gets each
/// contact batch pair's rolling torque from `rolling` (3 doubles per list entry) where its state
/// says it touched at the last evaluation, else zero.
template <class Law, class State, class Batch, class Prefetch, class Geometry>
void gatherLanes(Batch& b, [[maybe_unused]] Index grains, double const* radius, double const* v, double const* w,
                 State const* states, typename Law::PairConstants const* constants, Prefetch const& prefetch,
                 Geometry const& geometry, [[maybe_unused]] double const* rolling = nullptr) {
    using O = GatherOps;
    using D = O::D;
    using I = O::I;
    constexpr int width = O::width;
    constexpr bool contacts = Batch::holdsContacts;
    using Words = StateWords<State>;
    static_assert(Words::perState == 4);  // a state: a record of 4 words (O::quads)
    constexpr int columns = Law::constantColumns;
    // k columns: the entry of list entry k's first constant.
    auto const timesColumns = [](I k) {
        if constexpr (columns == 2) return O::plus(k, k);
        else if constexpr (columns == 4) return O::plus(O::plus(k, k), O::plus(k, k));
        else return O::times(k, columns);
    };
    [[maybe_unused]] auto const* const words = reinterpret_cast<double const*>(states);
    int const n = b.size;
    D const zero = O::broadcast(0.0), quarter = O::broadcast(0.25);
    for (int m = 0; m < n; m += width) {
        if constexpr (contacts) {
            for (int q = m + 8; q < std::min(m + 8 + width, n); ++q) prefetch(b.partner[q]);
        }
        auto const valid = O::first(n - m);
        I const i = O::indices(b.row + m, valid), j = O::indices(b.partner + m, valid);
        I const k = O::indices(b.slot + m, valid);
        // The row grains' numbers: the 8 pairs' rows are a few grains in a row (sorted by row),
        // picked from plain loads where they lie within 8 grains (NearbyRows, AVX-512), else gathered.
#ifdef DEM_PAIR_SCAN_AVX512
        std::int32_t const r0 = b.row[m];
        bool const nearby = b.row[m + 7 - __builtin_clz(valid) + 24] - r0 < 8 && r0 + 8 <= grains;
        NearbyRows const rows(r0, i, valid);  // a few register operations; used where nearby
#else
        constexpr bool nearby = false;
        struct {
            D scalar(double const*, D fallback) const { return fallback; }
            void triple(double const*, D, D*) const {}
        } const rows;
#endif
        auto const rowTriple = [&](double const* a, D out[3]) {
            if (nearby) rows.triple(a, zero, out);
            else O::triples(zero, valid, i, a, out);
        };
        D const ri = nearby ? rows.scalar(radius, quarter) : O::singles(quarter, valid, i, radius);
        D const rj = O::singles(quarter, valid, j, radius);
        O::store(b.radiusI + m, ri);
        O::store(b.radiusJ + m, rj);
        D dv[3], vi[3], vj[3];
        rowTriple(v, vi);
        O::triples(zero, valid, j, v, vj);
        for (int d = 0; d < 3; ++d) dv[d] = O::minus(vi[d], vj[d]);
        [[maybe_unused]] D state[4];  // the spring's 3 words and the flags' word of each pair's state
        if constexpr (contacts) {
            D wi[3], wj[3];
            double* const spring[3] = {b.sx, b.sy, b.sz};
            rowTriple(w, wi);
            O::triples(zero, valid, j, w, wj);
            O::quads(zero, valid, k, words, state);
            for (int d = 0; d < 3; ++d) O::store(spring[d] + m, state[d]);
            if constexpr (Law::hasRolling) {
                D torque[3];
                O::triples(zero, valid, k, rolling, torque);
                double* const held[3] = {b.rolling.mx, b.rolling.my, b.rolling.mz};
                for (int d = 0; d < 3; ++d) O::store(held[d] + m, O::where(state[3], Words::contactBits, torque[d]));
            }
            using lanes::Real;
            auto const real = [](D a) { return reinterpret_cast<Real>(a); };
            geometry(m, real(ri), real(rj), real(dv[0]), real(dv[1]), real(dv[2]), real(wi[0]), real(wi[1]), real(wi[2]),
                     real(wj[0]), real(wj[1]), real(wj[2]));
        } else {
            double* const dvOut[3] = {b.dvx, b.dvy, b.dvz};
            for (int d = 0; d < 3; ++d) O::store(dvOut[d] + m, dv[d]);
        }
        if constexpr (Law::actsApart && contacts) {
            static_assert(Words::flagWord == 3);
            O::store(b.bridged + m, O::flagged(state[3], Words::bridgeBits));
        }
        if constexpr (columns > 0) {
            // PairConstants: `columns` doubles per listed pair, nothing else.
            static_assert(sizeof(typename Law::PairConstants) == columns * sizeof(double));
            auto const* const c = reinterpret_cast<double const*>(constants);
            I const kc = timesColumns(k);
            for (int column = 0; column < columns; ++column) O::store(b.constant[column] + m, O::singles(zero, valid, kc, c + column));
        }
    }
}

}  // namespace dem::simd

#endif
