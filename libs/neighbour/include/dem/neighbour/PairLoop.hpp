#pragma once
/// \file PairLoop.hpp
/// The one pair loop: every listed pair, its nearest image, the law, Newton's third law.
/// Instantiated once per compiled contact law; no virtual call or allocation inside.

#include "dem/contact/PairBatch.hpp"
#include "dem/contact/PairForce.hpp"
#include "dem/contact/PairGeometry.hpp"
#include "dem/core/Box.hpp"
#include "dem/core/Lanes.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/neighbour/VerletList.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#ifdef DEM_PAIR_SCAN_ROWS  // VerletList.hpp: the scan takes 8 (AVX-512) or 4 (AVX2) listed pairs at a time
#include <immintrin.h>

#include <cstddef>
#endif

namespace dem::neighbour {

/// Per-pair forces of one evaluation, kept only when an output asks for them (a write step).
struct PairForceRecord {
    std::vector<double> normalForce;              ///< F_n per list entry [N]
    std::vector<Eigen::Vector3d> tangentialForce; ///< f_t per list entry [N]
};

/// No pass behind the pair loop (computePairForces' default).
struct NoTrailing {
    static constexpr bool active = false;
    void operator()(int, Index, Index) const {}
};

/// A pass behind the pair loop: f(slot, begin, end) on the grains [begin, end) once their forces
/// are final (computePairForces). `slot` (0 to the thread count - 1) is never the same in two
/// calls at once: for the pass's own per-thread state.
template <class F>
struct Trailing {
    static constexpr bool active = true;
    F f;
    void operator()(int slot, Index begin, Index end) { f(slot, begin, end); }
};
template <class F>
Trailing<F> trailingPass(F f) {
    return {std::move(f)};
}

namespace detail {

/// Nearest image of r_i - r_j for positions wrapped into [0, L) (the time loop wraps them every
/// step): at most one period off, so a compare and a subtraction replace the division and
/// rounding of Box::minimumImage.
using NearestImage = Box::Displacement;

/// One call's share of the pair loop: rows [rowBegin, rowEnd). Forces on partners j < directEnd
/// go straight to p.force and p.torque; those on j >= directEnd (rows of a later thread) go to
/// the spill arrays, indexed from directEnd, which the caller adds in afterwards in a fixed order.
/// With a trailing pass (computePairForces), the grains [handOn.begin, rowEnd) are handed to it
/// as their forces become final.
struct HandOn {
    Index begin = 0;  ///< the first grain the loop hands on (the rest: the caller, after the spills)
    int block = 0;    ///< the share's number, for the pass
};
struct Rows {
    VerletList& list;
    ParticleArrays& p;
    NearestImage const& image;
    Eigen::Matrix3Xd const& velocity;
    Eigen::Matrix3Xd const& angularVelocity;
    double dt;
    PairForceRecord* record;
    Index rowBegin, rowEnd, directEnd;
    double* spillForce;
    double* spillTorque;
    HandOn handOn{};
};

/// Hands a share's grains [handOn.begin, rowEnd) to a trailing pass, in order, as they become final.
template <class Trailing>
struct TrailingGrains {
    Trailing& pass;
    int block;
    Index done, end;
    TrailingGrains(Trailing& t, Rows const& r) : pass(t), block(r.handOn.block), done(r.handOn.begin), end(r.rowEnd) {}
    /// Every grain below `limit` is final: its forces are summed and nothing reads it again.
    /// Handed on in whole runs of 8 grains (the integration's lane width) but at the end.
    void upTo(Index limit) {
        if constexpr (Trailing::active) {
            limit = limit >= end ? end : done + (limit - done) / 8 * 8;
            if (limit > done) {
                pass(block, done, limit);
                done = limit;
            }
        }
    }
};

/// r_ij = r_i - r_j of a listed pair (nearest image) and |r_ij|^2.
struct Separation {
    double x, y, z, squared;
};
inline Separation separation(double const* position, Index j, double xi, double yi, double zi, NearestImage const& image) {
    double dx = xi - position[3 * j], dy = yi - position[3 * j + 1];
    double const dz = zi - position[3 * j + 2];
    image.apply(dx, dy);
    return {dx, dy, dz, dx * dx + dy * dy + dz * dz};
}

/// How far apart the centres of a pair may be while it interacts: touching, plus the law's reach
/// where a bridge joins it.
template <class Law>
double interactionRange(contact::PairState const& state, double touching, double reach) {
    if constexpr (Law::hasCohesion) return touching + (state.bridge != 0 ? reach : 0.0);
    else return touching;
}

/// Whether a listed pair at |r_ij|^2 interacts, without a square root: touching, or held by a
/// bridge within the law's reach. A pair that no longer does is released (spring, bridge).
template <class Law>
bool interacting(contact::PairState& state, double squared, double touching, double reach) {
    double const range = interactionRange<Law>(state, touching, reach);
    if (squared > range * range) {
        if (state.active()) Law::release(state);
        return false;
    }
    return true;
}

#ifdef DEM_PAIR_SCAN_ROWS
/// A pair state as 8-byte words, for the vector loads and gathers of scanLanes, scanFour and gatherLanes:
/// the spring in the first three, the bridge and contact flags sharing one word, read as one.
namespace stateWords {
using contact::PairState;
static_assert(sizeof(PairState) % 8 == 0 && offsetof(PairState, bridge) / 8 == offsetof(PairState, contact) / 8);
static_assert(offsetof(PairState, tangentialSpring) == 0);
inline constexpr int perState = static_cast<int>(sizeof(PairState) / 8);
inline constexpr int flagWord = static_cast<int>(offsetof(PairState, bridge) / 8);
inline constexpr long long bridgeBits = 0xffLL << (8 * (offsetof(PairState, bridge) % 8));
inline constexpr long long contactBits = 0xffLL << (8 * (offsetof(PairState, contact) % 8));
}  // namespace stateWords

/// What a vector scan reads of the list: the states, partners and row grains of its listed
/// pairs [begin, end), those of the rows [rowBegin, rowEnd).
struct ListedPairs {
    contact::PairState* states;
    std::int32_t const* partners;
    std::int32_t const* rowOf;
    std::int32_t begin, end;
    ListedPairs(VerletList& list, Index rowBegin, Index rowEnd)
        : states(list.states().data()), partners(list.neighbours().data()), rowOf(list.rows().data()),
          begin(list.offsets()[static_cast<std::size_t>(rowBegin)]), end(list.offsets()[static_cast<std::size_t>(rowEnd)]) {}
};

/// The pairs of a vector scan's lanes `released` (bits from the lane of list entry k0 on), which
/// no longer interact with a spring or bridge left, let go of them (rare).
template <class Law>
void releaseLanes(contact::PairState* states, std::int32_t k0, unsigned released) {
    while (released != 0) [[unlikely]] {
        Law::release(states[k0 + __builtin_ctz(released)]);
        released &= released - 1;
    }
}

/// A batch that got `added` pairs at its end: evaluated once it has no room for `lanes` more (a
/// vector scan's group), then `after()`.
template <int lanes, class EvaluateBatch, class After>
void advanceBatch(contact::PairCandidates& t, int& size, int added, EvaluateBatch&& evaluateBatch, After&& after) {
    size += added;
    if (size > contact::PairCandidates::capacity - lanes) {
        t.size = size;
        evaluateBatch();
        size = 0;
        after();
    }
}
#endif

#ifdef DEM_PAIR_SCAN_AVX512

/// The numbers of 8 lanes' row grains i where they lie within 8 grains of the first lane's,
/// `first` (and first + 8 <= the grain count): one plain load of 8 entries (or 3 of 24) and
/// permutes instead of a gather per array. Lanes outside `valid` get `fallback`.
struct NearbyRows {
    __m512i local, local3;  ///< i - first and 3 (i - first), 64-bit
    std::int32_t first;
    __mmask8 valid;
    NearbyRows(std::int32_t firstRow, __m256i i, __mmask8 lanes) : first(firstRow), valid(lanes) {
        __m256i const l = _mm256_sub_epi32(i, _mm256_set1_epi32(first));
        local = _mm512_cvtepi32_epi64(l);
        local3 = _mm512_cvtepi32_epi64(_mm256_add_epi32(l, _mm256_add_epi32(l, l)));
    }
    /// a[i] of each lane.
    __m512d scalar(double const* a, __m512d fallback) const {
        return _mm512_mask_mov_pd(fallback, valid, _mm512_permutexvar_pd(local, _mm512_loadu_pd(a + first)));
    }
    /// a[3 i + c], c = 0, 1, 2, of each lane.
    void triple(double const* a, __m512d fallback, __m512d out[3]) const {
        double const* const w = a + 3 * static_cast<std::ptrdiff_t>(first);
        __m512d const a0 = _mm512_loadu_pd(w), a1 = _mm512_loadu_pd(w + 8), a2 = _mm512_loadu_pd(w + 16);
        // Entry idx (0 .. 23) of the 24 doubles: from a0, a1 below 16, from a2 above.
        for (int c = 0; c < 3; ++c) {
            __m512i const idx = _mm512_add_epi64(local3, _mm512_set1_epi64(c));
            __m512d const picked = _mm512_mask_blend_pd(_mm512_cmpge_epi64_mask(idx, _mm512_set1_epi64(16)),
                                                        _mm512_permutex2var_pd(a0, idx, a1), _mm512_permutexvar_pd(idx, a2));
            out[c] = _mm512_mask_mov_pd(fallback, valid, picked);
        }
    }
};

/// The batched loop's scan with AVX-512, 8 listed pairs at a time across rows (VerletList::rows):
/// the same tests as the scalar scan (pairRowsBatched) on the same numbers, each batch's pairs
/// compressed into its end by a mask instead of written one by one at both ends (a wet law's scan
/// wrote 14 numbers per listed pair, a dry law's 7; here 14 or 7 stores per 8 pairs). The partners'
/// positions and radii are gathered; the row grains' are picked by permutes from plain loads, and
/// the pairs' flags from their states' four 32-byte records in a row (gathered, the flags alone
/// took a third of the scan). A batch is evaluated once it has no room for 8 more pairs, so the
/// batches are cut at other places than by the scalar scan, which changes only the order in which
/// a grain's sums take its contacts' and its bridges' forces. With the scalar scan cut at the same
/// places, 50,000 wet steps (two threads) and 25,000 dry ones give identical time folders. On the
/// full-size flows, one thread: wet 1.17x, dry 0.95x-1.07x (paired medians of 11 alternated
/// 1,000-step runs, noisy host). After each batch's evaluation, afterBatch(row, contacts, apart)
/// gets the first row not yet scanned in full and the two batches' sizes.
template <class Law, class Evaluate, class EvaluateApart, class AfterBatch>
void scanLanes(VerletList& list, double const* x, double const* radius, Index grains, NearestImage const& periods,
               double reach, Index rowBegin, Index rowEnd, contact::PairBatch& b, contact::BridgeBatch& bridges, int& contacts,
               int& apart, Evaluate&& evaluate, EvaluateApart&& evaluateApart, AfterBatch&& afterBatch) {
    using stateWords::bridgeBits, stateWords::contactBits, stateWords::flagWord;
    constexpr int wordsPerState = stateWords::perState;
    auto const [states, partners, rowOf, kBegin, kEnd] = ListedPairs(list, rowBegin, rowEnd);
    // Not periodic: a half period of infinity (Box::displacement), which no separation exceeds.
    __m512d const halfX = _mm512_set1_pd(periods.hx), halfY = _mm512_set1_pd(periods.hy);
    __m512d const minusHalfX = _mm512_set1_pd(-periods.hx), minusHalfY = _mm512_set1_pd(-periods.hy);
    __m512d const periodX = _mm512_set1_pd(periods.lx), periodY = _mm512_set1_pd(periods.ly);
    [[maybe_unused]] __m512d const reachLanes = _mm512_set1_pd(reach);
    __m512d const zero = _mm512_setzero_pd();
    __m256i const iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    auto const put = [](contact::PairCandidates& t, int at, __mmask8 m, __m256i slot, __m256i i, __m256i j, __m512d dx,
                        __m512d dy, __m512d dz, __m512d d2) {
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.slot + at), _mm256_maskz_compress_epi32(m, slot));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.row + at), _mm256_maskz_compress_epi32(m, i));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.partner + at), _mm256_maskz_compress_epi32(m, j));
        _mm512_storeu_pd(t.dx + at, _mm512_maskz_compress_pd(m, dx));
        _mm512_storeu_pd(t.dy + at, _mm512_maskz_compress_pd(m, dy));
        _mm512_storeu_pd(t.dz + at, _mm512_maskz_compress_pd(m, dz));
        _mm512_storeu_pd(t.distance2 + at, _mm512_maskz_compress_pd(m, d2));
    };
    for (std::int32_t k0 = kBegin; k0 < kEnd; k0 += 8) {
        auto const valid = static_cast<__mmask8>(kEnd - k0 >= 8 ? 0xff : (1u << (kEnd - k0)) - 1u);
        __m256i const slot = _mm256_add_epi32(_mm256_set1_epi32(k0), iota);
        __m256i const j = _mm256_maskz_loadu_epi32(valid, partners + k0);
        __m256i const i = _mm256_maskz_loadu_epi32(valid, rowOf + k0);
        __m256i const j3 = _mm256_add_epi32(j, _mm256_add_epi32(j, j));
        // The row grains' positions and radii. The 8 pairs' rows are a few grains in a row (3.95
        // pairs per row): within 8 of the first, they are picked from 3 and 1 plain loads by
        // permutes; otherwise gathered.
        __m512d xi, yi, zi, ri;
        std::int32_t const r0 = rowOf[k0];
        if (rowOf[k0 + 7 - __builtin_clz(valid) + 24] - r0 < 8 && r0 + 8 <= grains) [[likely]] {
            NearbyRows const rows(r0, i, 0xff);
            __m512d xyz[3];
            rows.triple(x, zero, xyz);
            xi = xyz[0];
            yi = xyz[1];
            zi = xyz[2];
            ri = rows.scalar(radius, zero);
        } else {
            __m256i const i3 = _mm256_add_epi32(i, _mm256_add_epi32(i, i));
            xi = _mm512_mask_i32gather_pd(zero, valid, i3, x, 8);
            yi = _mm512_mask_i32gather_pd(zero, valid, i3, x + 1, 8);
            zi = _mm512_mask_i32gather_pd(zero, valid, i3, x + 2, 8);
            ri = _mm512_mask_i32gather_pd(zero, valid, i, radius, 8);
        }
        // r_ij = r_i - r_j, nearest image (NearestImage::apply: at most one period off).
        auto const nearest = [](__m512d d, __m512d half, __m512d minusHalf, __m512d period) {
            __mmask8 const over = _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ), under = _mm512_cmp_pd_mask(d, minusHalf, _CMP_LT_OQ);
            return _mm512_mask_add_pd(_mm512_mask_sub_pd(d, over, d, period), under, d, period);
        };
        __m512d const dx = nearest(_mm512_sub_pd(xi, _mm512_mask_i32gather_pd(zero, valid, j3, x, 8)), halfX, minusHalfX, periodX);
        __m512d const dy = nearest(_mm512_sub_pd(yi, _mm512_mask_i32gather_pd(zero, valid, j3, x + 1, 8)), halfY, minusHalfY, periodY);
        __m512d const dz = _mm512_sub_pd(zi, _mm512_mask_i32gather_pd(zero, valid, j3, x + 2, 8));
        // |r_ij|^2 as the scalar scan's dx * dx + dy * dy + dz * dz.
        __m512d const d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)));
        __m512d const touching = _mm512_add_pd(ri, _mm512_mask_i32gather_pd(zero, valid, j, radius, 8));
        __m512i flags;
        if (valid == 0xff) {
            // The 8 states are 32 words in a row: 4 loads and two permutes instead of a gather.
            static_assert(wordsPerState == 4);
            auto const* const words = reinterpret_cast<long long const*>(states + k0);
            __m512i const a0 = _mm512_loadu_si512(words), a1 = _mm512_loadu_si512(words + 8);
            __m512i const a2 = _mm512_loadu_si512(words + 16), a3 = _mm512_loadu_si512(words + 24);
            __m512i const pick = _mm512_setr_epi64(flagWord, 4 + flagWord, 8 + flagWord, 12 + flagWord, flagWord, 4 + flagWord,
                                                   8 + flagWord, 12 + flagWord);
            flags = _mm512_mask_blend_epi64(0xf0, _mm512_permutex2var_epi64(a0, pick, a1), _mm512_permutex2var_epi64(a2, pick, a3));
        } else {
            __m256i const word =
                _mm256_add_epi32(_mm256_mullo_epi32(slot, _mm256_set1_epi32(wordsPerState)), _mm256_set1_epi32(flagWord));
            flags = _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), valid, word, states, 8);
        }
        __m512d range = touching;
        if constexpr (Law::hasCohesion) {
            range = _mm512_mask_add_pd(touching, _mm512_test_epi64_mask(flags, _mm512_set1_epi64(bridgeBits)), touching, reachLanes);
        }
        __mmask8 const interacts = valid & _mm512_cmp_pd_mask(d2, _mm512_mul_pd(range, range), _CMP_LE_OQ);
        __mmask8 inContact = interacts;
        if constexpr (Law::hasCohesion) inContact = interacts & _mm512_cmp_pd_mask(d2, _mm512_mul_pd(touching, touching), _CMP_LE_OQ);
        // No longer interacting, with a spring or bridge left: released (rare).
        unsigned released = _mm512_mask_test_epi64_mask(valid & static_cast<__mmask8>(~interacts), flags,
                                                        _mm512_set1_epi64(bridgeBits | contactBits));
        releaseLanes<Law>(states, k0, released);
        // The chosen lanes at a batch's end; the batch evaluated once it has no room for 8 more.
        auto const append = [&](contact::PairCandidates& t, int& size, __mmask8 m, auto&& evaluateBatch) {
            put(t, size, m, slot, i, j, dx, dy, dz, d2);
            advanceBatch<8>(t, size, __builtin_popcount(m), evaluateBatch, [&] { afterBatch(r0, contacts, apart); });
        };
        append(b, contacts, inContact, evaluate);
        if constexpr (Law::hasCohesion) append(bridges, apart, static_cast<__mmask8>(interacts & ~inContact), evaluateApart);
    }
}

