#pragma once
/// \file PairScanAvx2.hpp
/// The pair loop's scan of the Verlet list with AVX2 and FMA (DEM_PAIR_SCAN_AVX2).

#include "dem/core/Box.hpp"
#include "dem/simd/GatherOps.hpp"
#include "dem/simd/PairScan.hpp"

#ifdef DEM_PAIR_SCAN_AVX2
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

namespace dem::simd {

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

/// The pair loop's scan with AVX2 (and FMA), 4 listed pairs at a time across rows
/// (VerletList::rows): scanLanes' tests on the same numbers, both grains' positions and radii
/// from plain loads (GatherOps::triples and singles, no gather), the pairs' flags from 4 plain
/// loads (gathered in a block's last group), and each batch's pairs compressed into its end by
/// table-driven permutes. A batch is evaluated once it has no room for 4 more pairs. afterBatch(row, contacts, apart) as in scanLanes.
template <class Law, class State, class Batch, class Bridges, class Evaluate, class EvaluateApart, class AfterBatch>
void scanFour(Law const& law, ListedPairs<State> const& listed, double const* x, double const* radius,
              Box::Displacement const& periods, Batch& b, Bridges& bridges, int& contacts, int& apart, Evaluate&& evaluate,
              EvaluateApart&& evaluateApart, AfterBatch&& afterBatch) {
    using Words = StateWords<State>;
    constexpr long long bridgeBits = Words::bridgeBits, contactBits = Words::contactBits;
    constexpr int flagWord = Words::flagWord, wordsPerState = Words::perState;
    auto const [states, partners, rowOf, kBegin, kEnd] = listed;
    auto const* const words = reinterpret_cast<long long const*>(states);
    // Not periodic: a half period of infinity (Box::displacement), which no separation exceeds.
    __m256d const halfX = _mm256_set1_pd(periods.hx), halfY = _mm256_set1_pd(periods.hy);
    __m256d const minusHalfX = _mm256_set1_pd(-periods.hx), minusHalfY = _mm256_set1_pd(-periods.hy);
    __m256d const periodX = _mm256_set1_pd(periods.lx), periodY = _mm256_set1_pd(periods.ly);
    __m128i const iota = _mm_setr_epi32(0, 1, 2, 3);
    __m256i const noFlags = _mm256_setzero_si256();
    __m256d const zero = GatherOps::broadcast(0.0);
    auto const put = [](auto& t, int at, int m, __m128i slot, __m128i i, __m128i j, __m256d dx, __m256d dy,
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
    // d - L where d > L/2, d + L where d < -L/2 (Box::Displacement::apply).
    auto const nearest = [](__m256d d, __m256d half, __m256d minusHalf, __m256d period) {
        __m256d const over = _mm256_cmp_pd(d, half, _CMP_GT_OQ), under = _mm256_cmp_pd(d, minusHalf, _CMP_LT_OQ);
        return _mm256_blendv_pd(_mm256_blendv_pd(d, _mm256_sub_pd(d, period), over), _mm256_add_pd(d, period), under);
    };
    for (std::int32_t k0 = kBegin; k0 < kEnd; k0 += 4) {
        int const left = kEnd - k0;
        int const valid = left >= 4 ? 0xf : (1 << left) - 1;
        auto const validLanes = GatherOps::first(left);
        __m128i const slot = _mm_add_epi32(_mm_set1_epi32(k0), iota);
        // Lanes past the end: grain 0 (valid addresses for the loads), masked out below.
        __m128i const j = GatherOps::indices(partners + k0, validLanes);
        __m128i const i = GatherOps::indices(rowOf + k0, validLanes);
        // Both grains' positions and radii from plain loads (GatherOps: faster than gathers).
        __m256d ri[3], rj[3];
        GatherOps::triples(zero, validLanes, i, x, ri);
        GatherOps::triples(zero, validLanes, j, x, rj);
        __m256d const dx = nearest(_mm256_sub_pd(ri[0], rj[0]), halfX, minusHalfX, periodX);
        __m256d const dy = nearest(_mm256_sub_pd(ri[1], rj[1]), halfY, minusHalfY, periodY);
        __m256d const dz = _mm256_sub_pd(ri[2], rj[2]);
        // |r_ij|^2 as the scalar scan's dx * dx + dy * dy + dz * dz.
        __m256d const d2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy)));
        __m256d const touching =
            _mm256_add_pd(GatherOps::singles(zero, validLanes, i, radius), GatherOps::singles(zero, validLanes, j, radius));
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
        // How far each pair reaches: touching, or the law's range for a held (bridged) pair.
        __m256d const bridged = _mm256_castsi256_pd(_mm256_xor_si256(
            _mm256_cmpeq_epi64(_mm256_and_si256(flags, _mm256_set1_epi64x(bridgeBits)), noFlags), _mm256_set1_epi64x(-1)));
        __m256d const range = law.interactionRange(touching, bridged);
        int const interacts = valid & _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(range, range), _CMP_LE_OQ));
        int inContact = interacts;
        if constexpr (Law::actsApart) inContact = interacts & _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(touching, touching), _CMP_LE_OQ));
        // No longer interacting, with a spring or bridge left: released (rare).
        unsigned released = static_cast<unsigned>(valid & ~interacts & any(bridgeBits | contactBits));
        releaseLanes<Law>(states, k0, released);
        std::int32_t const r0 = rowOf[k0];
        // The chosen lanes at a batch's end; the batch evaluated once it has no room for 4 more.
        auto const append = [&](auto& t, int& size, int m, auto&& evaluateBatch) {
            put(t, size, m, slot, i, j, dx, dy, dz, d2);
            advanceBatch<4>(t, size, __builtin_popcount(static_cast<unsigned>(m)), evaluateBatch, [&] { afterBatch(r0, contacts, apart); });
        };
        append(b, contacts, inContact, evaluate);
        if constexpr (Law::actsApart) append(bridges, apart, interacts & ~inContact, evaluateApart);
    }
}

}  // namespace dem::simd

#endif
