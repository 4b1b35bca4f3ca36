#pragma once
/// \file PairScanAvx512.hpp
/// The pair loop's scan of the Verlet list with AVX-512 (DEM_PAIR_SCAN_AVX512), and the permutes
/// that pick 8 lanes' row grains from plain loads (also used by PairGathers.hpp).

#include "dem/core/Box.hpp"
#include "dem/simd/GatherOps.hpp"
#include "dem/simd/PairScan.hpp"

#ifdef DEM_PAIR_SCAN_AVX512
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

namespace dem::simd {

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

/// The pair loop's scan with AVX-512, 8 listed pairs at a time across rows (VerletList::rows):
/// the same tests as the scalar scan on the same numbers (the law's interactionRange), each
/// batch's interacting pairs compressed into its end by a mask. The partners' positions and radii
/// come from plain loads (GatherOps::triples and singles, no gather); the row grains' are picked by
/// permutes from plain loads where they lie close together, and the pairs' flags
/// from their states' four 32-byte records in a row. A batch is evaluated once it has no room for
/// 8 more pairs, so the batches are cut at other places than by the scalar scan, which changes
/// only the order in which a grain's sums take its contacts' and its bridges' forces. Pairs in
/// contact go to `b`; with a law that acts apart (Law::actsApart), the held pairs apart go to
/// `bridges`. After each batch's evaluation, afterBatch(row, contacts, apart) gets the first row
/// not yet scanned in full and the two batches' sizes.
template <class Law, class State, class Batch, class Bridges, class Evaluate, class EvaluateApart, class AfterBatch>
void scanLanes(Law const& law, ListedPairs<State> const& listed, double const* x, double const* radius, Index grains,
               Box::Displacement const& periods, Batch& b, Bridges& bridges, int& contacts, int& apart, Evaluate&& evaluate,
               EvaluateApart&& evaluateApart, AfterBatch&& afterBatch) {
    using Words = StateWords<State>;
    constexpr long long bridgeBits = Words::bridgeBits, contactBits = Words::contactBits;
    constexpr int flagWord = Words::flagWord, wordsPerState = Words::perState;
    auto const [states, partners, rowOf, kBegin, kEnd] = listed;
    // Not periodic: a half period of infinity (Box::displacement), which no separation exceeds.
    __m512d const halfX = _mm512_set1_pd(periods.hx), halfY = _mm512_set1_pd(periods.hy);
    __m512d const minusHalfX = _mm512_set1_pd(-periods.hx), minusHalfY = _mm512_set1_pd(-periods.hy);
    __m512d const periodX = _mm512_set1_pd(periods.lx), periodY = _mm512_set1_pd(periods.ly);
    __m512d const zero = _mm512_setzero_pd();
    __m256i const iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    auto const put = [](auto& t, int at, __mmask8 m, __m256i slot, __m256i i, __m256i j, __m512d dx,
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
        // The row grains' positions and radii. The 8 pairs' rows are a few grains in a row (3.95
        // pairs per row): within 8 of the first, they are picked from 3 and 1 plain loads by
        // permutes; otherwise loaded one by one (GatherOps).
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
            __m512d xyz[3];
            GatherOps::triples(zero, valid, i, x, xyz);
            xi = xyz[0];
            yi = xyz[1];
            zi = xyz[2];
            ri = GatherOps::singles(zero, valid, i, radius);
        }
        // r_ij = r_i - r_j, nearest image (Box::Displacement::apply: at most one period off).
        auto const nearest = [](__m512d d, __m512d half, __m512d minusHalf, __m512d period) {
            __mmask8 const over = _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ), under = _mm512_cmp_pd_mask(d, minusHalf, _CMP_LT_OQ);
            return _mm512_mask_add_pd(_mm512_mask_sub_pd(d, over, d, period), under, d, period);
        };
        __m512d xyzJ[3];
        GatherOps::triples(zero, valid, j, x, xyzJ);
        __m512d const dx = nearest(_mm512_sub_pd(xi, xyzJ[0]), halfX, minusHalfX, periodX);
        __m512d const dy = nearest(_mm512_sub_pd(yi, xyzJ[1]), halfY, minusHalfY, periodY);
        __m512d const dz = _mm512_sub_pd(zi, xyzJ[2]);
        // |r_ij|^2 as the scalar scan's dx * dx + dy * dy + dz * dz.
        __m512d const d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)));
        __m512d const touching = _mm512_add_pd(ri, GatherOps::singles(zero, valid, j, radius));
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
        // How far each pair reaches: touching, or the law's range for a held (bridged) pair.
        __m512d const range = law.interactionRange(touching, _mm512_test_epi64_mask(flags, _mm512_set1_epi64(bridgeBits)));
        __mmask8 const interacts = valid & _mm512_cmp_pd_mask(d2, _mm512_mul_pd(range, range), _CMP_LE_OQ);
        __mmask8 inContact = interacts;
        if constexpr (Law::actsApart) inContact = interacts & _mm512_cmp_pd_mask(d2, _mm512_mul_pd(touching, touching), _CMP_LE_OQ);
        // No longer interacting, with a spring or bridge left: released (rare).
        unsigned released = _mm512_mask_test_epi64_mask(valid & static_cast<__mmask8>(~interacts), flags,
                                                        _mm512_set1_epi64(bridgeBits | contactBits));
        releaseLanes<Law>(states, k0, released);
        // The chosen lanes at a batch's end; the batch evaluated once it has no room for 8 more.
        auto const append = [&](auto& t, int& size, __mmask8 m, auto&& evaluateBatch) {
            put(t, size, m, slot, i, j, dx, dy, dz, d2);
            advanceBatch<8>(t, size, __builtin_popcount(m), evaluateBatch, [&] { afterBatch(r0, contacts, apart); });
        };
        append(b, contacts, inContact, evaluate);
        if constexpr (Law::actsApart) append(bridges, apart, static_cast<__mmask8>(interacts & ~inContact), evaluateApart);
    }
}

}  // namespace dem::simd

#endif