#endif

#ifdef DEM_PAIR_SCAN_ROWS
/// The vector operations of gatherLanes on one group of a batch's pairs: 8 lanes with AVX-512,
/// 4 with AVX2 (whose masks are lanes of all-ones rather than bits).
#ifdef DEM_PAIR_SCAN_AVX512
struct GatherOps {
    static constexpr int width = 8;
    using D = __m512d;  ///< a double per lane
    using I = __m256i;  ///< a 32-bit index per lane
    using M = __mmask8;
    static M first(int count) { return static_cast<M>(count >= 8 ? 0xff : (1u << count) - 1u); }
    static I indices(std::int32_t const* p, M m) { return _mm256_maskz_loadu_epi32(m, p); }
    static I plus(I a, I b) { return _mm256_add_epi32(a, b); }
    static I constant(std::int32_t c) { return _mm256_set1_epi32(c); }
    static D broadcast(double v) { return _mm512_set1_pd(v); }
    static D gather(D fallback, M m, I at, double const* base) { return _mm512_mask_i32gather_pd(fallback, m, at, base, 8); }
    static D minus(D a, D b) { return _mm512_sub_pd(a, b); }
    static void store(double* p, D a) { _mm512_storeu_pd(p, a); }
    /// 1.0 where the 64-bit word at[l] of `words` has any of `bits`, else 0.0.
    static D flagged(M m, I at, long long const* words, long long bits) {
        __m512i const w = _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), m, at, words, 8);
        return _mm512_maskz_mov_pd(_mm512_test_epi64_mask(w, _mm512_set1_epi64(bits)), _mm512_set1_pd(1.0));
    }
};
#else
struct GatherOps {
    static constexpr int width = 4;
    using D = __m256d;
    using I = __m128i;
    struct M {
        __m128i words;   ///< all-ones 32-bit lanes where valid
        __m256d doubles; ///< the same as 64-bit lanes
    };
    static M first(int count) {
        __m128i const w = _mm_cmpgt_epi32(_mm_set1_epi32(count), _mm_setr_epi32(0, 1, 2, 3));
        return {w, _mm256_castsi256_pd(_mm256_cvtepi32_epi64(w))};
    }
    static I indices(std::int32_t const* p, M m) { return _mm_maskload_epi32(p, m.words); }
    static I plus(I a, I b) { return _mm_add_epi32(a, b); }
    static I constant(std::int32_t c) { return _mm_set1_epi32(c); }
    static D broadcast(double v) { return _mm256_set1_pd(v); }
    static D gather(D fallback, M m, I at, double const* base) { return _mm256_mask_i32gather_pd(fallback, base, at, m.doubles, 8); }
    static D minus(D a, D b) { return _mm256_sub_pd(a, b); }
    static void store(double* p, D a) { _mm256_storeu_pd(p, a); }
    static D flagged(M m, I at, long long const* words, long long bits) {
        __m256i const w = _mm256_mask_i32gather_epi64(_mm256_setzero_si256(), words, at, _mm256_castpd_si256(m.doubles), 8);
        __m256i const none = _mm256_cmpeq_epi64(_mm256_and_si256(w, _mm256_set1_epi64x(bits)), _mm256_setzero_si256());
        return _mm256_andnot_pd(_mm256_castsi256_pd(none), _mm256_set1_pd(1.0));
    }
};
#endif
static_assert(GatherOps::width == lanes::width);

