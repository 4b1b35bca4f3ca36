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
    using D = __m512d;  ///< a double per lane
    using I = __m256i;  ///< a 32-bit index per lane
    using M = __mmask8;
    static M first(int count) { return static_cast<M>(count >= 8 ? 0xff : (1u << count) - 1u); }
    static I indices(std::int32_t const* p, M m) { return _mm256_maskz_loadu_epi32(m, p); }
    static I plus(I a, I b) { return _mm256_add_epi32(a, b); }
    static I times(I a, std::int32_t c) { return _mm256_mullo_epi32(a, _mm256_set1_epi32(c)); }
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
    static I times(I a, std::int32_t c) { return _mm_mullo_epi32(a, _mm_set1_epi32(c)); }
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

}  // namespace dem::simd

#endif
