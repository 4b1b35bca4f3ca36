#pragma once
/// \file GatherOps.hpp
/// The vector operations of the pair loop's gathers (PairGathers.hpp) and of the AVX2 scan on one
/// group of pairs: 8 lanes with AVX-512, 4 with AVX2 (whose masks are lanes of all-ones rather
/// than bits). Defined in builds with a vector scan (DEM_PAIR_SCAN_ROWS).

#include "dem/simd/InstructionSet.hpp"

#ifdef DEM_PAIR_SCAN_ROWS
#include <immintrin.h>

#include <cstdint>

namespace dem::simd {

#ifdef DEM_PAIR_SCAN_AVX512
struct GatherOps {
    static constexpr int width = 8;
    /// Every lane: the zero-masked forms of the shuffles below with it are the plain instructions,
    /// without the plain intrinsics' undefined source, which GCC 12 reports as uninitialized.
    static constexpr __mmask8 all = 0xff;
    using D = __m512d;  ///< a double per lane
    using I = __m256i;  ///< a 32-bit index per lane
    using M = __mmask8;
    static M first(int count) { return static_cast<M>(count >= 8 ? 0xff : (1u << count) - 1u); }
    static I indices(std::int32_t const* p, M m) { return _mm256_maskz_loadu_epi32(m, p); }
    static I plus(I a, I b) { return _mm256_add_epi32(a, b); }
    static I times(I a, std::int32_t c) { return _mm256_mullo_epi32(a, _mm256_set1_epi32(c)); }
    static D broadcast(double v) { return _mm512_set1_pd(v); }
    static D gather(D fallback, M m, I at, double const* base) { return _mm512_mask_i32gather_pd(fallback, m, at, base, 8); }
    static D minus(D a, D b) { return _mm512_sub_pd(a, b); }
    static void store(double* p, D a) { _mm512_storeu_pd(p, a); }
    /// a[at_l], `fallback` past m (the lanes' indices there must be valid: the masked index loads
    /// give 0): 8 scalar loads and 7 shuffles instead of a gather.
    static D singles(D fallback, M m, I at, double const* a) {
        alignas(32) std::int32_t g[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(g), at);
        auto const two = [a](std::int32_t l0, std::int32_t l1) { return _mm_loadh_pd(_mm_load_sd(a + l0), a + l1); };
        __m256d const lo = _mm256_insertf128_pd(_mm256_castpd128_pd256(two(g[0], g[1])), two(g[2], g[3]), 1);
        __m256d const hi = _mm256_insertf128_pd(_mm256_castpd128_pd256(two(g[4], g[5])), two(g[6], g[7]), 1);
        return _mm512_mask_mov_pd(fallback, m, _mm512_maskz_insertf64x4(all, _mm512_castpd256_pd512(lo), hi, 1));
    }
    /// The 3-vectors a[3 at_l + d] (d = 0, 1, 2) of the lanes' grains, x, y and z across the lanes,
    /// `fallback` past m (indices valid there, as for singles). Not gathers: 8 loads of a grain's 3
    /// doubles each (the fourth masked off, not read) and 10 shuffles, which take less time than
    /// the gathers (docs/performance.md, "Gathers and loads").
    static void triples(D fallback, M m, I at, double const* a, D out[3]) { records<3>(fallback, m, at, a, out); }
    /// a[4 at_l + d] for d = 0 .. 3 (a 32-byte record's words), `fallback` past m: 8 loads, 12 shuffles.
    static void quads(D fallback, M m, I at, double const* a, D out[4]) { records<4>(fallback, m, at, a, out); }
    /// 1.0 where the 64-bit word of `words` (lane by lane) has any of `bits`, else 0.0.
    static D flagged(D words, long long bits) { return where(words, bits, _mm512_set1_pd(1.0)); }
    /// `value` where the 64-bit word of `words` (lane by lane) has any of `bits`, else +0.0.
    static D where(D words, long long bits, D value) {
        return _mm512_maskz_mov_pd(_mm512_test_epi64_mask(_mm512_castpd_si512(words), _mm512_set1_epi64(bits)), value);
    }

private:
    /// The records of `columns` doubles (3 or 4) at a + columns at_l into columns out[0 ..
    /// columns - 1], `fallback` past m: a 32-byte load per lane (the fourth double masked off for
    /// 3, not read) and an 8 x 4 transpose.
    template <int columns>
    static void records(D fallback, M m, I at, double const* a, D* out) {
        static_assert(columns == 3 || columns == 4);
        alignas(32) std::int32_t g[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(g), at);
        auto const record = [a](std::int32_t l) {
            double const* const p = a + columns * static_cast<std::ptrdiff_t>(l);
            if constexpr (columns == 3) return _mm256_maskload_pd(p, _mm256_setr_epi64x(-1, -1, -1, 0));
            else return _mm256_loadu_pd(p);
        };
        // Records l and l + 4 side by side: q_l = (l's 4 | l + 4's 4).
        auto const pair = [&](int l) { return _mm512_maskz_insertf64x4(all, _mm512_castpd256_pd512(record(g[l])), record(g[l + 4]), 1); };
        D const q0 = pair(0), q1 = pair(1), q2 = pair(2), q3 = pair(3);
        // Within each 128-bit lane: lo = (q_a[0], q_b[0]) and (q_a[2], q_b[2]); hi the odd words.
        D const lo01 = _mm512_maskz_unpacklo_pd(all, q0, q1), hi01 = _mm512_maskz_unpackhi_pd(all, q0, q1);
        D const lo23 = _mm512_maskz_unpacklo_pd(all, q2, q3), hi23 = _mm512_maskz_unpackhi_pd(all, q2, q3);
        __m512i const even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
        out[0] = _mm512_permutex2var_pd(lo01, even, lo23);
        out[1] = _mm512_permutex2var_pd(hi01, even, hi23);
        out[2] = _mm512_permutex2var_pd(lo01, odd, lo23);
        if constexpr (columns > 3) out[3] = _mm512_permutex2var_pd(hi01, odd, hi23);
        if (m != all) {
            for (int d = 0; d < columns; ++d) out[d] = _mm512_mask_mov_pd(fallback, m, out[d]);
        }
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
        bool all;        ///< every lane valid
    };
    static M first(int count) {
        __m128i const w = _mm_cmpgt_epi32(_mm_set1_epi32(count), _mm_setr_epi32(0, 1, 2, 3));
        return {w, _mm256_castsi256_pd(_mm256_cvtepi32_epi64(w)), count >= 4};
    }
    static I indices(std::int32_t const* p, M m) { return _mm_maskload_epi32(p, m.words); }
    static I plus(I a, I b) { return _mm_add_epi32(a, b); }
    static I times(I a, std::int32_t c) { return _mm_mullo_epi32(a, _mm_set1_epi32(c)); }
    static D broadcast(double v) { return _mm256_set1_pd(v); }
    static D gather(D fallback, M m, I at, double const* base) { return _mm256_mask_i32gather_pd(fallback, base, at, m.doubles, 8); }
    static D minus(D a, D b) { return _mm256_sub_pd(a, b); }
    static void store(double* p, D a) { _mm256_storeu_pd(p, a); }
    /// a[at_l], `fallback` past m (the lanes' indices there valid, as for triples): 4 scalar loads
    /// and 3 shuffles instead of a gather.
    static D singles(D fallback, M m, I at, double const* a) {
        __m128d const lo = _mm_loadh_pd(_mm_load_sd(a + _mm_cvtsi128_si32(at)), a + _mm_extract_epi32(at, 1));
        __m128d const hi = _mm_loadh_pd(_mm_load_sd(a + _mm_extract_epi32(at, 2)), a + _mm_extract_epi32(at, 3));
        D const all = _mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1);
        return m.all ? all : _mm256_blendv_pd(fallback, all, m.doubles);
    }
    /// The 3-vectors a[3 at_l + d] (d = 0, 1, 2) of the lanes' grains, x, y and z across the lanes,
    /// `fallback` past m (the lanes' indices there must be valid: the masked index loads give 0).
    /// Not gathers: 4 loads of a grain's 3 doubles each (the fourth masked off, not read) and 7
    /// shuffles, which take less time (docs/performance.md, "Gathers and loads").
    static void triples(D fallback, M m, I at, double const* a, D out[3]) { records<3>(fallback, m, at, a, out); }
    /// a[4 at_l + d] for d = 0 .. 3 (a 32-byte record's words), `fallback` past m: 4 loads, 8 shuffles.
    static void quads(D fallback, M m, I at, double const* a, D out[4]) { records<4>(fallback, m, at, a, out); }
    /// 1.0 where the 64-bit word of `words` (lane by lane) has any of `bits`, else 0.0.
    static D flagged(D words, long long bits) { return where(words, bits, _mm256_set1_pd(1.0)); }
    /// `value` where the 64-bit word of `words` (lane by lane) has any of `bits`, else +0.0.
    static D where(D words, long long bits, D value) {
        __m256i const none = _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_castpd_si256(words), _mm256_set1_epi64x(bits)), _mm256_setzero_si256());
        return _mm256_andnot_pd(_mm256_castsi256_pd(none), value);
    }