/// What the batched loop gathers of each pair of a batch, lanes::width pairs at a time with
/// gathers and whole-lane stores (pair by pair, a contact's 18 to 21 numbers were as many loads
/// and stores): radii, v_i - v_j and a wet law's constants (given: `constants` not null, or a dry
/// law); for a contact batch also w_i, w_j, the spring and a wet law's bridge flag. The same
/// numbers as the scalar loops in pairRowsBatched; the lanes past the batch's end get pad()'s.
/// For a contact batch, `prefetch` takes the partners of the pairs 8 on, as the scalar loop
/// does, and `geometry` (m, R_i, R_j, v_i - v_j, w_i, w_j) gets each group's numbers as they are
/// gathered (no round trip through the batch); a bridge batch calls neither. AVX-512, paired
/// medians of 7 to 9 alternated 1,000-step runs, full-size flows, one thread: the contact
/// batch's gathers wet 1.056x, dry 1.03x; the bridge batch's wet 1.008x; the geometry from the
/// gathered lanes dry 1.02x, wet 1.01x. The row grains' radii, v and w from plain loads where the
/// 8 rows lie within 8 grains (NearbyRows, as the scan takes their positions; AVX-512 only): dry
/// 1.038x, wet 1.020x (paired medians of 11 alternated 2,000-step runs), the same bits.
template <class Law, class Batch, class Prefetch, class Geometry>
void gatherLanes(Batch& b, [[maybe_unused]] Index grains, double const* radius, double const* v, double const* w,
                 contact::PairState const* states, typename Law::PairConstants const* constants, Prefetch const& prefetch,
                 Geometry const& geometry) {
    using O = GatherOps;
    using D = O::D;
    using I = O::I;
    constexpr int width = O::width;
    constexpr bool contacts = std::is_same_v<Batch, contact::PairBatch>;
    static_assert(stateWords::perState == 4);  // the spring's words at 4 k (k4 below)
    [[maybe_unused]] auto const* const words = reinterpret_cast<double const*>(states);
    int const n = b.size;
    D const zero = O::broadcast(0.0), quarter = O::broadcast(0.25);
    auto const three = [](I a) { return O::plus(a, O::plus(a, a)); };
    for (int m = 0; m < n; m += width) {
        if constexpr (contacts) {
            for (int q = m + 8; q < std::min(m + 8 + width, n); ++q) prefetch(b.partner[q]);
        }
        auto const valid = O::first(n - m);
        I const i = O::indices(b.row + m, valid), j = O::indices(b.partner + m, valid);
        I const k = O::indices(b.slot + m, valid);
        I const i3 = three(i), j3 = three(j);
        I const k2 = O::plus(k, k), k4 = O::plus(k2, k2);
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
            else for (int d = 0; d < 3; ++d) out[d] = O::gather(zero, valid, i3, a + d);
        };
        D const ri = nearby ? rows.scalar(radius, quarter) : O::gather(quarter, valid, i, radius);
        D const rj = O::gather(quarter, valid, j, radius);
        O::store(b.radiusI + m, ri);
        O::store(b.radiusJ + m, rj);
        D dv[3], vi[3];
        rowTriple(v, vi);
        for (int d = 0; d < 3; ++d) dv[d] = O::minus(vi[d], O::gather(zero, valid, j3, v + d));
        if constexpr (contacts) {
            D wi[3], wj[3];
            double* const spring[3] = {b.sx, b.sy, b.sz};
            rowTriple(w, wi);
            for (int d = 0; d < 3; ++d) {
                wj[d] = O::gather(zero, valid, j3, w + d);
                O::store(spring[d] + m, O::gather(zero, valid, k4, words + d));
            }
            using lanes::Real;
            auto const real = [](D a) { return reinterpret_cast<Real>(a); };
            geometry(m, real(ri), real(rj), real(dv[0]), real(dv[1]), real(dv[2]), real(wi[0]), real(wi[1]), real(wi[2]),
                     real(wj[0]), real(wj[1]), real(wj[2]));
        } else {
            double* const dvOut[3] = {b.dvx, b.dvy, b.dvz};
            for (int d = 0; d < 3; ++d) O::store(dvOut[d] + m, dv[d]);
        }
        if constexpr (Law::hasCohesion) {
            if constexpr (contacts) {
                O::store(b.bridged + m, O::flagged(valid, O::plus(k4, O::constant(stateWords::flagWord)),
                                                   reinterpret_cast<long long const*>(states), stateWords::bridgeBits));
            }
            using Constants = typename Law::PairConstants;
            static_assert(sizeof(Constants) == 16 && offsetof(Constants, pull) == 0 && offsetof(Constants, inverseDecay) == 8);
            auto const* const c = reinterpret_cast<double const*>(constants);
            O::store(b.pull + m, O::gather(zero, valid, k2, c));
            O::store(b.inverseDecay + m, O::gather(zero, valid, k2, c + 1));
        }
    }
}
#endif

#ifdef DEM_PAIR_SCAN_AVX2
/// Permutes that compress the lanes a 4-bit mask picks to the front, for AVX2, which has no
/// compressing store: for each mask, the 32-bit elements to take of 4 doubles (two each) and of
/// 4 32-bit integers. The entries past the picked lanes repeat element 0 (nothing reads them:
/// the batches' pad() overwrites them before an evaluation).
struct CompressPermutes {
    alignas(32) std::int32_t doubles[16][8];
    alignas(32) std::int32_t words[16][8];
};
inline constexpr CompressPermutes compressPermutes = [] {
    CompressPermutes t{};
    for (int m = 0; m < 16; ++m) {
        int at = 0;
        for (int l = 0; l < 4; ++l) {
            if ((m >> l & 1) == 0) continue;
            t.doubles[m][2 * at] = 2 * l;
            t.doubles[m][2 * at + 1] = 2 * l + 1;
            t.words[m][at] = l;
            ++at;
        }
    }
    return t;
}();

/// The batched loop's scan with AVX2 (and FMA), 4 listed pairs at a time across rows
/// (VerletList::rows): scanLanes' tests on the same numbers, with gathers for both grains'
/// positions and radii, the pairs' flags from 4 plain loads (gathered in a block's last group),
/// and each batch's pairs compressed into its end by table-driven permutes. A batch is evaluated once it has no room for 4 more pairs. With the
/// scalar scan cut at the same places, 50,000 steps of each full-size flow give identical time
/// folders. One thread, full-size flows, an AVX2 build (`-march=haswell`) on the Intel host:
/// wet 1.137x (paired median of 7 alternated 2,000-step runs; the scalar scan writes a wet
/// law's every pair at both batches' ends), dry 0.98x-1.03x (three invocations of 5-9 rounds).
/// afterBatch(row, contacts, apart) as in scanLanes.
template <class Law, class Evaluate, class EvaluateApart, class AfterBatch>
void scanFour(VerletList& list, double const* x, double const* radius, NearestImage const& periods, double reach,
              Index rowBegin, Index rowEnd, contact::PairBatch& b, contact::BridgeBatch& bridges, int& contacts, int& apart,
              Evaluate&& evaluate, EvaluateApart&& evaluateApart, AfterBatch&& afterBatch) {
    using stateWords::bridgeBits, stateWords::contactBits, stateWords::flagWord;
    constexpr int wordsPerState = stateWords::perState;
    auto const [states, partners, rowOf, kBegin, kEnd] = ListedPairs(list, rowBegin, rowEnd);
    auto const* const words = reinterpret_cast<long long const*>(states);
    // Not periodic: a half period of infinity (Box::displacement), which no separation exceeds.
    __m256d const halfX = _mm256_set1_pd(periods.hx), halfY = _mm256_set1_pd(periods.hy);
    __m256d const minusHalfX = _mm256_set1_pd(-periods.hx), minusHalfY = _mm256_set1_pd(-periods.hy);
    __m256d const periodX = _mm256_set1_pd(periods.lx), periodY = _mm256_set1_pd(periods.ly);
    [[maybe_unused]] __m256d const reachLanes = _mm256_set1_pd(reach);
    __m128i const iota = _mm_setr_epi32(0, 1, 2, 3);
    __m256i const noFlags = _mm256_setzero_si256();
    // Gathers of all 4 lanes, with a source of zeros (_mm256_i32gather_pd's undefined one set
    // GCC 12's -Wmaybe-uninitialized off).
    auto const gather = [all = GatherOps::first(4), zero = GatherOps::broadcast(0.0)](double const* a, __m128i at) {
        return GatherOps::gather(zero, all, at, a);
    };
    auto const put = [](contact::PairCandidates& t, int at, int m, __m128i slot, __m128i i, __m128i j, __m256d dx, __m256d dy,
                        __m256d dz, __m256d d2) {
        __m256i const pd = _mm256_load_si256(reinterpret_cast<__m256i const*>(compressPermutes.doubles[m]));
        __m256i const pw = _mm256_load_si256(reinterpret_cast<__m256i const*>(compressPermutes.words[m]));
        auto const words4 = [pw](__m128i a) { return _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_zextsi128_si256(a), pw)); };
        auto const doubles4 = [pd](__m256d a) { return _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(a), pd)); };
        _mm_storeu_si128(reinterpret_cast<__m128i*>(t.slot + at), words4(slot));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(t.row + at), words4(i));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(t.partner + at), words4(j));
        _mm256_storeu_pd(t.dx + at, doubles4(dx));
        _mm256_storeu_pd(t.dy + at, doubles4(dy));
        _mm256_storeu_pd(t.dz + at, doubles4(dz));
        _mm256_storeu_pd(t.distance2 + at, doubles4(d2));
    };
    // d - L where d > L/2, d + L where d < -L/2 (NearestImage::apply).
    auto const nearest = [](__m256d d, __m256d half, __m256d minusHalf, __m256d period) {
        __m256d const over = _mm256_cmp_pd(d, half, _CMP_GT_OQ), under = _mm256_cmp_pd(d, minusHalf, _CMP_LT_OQ);
        return _mm256_blendv_pd(_mm256_blendv_pd(d, _mm256_sub_pd(d, period), over), _mm256_add_pd(d, period), under);
    };
    for (std::int32_t k0 = kBegin; k0 < kEnd; k0 += 4) {
        int const left = kEnd - k0;
        int const valid = left >= 4 ? 0xf : (1 << left) - 1;
        auto const validLanes = GatherOps::first(left);
        __m128i const slot = _mm_add_epi32(_mm_set1_epi32(k0), iota);
        // Lanes past the end: grain 0 (valid addresses for the gathers), masked out below.
        __m128i const j = GatherOps::indices(partners + k0, validLanes);
        __m128i const i = GatherOps::indices(rowOf + k0, validLanes);
        __m128i const i3 = _mm_add_epi32(i, _mm_add_epi32(i, i)), j3 = _mm_add_epi32(j, _mm_add_epi32(j, j));
        __m256d const dx = nearest(_mm256_sub_pd(gather(x, i3), gather(x, j3)), halfX, minusHalfX, periodX);
        __m256d const dy =
            nearest(_mm256_sub_pd(gather(x + 1, i3), gather(x + 1, j3)), halfY, minusHalfY, periodY);
        __m256d const dz = _mm256_sub_pd(gather(x + 2, i3), gather(x + 2, j3));
        // |r_ij|^2 as the scalar scan's dx * dx + dy * dy + dz * dz.
        __m256d const d2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy)));
        __m256d const touching = _mm256_add_pd(gather(radius, i), gather(radius, j));
        __m256i flags;
        if (valid == 0xf) {
            // The 4 states are 4 x 32 bytes in a row: 4 loads and 3 shuffles instead of a gather.
            static_assert(wordsPerState == 4 && flagWord == 3);
            auto const* const at = reinterpret_cast<__m256i const*>(words + 4 * static_cast<std::ptrdiff_t>(k0));
            __m256i const s01 = _mm256_unpackhi_epi64(_mm256_loadu_si256(at), _mm256_loadu_si256(at + 1));
            __m256i const s23 = _mm256_unpackhi_epi64(_mm256_loadu_si256(at + 2), _mm256_loadu_si256(at + 3));
            flags = _mm256_permute2x128_si256(s01, s23, 0x31);
        } else {
            __m128i const flagAt = _mm_add_epi32(_mm_mullo_epi32(slot, _mm_set1_epi32(wordsPerState)), _mm_set1_epi32(flagWord));
            flags = _mm256_mask_i32gather_epi64(noFlags, words, flagAt, _mm256_castpd_si256(validLanes.doubles), 8);
        }
        auto const any = [flags, noFlags](long long bits) {
            return ~_mm256_movemask_pd(_mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(flags, _mm256_set1_epi64x(bits)), noFlags))) & 0xf;
        };
        __m256d range = touching;
        if constexpr (Law::hasCohesion) {
            __m256d const bridged = _mm256_castsi256_pd(_mm256_xor_si256(
                _mm256_cmpeq_epi64(_mm256_and_si256(flags, _mm256_set1_epi64x(bridgeBits)), noFlags), _mm256_set1_epi64x(-1)));
            range = _mm256_blendv_pd(touching, _mm256_add_pd(touching, reachLanes), bridged);
        }
        int const interacts = valid & _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(range, range), _CMP_LE_OQ));
        int inContact = interacts;
        if constexpr (Law::hasCohesion) inContact = interacts & _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(touching, touching), _CMP_LE_OQ));
        // No longer interacting, with a spring or bridge left: released (rare).
        unsigned released = static_cast<unsigned>(valid & ~interacts & any(bridgeBits | contactBits));
        releaseLanes<Law>(states, k0, released);
        std::int32_t const r0 = rowOf[k0];
        // The chosen lanes at a batch's end; the batch evaluated once it has no room for 4 more.
        auto const append = [&](contact::PairCandidates& t, int& size, int m, auto&& evaluateBatch) {
            put(t, size, m, slot, i, j, dx, dy, dz, d2);
            advanceBatch<4>(t, size, __builtin_popcount(static_cast<unsigned>(m)), evaluateBatch, [&] { afterBatch(r0, contacts, apart); });
        };
        append(b, contacts, inContact, evaluate);
        if constexpr (Law::hasCohesion) append(bridges, apart, interacts & ~inContact, evaluateApart);
    }
}
#endif