private:
    /// The records of `columns` doubles (3 or 4) at a + columns at_l into columns out[0 ..
    /// columns - 1], `fallback` past m: a 32-byte load per lane (the fourth double masked off for
    /// 3, not read) and a 4 x 4 transpose.
    template <int columns>
    static void records(D fallback, M m, I at, double const* a, D* out) {
        static_assert(columns == 3 || columns == 4);
        auto const record = [a](int l) {
            double const* const p = a + columns * static_cast<std::ptrdiff_t>(l);
            if constexpr (columns == 3) return _mm256_maskload_pd(p, _mm256_setr_epi64x(-1, -1, -1, 0));
            else return _mm256_loadu_pd(p);
        };
        D const p0 = record(_mm_cvtsi128_si32(at)), p1 = record(_mm_extract_epi32(at, 1));
        D const p2 = record(_mm_extract_epi32(at, 2)), p3 = record(_mm_extract_epi32(at, 3));
        D const lo01 = _mm256_unpacklo_pd(p0, p1), hi01 = _mm256_unpackhi_pd(p0, p1);  // p0[0] p1[0] p0[2] p1[2] | [1] [3]
        D const lo23 = _mm256_unpacklo_pd(p2, p3), hi23 = _mm256_unpackhi_pd(p2, p3);
        out[0] = _mm256_permute2f128_pd(lo01, lo23, 0x20);
        out[1] = _mm256_permute2f128_pd(hi01, hi23, 0x20);
        out[2] = _mm256_permute2f128_pd(lo01, lo23, 0x31);
        if constexpr (columns > 3) out[3] = _mm256_permute2f128_pd(hi01, hi23, 0x31);
        if (!m.all) {
            for (int d = 0; d < columns; ++d) out[d] = _mm256_blendv_pd(fallback, out[d], m.doubles);
        }
    }
};
#endif

}  // namespace dem::simd

#endif