/// Batched (every law): the listed pairs are tested in list order
/// (with AVX-512 8 at a time, scanLanes; with AVX2 4 at a time, scanFour; else one by one, below)
/// (no square root: apart is d^2 > (R_i + R_j)^2, or beyond R_i + R_j + d_rupt for a bridged pair;
/// those that no longer interact are released), and the interacting ones are
/// gathered without a branch on the test (each pair is written at a batch's end, which only an
/// interacting pair advances: 1.04x, paired median of 15 alternated runs on the full-size dry
/// flow). Pairs in contact go to a contact::PairBatch; a wet law's bridged pairs that are apart go
/// to a contact::BridgeBatch (each pair is written at both batches' ends, again without a branch): their
/// force is normal only, so they skip the rotations, the spring and the torques. The rest of a pair
/// (radii, velocities, history) is gathered when its batch is evaluated. A full batch is evaluated
/// in loops over its pairs: geometry and kinematics, then the law (ContactLaw::evaluate or
/// evaluateApart), both without branches, so the compiler vectorises them and the processor
/// overlaps many pairs' square roots and divisions (one pair at a time, each pair's long chain of
/// dependent operations was the cost: in a flow nearly every contact slides). The forces are then
/// added in list order, each straight to both grains: a running sum per row, added at the row's
/// end as one plain pass does, needed a branch at every row change, at random (dry 1.13x, wet
/// 1.15x without it, paired medians of 11 alternated 1,000-step runs). A grain's sums thus come in
/// another order than in one plain pass (the same to round-off), still fixed by the list and its
/// states. With a trailing pass, the grains below the first row of either batch's pending pairs
/// and below the scan are final after each batch's evaluation: they go to the pass then.
template <class Law, class Trailing = NoTrailing>
PairLoopStatistics pairRowsBatched(Law const& law, Rows const& r, typename Law::PairConstants const* constants, Trailing&& trailing = {}) {
    auto& [list, p, image, velocity, angularVelocity, dt, record, rowBegin, rowEnd, directEnd, spillForce, spillTorque, _] = r;
    TrailingGrains<std::remove_reference_t<Trailing>> trail(trailing, r);
    [[maybe_unused]] constexpr int capacity = contact::PairCandidates::capacity;
    PairLoopStatistics stats;
    [[maybe_unused]] auto const* const offsets = list.offsets().data();
    [[maybe_unused]] auto const* const partners = list.neighbours().data();
    auto* const states = list.states().data();
    double const* const x = p.position.data();
    double const* const radius = p.radius.data();
    double const* const v = velocity.data();
    double const* const w = angularVelocity.data();
    double* const force = p.force.data();
    double* const torque = p.torque.data();
    using lanes::load;
    using lanes::Real;
    using lanes::store;

    contact::PairBatch b;
    // Where the force on j of a pair goes: p.force, or the spill of rows of a later thread.
    // These lambdas hold copies of the pointers (captured by value), and the batches' evaluations
    // copy them again into locals: a store of a one-byte flag may change anything in memory as far
    // as the compiler knows, so it reloaded every pointer reached through a capture after each.
    auto forceOn = [=](Index j) { return j < directEnd ? force + 3 * j : spillForce + 3 * (j - directEnd); };
    auto torqueOn = [=](Index j) { return j < directEnd ? torque + 3 * j : spillTorque + 3 * (j - directEnd); };
    // F on row grain i, -F on its partner j.
    auto addForce = [=](Index i, Index j, double fx, double fy, double fz) {
        force[3 * i] += fx;
        force[3 * i + 1] += fy;
        force[3 * i + 2] += fz;
        double* const fj = forceOn(j);
        fj[0] -= fx;
        fj[1] -= fy;
        fj[2] -= fz;
    };
    // What either batch gathers of its pair m (grains i, j): radii, v_i - v_j and (wet laws) the
    // bridge's constants.
    auto gatherRadiiAndVelocity = [=, &law](auto& t, int m, Index i, Index j) {
        t.radiusI[m] = radius[i];
        t.radiusJ[m] = radius[j];
        t.dvx[m] = v[3 * i] - v[3 * j];
        t.dvy[m] = v[3 * i + 1] - v[3 * j + 1];
        t.dvz[m] = v[3 * i + 2] - v[3 * j + 2];
        if constexpr (Law::hasCohesion) {
            auto const c = constants != nullptr ? constants[t.slot[m]] : law.pairConstants(radius[i], radius[j]);
            t.pull[m] = c.pull;
            t.inverseDecay[m] = c.inverseDecay;
        }
    };
    // |r_ij| and the unit normal n = r_ij / |r_ij| of the lanes of pairs m .. m + lanes::width - 1.
    struct Normal {
        Real distance, x, y, z;
    };
    auto normalOf = [](contact::PairCandidates const& t, int m) {
        auto const [distance, inverse] = lanes::rootAndInverse(load(t.distance2 + m));
        return Normal{distance, load(t.dx + m) * inverse, load(t.dy + m) * inverse, load(t.dz + m) * inverse};
    };

    auto evaluate = [&] {
        auto const gather = gatherRadiiAndVelocity;
        auto const add = addForce;
        auto const forceOnJ = forceOn;
        auto const torqueOnJ = torqueOn;
        auto* const pairStates = states;
        double const* const spin = w;
        double* const torques = torque;
        PairForceRecord* const forces = record;
        int const n = b.size;
        // The rest of each interacting pair: radii, v_i - v_j, w_i, w_j and its history.
        // Geometry and kinematics (docs/physics.md 3) of lanes m .. m + lanes::width - 1, stored in
        // the batch: n, g, the lever arms R - h/2, dg/dt = (v_i - v_j).n and v_t = v_rel -
        // (v_rel.n) n with v_rel = (v_i - v_j) - (a_i w_i + a_j w_j) x n.
        auto const geometry = [&b, normalOf](int m, Real ri, Real rj, Real dvx, Real dvy, Real dvz, Real wix, Real wiy,
                                             Real wiz, Real wjx, Real wjy, Real wjz) {
            auto const [distance, nx, ny, nz] = normalOf(b, m);
            Real const gap = distance - (ri + rj);
            Real const overlap = lanes::max(-gap, Real{});
            Real const ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
            Real const ax = ai * wix + aj * wjx;
            Real const ay = ai * wiy + aj * wjy;
            Real const az = ai * wiz + aj * wjz;
            Real const rx = dvx - (ay * nz - az * ny);
            Real const ry = dvy - (az * nx - ax * nz);
            Real const rz = dvz - (ax * ny - ay * nx);
            Real const rn = rx * nx + ry * ny + rz * nz;
            store(b.nx + m, nx);
            store(b.ny + m, ny);
            store(b.nz + m, nz);
            store(b.gap + m, gap);
            store(b.armI + m, ai);
            store(b.armJ + m, aj);
            store(b.separationRate + m, dvx * nx + dvy * ny + dvz * nz);
            store(b.vx + m, rx - rn * nx);
            store(b.vy + m, ry - rn * ny);
            store(b.vz + m, rz - rn * nz);
        };
        // The partner of the pair 8 on is fetched into the cache while a pair is gathered (its
        // velocities, then its force and torque for the sums): the partners are all over a block
        // of rows, and these loads were a fifth of the loop (perf). Dry 1.045x, wet 1.02x (paired
        // medians of 9 and 7 alternated 1,000-step runs, full-size flows, one thread); from the
        // scan, at each pair's entry, 0.89x; a bridge's partner as well, 0.98x.
        auto const prefetchPartner = [=](Index j) {
            __builtin_prefetch(v + 3 * j);
            __builtin_prefetch(spin + 3 * j);
            __builtin_prefetch(forceOnJ(j), 1);
            __builtin_prefetch(torqueOnJ(j), 1);
        };
#ifdef DEM_PAIR_SCAN_ROWS
        if (!Law::hasCohesion || constants != nullptr) {
            b.pad();  // the candidates of the lanes past the end, which the geometry reads
            gatherLanes<Law>(b, p.size(), radius, v, spin, pairStates, constants, prefetchPartner, geometry);
        } else
#endif
        {
            for (int m = 0; m < n; ++m) {
                Index const i = b.row[m], j = b.partner[m];
                if (m + 8 < n) prefetchPartner(b.partner[m + 8]);
                auto const& state = pairStates[b.slot[m]];
                gather(b, m, i, j);
                b.wix[m] = spin[3 * i];
                b.wiy[m] = spin[3 * i + 1];
                b.wiz[m] = spin[3 * i + 2];
                b.wjx[m] = spin[3 * j];
                b.wjy[m] = spin[3 * j + 1];
                b.wjz[m] = spin[3 * j + 2];
                b.sx[m] = state.tangentialSpring.x();
                b.sy[m] = state.tangentialSpring.y();
                b.sz[m] = state.tangentialSpring.z();
                if constexpr (Law::hasCohesion) b.bridged[m] = state.bridge != 0 ? 1.0 : 0.0;
            }
            b.pad();
            for (int m = 0; m < n; m += lanes::width) {
                geometry(m, load(b.radiusI + m), load(b.radiusJ + m), load(b.dvx + m), load(b.dvy + m), load(b.dvz + m),
                         load(b.wix + m), load(b.wiy + m), load(b.wiz + m), load(b.wjx + m), load(b.wjy + m), load(b.wjz + m));
            }
        }
        law.evaluate(b, dt);
        // The sums, in list order (the statistics in a local as well, kept in registers).
        PairLoopStatistics overlaps = stats;
        for (int m = 0; m < n; ++m) {
            Index const i = b.row[m], j = b.partner[m];
            auto const k = b.slot[m];
            double const nx = b.nx[m], ny = b.ny[m], nz = b.nz[m];
            double const fn = b.normalForce[m], ftx = b.fx[m], fty = b.fy[m], ftz = b.fz[m];
            double const fx = fn * nx + ftx, fy = fn * ny + fty, fz = fn * nz + ftz;
            // tau_i = -a_i n x f_t, tau_j = -a_j n x f_t
            double const cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
            double const ai = b.armI[m], aj = b.armJ[m];
            add(i, j, fx, fy, fz);
            torques[3 * i] -= ai * cx;
            torques[3 * i + 1] -= ai * cy;
            torques[3 * i + 2] -= ai * cz;
            double* const tj = torqueOnJ(j);
            tj[0] -= aj * cx;
            tj[1] -= aj * cy;
            tj[2] -= aj * cz;
            auto& state = pairStates[k];
            state.tangentialSpring = Eigen::Vector3d(b.sx[m], b.sy[m], b.sz[m]);
            state.contact = b.contact[m];
            if constexpr (Law::hasCohesion) state.bridge = b.bridged[m] != 0.0 ? 1 : 0;
            double const gap = b.gap[m];
            if (gap < 0.0) overlaps.addOverlap(-gap, std::min(b.radiusI[m], b.radiusJ[m]), i, j);
            if (forces != nullptr) {
                forces->normalForce[static_cast<std::size_t>(k)] = fn;
                forces->tangentialForce[static_cast<std::size_t>(k)] = Eigen::Vector3d(ftx, fty, ftz);
            }
        }
        stats = overlaps;
        b.size = 0;
    };

    // Wet laws: the bridged pairs apart.
    [[maybe_unused]] contact::BridgeBatch bridges;
    [[maybe_unused]] auto evaluateApart = [&] {
        if constexpr (Law::hasCohesion) {
            auto& c = bridges;
            auto const gather = gatherRadiiAndVelocity;  // locals, as in evaluate
            auto const add = addForce;
            auto* const pairStates = states;
            PairForceRecord* const forces = record;
            int const n = c.size;
#ifdef DEM_PAIR_SCAN_ROWS
            if (constants != nullptr) {
                gatherLanes<Law>(c, p.size(), radius, v, nullptr, nullptr, constants, nullptr, nullptr);
            } else
#endif
            for (int m = 0; m < n; ++m) {
                gather(c, m, c.row[m], c.partner[m]);
            }
            c.pad();
            // n, g and dg/dt as for a contact.
            for (int m = 0; m < n; m += lanes::width) {
                auto const [distance, nx, ny, nz] = normalOf(c, m);
                store(c.nx + m, nx);
                store(c.ny + m, ny);
                store(c.nz + m, nz);
                store(c.gap + m, distance - (load(c.radiusI + m) + load(c.radiusJ + m)));
                store(c.separationRate + m, load(c.dvx + m) * nx + load(c.dvy + m) * ny + load(c.dvz + m) * nz);
            }
            law.evaluateApart(c);
            for (int m = 0; m < n; ++m) {
                Index const i = c.row[m], j = c.partner[m];
                auto const k = c.slot[m];
                double const fn = c.normalForce[m];
                add(i, j, fn * c.nx[m], fn * c.ny[m], fn * c.nz[m]);
                // Apart: no spring (docs/physics.md 3), and the bridge holds or broke.
                auto& state = pairStates[k];
                state.tangentialSpring.setZero();
                state.contact = 0;
                state.bridge = c.bridged[m] != 0.0 ? 1 : 0;
                if (forces != nullptr) forces->normalForce[static_cast<std::size_t>(k)] = fn;
            }
            c.size = 0;
        }
    };

    [[maybe_unused]] double const reach = law.reach();
    // A copy the batches' stores cannot alias: through the reference, the compiler reloaded the
    // periods and flags at every listed pair.
    NearestImage const periods = image;
    // The batches' sizes, kept in registers during the scan (through memory, each pair's write
    // would wait for the last pair's size to come back from its store).
    int contacts = 0;
    [[maybe_unused]] int apart = 0;
    // Rows below scanRow are scanned in full; the batches' pending pairs hold rows from their
    // first on (and partners beyond): the grains below all of these are final.
    auto const afterBatch = [&](Index scanRow, int contactsLeft, [[maybe_unused]] int apartLeft) {
        if constexpr (std::remove_reference_t<Trailing>::active) {
            Index limit = scanRow;
            if (contactsLeft > 0) limit = std::min<Index>(limit, b.row[0]);
            if constexpr (Law::hasCohesion) {
                if (apartLeft > 0) limit = std::min<Index>(limit, bridges.row[0]);
            }
            trail.upTo(limit);
        }
    };
#ifdef DEM_PAIR_SCAN_AVX512
    scanLanes<Law>(list, x, radius, p.size(), periods, reach, rowBegin, rowEnd, b, bridges, contacts, apart, evaluate, evaluateApart,
                   afterBatch);
#elif defined(DEM_PAIR_SCAN_AVX2)
    scanFour<Law>(list, x, radius, periods, reach, rowBegin, rowEnd, b, bridges, contacts, apart, evaluate, evaluateApart, afterBatch);
#else
    for (Index i = rowBegin; i < rowEnd; ++i) {
        auto const begin = offsets[i], end = offsets[i + 1];
        double const xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2];
        double const ri = radius[i];
        for (auto k = begin; k < end; ++k) {
            // Every listed pair is written at a batch's end; only an interacting one advances
            // it. Which pairs interact is as good as random, so a branch on it would be
            // mispredicted about once per contact.
            Index const j = partners[k];
            Separation const d = separation(x, j, xi, yi, zi, periods);
            double const touching = ri + radius[j];
            double const range = interactionRange<Law>(states[k], touching, reach);
            bool const interacts = d.squared <= range * range;
            bool inContact = true;
            if constexpr (Law::hasCohesion) inContact = d.squared <= touching * touching;
            // The pair is written at the end of both batches (wet laws): stores are cheaper than
            // picking one batch, by a branch (mispredicted) or through a pointer (which makes each
            // pair's stores wait for the last pair's choice).
            auto write = [&](contact::PairCandidates& t, int m) {
                t.slot[m] = static_cast<std::int32_t>(k);
                t.row[m] = static_cast<std::int32_t>(i);
                t.partner[m] = static_cast<std::int32_t>(j);
                t.dx[m] = d.x;
                t.dy[m] = d.y;
                t.dz[m] = d.z;
                t.distance2[m] = d.squared;
            };
            write(b, contacts);
            contacts += static_cast<int>(interacts & inContact);
            if constexpr (Law::hasCohesion) {
                write(bridges, apart);
                apart += static_cast<int>(interacts & !inContact);
            }
            // No longer interacting, with a spring or bridge left: released (rare, so predicted).
            // One test of one number: tested apart, whether a pair was active (a third of the
            // listed pairs, at random) was a branch mispredicted about once per contact.
            unsigned const held = static_cast<unsigned>(states[k].bridge | states[k].contact);
            if ((held & static_cast<unsigned>(!interacts)) != 0) [[unlikely]] Law::release(states[k]);
            if (contacts == capacity) {
                b.size = contacts;
                evaluate();
                contacts = 0;
                afterBatch(i, contacts, apart);
            }
            if constexpr (Law::hasCohesion) {
                if (apart == capacity) {
                    bridges.size = apart;
                    evaluateApart();
                    apart = 0;
                    afterBatch(i, contacts, apart);
                }
            }
        }
    }
#endif
    b.size = contacts;
    if (b.size > 0) evaluate();
    if constexpr (Law::hasCohesion) {
        bridges.size = apart;
        if (bridges.size > 0) evaluateApart();
    }
    trail.upTo(rowEnd);
    return stats;
}

/// One pair at a time: a bridged pair that is apart does the bridge's work only (the law's
/// branch). No longer the step's loop for any build (PairLoopOracleTest runs it against the
/// oracle beside the batched one): on the full-size wet flow the batched loop is faster with any
/// lanes, 1.195x with 2 (SSE2), 1.40x with 4 (AVX2; paired medians of 5 alternated 1,000-step
/// runs, one thread, 2026-12-15), where it once took 1 / 0.96 of this one's time with 2 lanes.
template <class Law>
PairLoopStatistics pairRowsOnePass(Law const& law, Rows const& r, typename Law::PairConstants const* constants) {
    auto& [list, p, image, velocity, angularVelocity, dt, record, rowBegin, rowEnd, directEnd, spillForce, spillTorque, _] = r;
    PairLoopStatistics stats;
    auto const* const offsets = list.offsets().data();
    auto const* const partners = list.neighbours().data();
    auto* const states = list.states().data();
    double const* const x = p.position.data();
    double const* const radius = p.radius.data();
    double* const force = p.force.data();
    double* const torque = p.torque.data();
    double const reach = law.reach();
    for (Index i = rowBegin; i < rowEnd; ++i) {
        auto const begin = offsets[i], end = offsets[i + 1];
        if (begin == end) continue;
        double const xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2];
        double const ri = radius[i];
        Eigen::Vector3d forceI = Eigen::Vector3d::Zero();
        Eigen::Vector3d torqueI = Eigen::Vector3d::Zero();
        for (auto k = begin; k < end; ++k) {
            Index const j = partners[k];
            auto& state = states[k];
            double const rj = radius[j];
            Separation const d = separation(x, j, xi, yi, zi, image);
            double const touching = ri + rj;
            if (!interacting<Law>(state, d.squared, touching, reach)) continue;
            double const distance = std::sqrt(d.squared);
            double const inverse = 1.0 / distance;
            contact::PairGeometry const geometry{Eigen::Vector3d(d.x, d.y, d.z) * inverse, distance - touching, ri, rj};
            auto const kinematics = contact::pairKinematics(geometry, velocity.col(i), velocity.col(j),
                                                            angularVelocity.col(i), angularVelocity.col(j));
            contact::PairForce const f = [&] {
                if constexpr (Law::hasCohesion) {
                    if (constants != nullptr) return law(geometry, kinematics, state, dt, constants[k]);
                }
                return law(geometry, kinematics, state, dt);
            }();
            Eigen::Vector3d const fij = f.normal * geometry.normal + f.tangential;
            Eigen::Vector3d const turn = geometry.normal.cross(f.tangential);  // tau_i = -a_i n x f_t
            forceI += fij;
            torqueI -= geometry.armI() * turn;
            double const armJ = geometry.armJ();
            double* const fj = j < directEnd ? force + 3 * j : spillForce + 3 * (j - directEnd);
            double* const tj = j < directEnd ? torque + 3 * j : spillTorque + 3 * (j - directEnd);
            fj[0] -= fij.x();
            fj[1] -= fij.y();
            fj[2] -= fij.z();
            tj[0] -= armJ * turn.x();
            tj[1] -= armJ * turn.y();
            tj[2] -= armJ * turn.z();
            if (geometry.gap < 0.0) stats.addOverlap(-geometry.gap, std::min(ri, rj), i, j);
            if (record != nullptr) {
                record->normalForce[static_cast<std::size_t>(k)] = f.normal;
                record->tangentialForce[static_cast<std::size_t>(k)] = f.tangential;
            }
        }
        force[3 * i] += forceI.x();
        force[3 * i + 1] += forceI.y();
        force[3 * i + 2] += forceI.z();
        torque[3 * i] += torqueI.x();
        torque[3 * i + 1] += torqueI.y();
        torque[3 * i + 2] += torqueI.z();
    }
    return stats;
}


}  // namespace detail

/// Add the pair forces and torques of `law` to p.force and p.torque, using the velocities
/// `velocity` and `angularVelocity` in the dashpots (the predicted or the lagged ones), and update
/// every pair's state. With a record, also keep every listed pair's force. `constants`, where
/// given, holds law.pairConstants(R_i, R_j) of every listed pair (fillPairConstants, after each
/// build): the same forces, without the square roots and divisions of the bridge's constants.
///
/// Threads (OpenMP): the rows are cut into one contiguous block per thread with about equal
/// numbers of pairs (VerletList::partition, fixed at each rebuild). A thread writes the forces on
/// its own rows' grains directly and those on later grains into its own spill arrays; after the
/// loop each thread adds the earlier threads' spills onto its own grains, in thread order. The
/// result depends only on the thread count, never on timing; on one thread there is no spill and
/// the sums are those of a single pass.
///
/// `trailing` (active: a pass over the grains, TimeLoop's integration) gets each grain once its
/// forces are final and nothing in the loop reads it again, as trailing(slot, begin, end) for
/// runs of grains in order: a grain is final once the scan has passed its row and no pair
/// waiting in a batch holds it, so the pass finds it still in the cache. With threads, block t
/// hands on its grains beyond every earlier block's partners (its spill) during its loop (slot
/// t), and the rest once the loop is done, with their spills, cut evenly over the threads (slot:
/// the thread's number).
template <class Law, class Trailing = NoTrailing>
PairLoopStatistics computePairForces(Law const& law, VerletList& list, ParticleArrays& p, Box const& box,
                                     Eigen::Matrix3Xd const& velocity, Eigen::Matrix3Xd const& angularVelocity,
                                     double dt, PairForceRecord* record = nullptr,
                                     typename Law::PairConstants const* constants = nullptr, Trailing&& trailing = {}) {
    if (record != nullptr) {
        record->normalForce.assign(list.pairCount(), 0.0);
        record->tangentialForce.assign(list.pairCount(), Eigen::Vector3d::Zero());
    }
    detail::NearestImage const image = box.displacement();
    Index const n = p.size();
    int const threads = list.threadCount();
    if (threads <= 1 || static_cast<Index>(list.offsets().size()) != n + 1) {
        detail::Rows const rows{list, p, image, velocity, angularVelocity, dt, record, 0, n, n, nullptr, nullptr};
        return detail::pairRowsBatched(law, rows, constants, trailing);
    }
    auto& blocks = list.partition();
    // Block t's first grain that no earlier block reads or spills onto.
    auto const trailBegin = [&](int t) {
        auto const& b = blocks[static_cast<std::size_t>(t)];
        Index first = b.rowBegin;
        for (int u = 0; u < t; ++u) {
            auto const& earlier = blocks[static_cast<std::size_t>(u)];
            first = std::max(first, earlier.rowEnd + static_cast<Index>(earlier.spillForce.size() / 3));
        }
        return std::min(first, b.rowEnd);
    };
    auto const evaluate = [&](int t) {
        auto& b = blocks[static_cast<std::size_t>(t)];
        std::fill(b.spillForce.begin(), b.spillForce.end(), 0.0);
        std::fill(b.spillTorque.begin(), b.spillTorque.end(), 0.0);
        detail::Rows const rows{list,     p,          image,    velocity,           angularVelocity,     dt,
                                record,   b.rowBegin, b.rowEnd, b.rowEnd,           b.spillForce.data(), b.spillTorque.data(),
                                {trailBegin(t), t}};
        b.statistics = detail::pairRowsBatched(law, rows, constants, trailing);
    };
    // The spills of the earlier blocks that fall on block `owner`'s grains [from, to), in block
    // order: each grain gets its own rows' forces first, then the earlier blocks' in order,
    // whoever adds them.
    auto const addSpills = [&](int owner, Index from, Index to) {
        double* const force = p.force.data();
        double* const torque = p.torque.data();
        for (int t = 0; t < owner; ++t) {
            auto const& b = blocks[static_cast<std::size_t>(t)];
            auto const spillEnd = b.rowEnd + static_cast<Index>(b.spillForce.size() / 3);
            Index const lo = std::max(from, b.rowEnd), hi = std::min(to, spillEnd);
            for (auto k = static_cast<std::size_t>(3 * (lo - b.rowEnd)); k < static_cast<std::size_t>(3 * (hi - b.rowEnd)); ++k) {
                force[3 * static_cast<std::size_t>(b.rowEnd) + k] += b.spillForce[k];
                torque[3 * static_cast<std::size_t>(b.rowEnd) + k] += b.spillTorque[k];
            }
        }
    };
    // After the loop: the grains that earlier blocks read or spilled onto, [rowBegin, trailBegin)
    // of each block (every spill falls there), cut evenly over the team: their spills, then the
    // trailing pass (as `member`, which no other thread is then). One thread alone had them all
    // to do while the others waited: a fifth of a block on the full-size flow.
    auto const finishHeld = [&](int member, int team) {
        Index total = 0;
        for (int t = 0; t < threads; ++t) total += trailBegin(t) - blocks[static_cast<std::size_t>(t)].rowBegin;
        Index const from = total * member / team, to = total * (member + 1) / team;
        Index seen = 0;
        for (int t = 0; t < threads && seen < to; ++t) {
            Index const begin = blocks[static_cast<std::size_t>(t)].rowBegin, held = trailBegin(t) - begin;
            Index const a = begin + std::max(from, seen) - seen, b = begin + std::min(to, seen + held) - seen;
            if (a < b) {
                addSpills(t, a, b);
                if constexpr (std::remove_reference_t<Trailing>::active) trailing(member, a, b);
            }
            seen += held;
        }
    };
#ifdef _OPENMP
    // One block per thread; a team smaller than asked takes the blocks in turn.
#pragma omp parallel num_threads(threads)
    {
        int const team = omp_get_num_threads();
        for (int t = omp_get_thread_num(); t < threads; t += team) evaluate(t);
#pragma omp barrier
        finishHeld(omp_get_thread_num(), team);
    }
#else
    for (int t = 0; t < threads; ++t) evaluate(t);
    finishHeld(0, 1);
#endif
    PairLoopStatistics stats;
    for (int t = 0; t < threads; ++t) stats.merge(blocks[static_cast<std::size_t>(t)].statistics);
    return stats;
}

/// law.pairConstants(R_i, R_j) of the listed pairs of rows [rowBegin, rowEnd) into `constants`
/// (sized to the list's pairs), for computePairForces until the next build.
template <class Law>
void fillPairConstants(Law const& law, VerletList const& list, ParticleArrays const& p,
                       std::vector<typename Law::PairConstants>& constants, Index rowBegin, Index rowEnd) {
    auto const& offsets = list.offsets();
    auto const& partners = list.neighbours();
    for (Index i = rowBegin; i < rowEnd; ++i) {
        for (auto k = offsets[static_cast<std::size_t>(i)]; k < offsets[static_cast<std::size_t>(i) + 1]; ++k) {
            constants[static_cast<std::size_t>(k)] = law.pairConstants(p.radius[i], p.radius[partners[static_cast<std::size_t>(k)]]);
        }
    }
}

}  // namespace dem::neighbour

namespace dem::neighbour {

/// The interacting pairs (in contact or bridged) of the list, with their forces from a record,
/// as contacts.vtp holds them.
inline ContactArrays activePairs(VerletList const& list, ParticleArrays const& p, PairForceRecord const* record) {
    ContactArrays out;
    auto const& offsets = list.offsets();
    auto const& partners = list.neighbours();
    auto const& states = list.states();
    Index count = 0;
    for (auto const& s : states) count += s.active() ? 1 : 0;
    out.resize(count);
    Index c = 0;
    for (Index i = 0; i + 1 < static_cast<Index>(offsets.size()); ++i) {
        for (auto k = offsets[static_cast<std::size_t>(i)]; k < offsets[static_cast<std::size_t>(i) + 1]; ++k) {
            auto const& s = states[static_cast<std::size_t>(k)];
            if (!s.active()) continue;
            auto const j = partners[static_cast<std::size_t>(k)];
            out.ids[static_cast<std::size_t>(c)] = {p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]};
            out.tangentialSpring.col(c) = s.tangentialSpring;
            out.bridge[static_cast<std::size_t>(c)] = s.bridge;
            if (record != nullptr) {
                out.normalForce[c] = record->normalForce[static_cast<std::size_t>(k)];
                out.tangentialForce.col(c) = record->tangentialForce[static_cast<std::size_t>(k)];
            }
            ++c;
        }
    }
    return out;
}

}  // namespace dem::neighbour
