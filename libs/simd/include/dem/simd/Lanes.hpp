#pragma once
/// \file Lanes.hpp
/// Several doubles side by side as one value (GCC's and Clang's vector extensions), for the
/// batched pair loop: + - * / and comparisons act lane by lane, select() blends two values by
/// a mask without a branch. The same template code runs on plain doubles (bool masks, ?:), so a
/// law part is written once for one pair and for `lanes` pairs, with the same arithmetic in each
/// lane, bit for bit, except rsqrt and what is built on it (rootAndInverse, sqrtRatio): with
/// AVX-512 those lanes are within a few ulps of the plain doubles' 1 / std::sqrt. Lanes: 8 with
/// AVX-512, 4 with AVX, else 2 (SSE2, every x86-64; elsewhere the compiler uses what the target
/// has, or plain doubles).

#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace dem::lanes {

#if defined(__AVX512F__)
inline constexpr int width = 8;
#elif defined(__AVX__)
inline constexpr int width = 4;
#else
inline constexpr int width = 2;
#endif

using Real = double __attribute__((vector_size(8 * width)));
using Mask = decltype(Real{} < Real{});  // lanes of 64-bit integers, all ones where true

inline Real load(double const* p) {
    Real r;
    std::memcpy(&r, p, sizeof r);
    return r;
}
inline void store(double* p, Real r) { std::memcpy(p, &r, sizeof r); }
inline Real broadcast(double v) { return Real{} + v; }

/// The square root of each lane, correctly rounded (IEEE 754) as std::sqrt: the same bits. With
/// the x86 vector units, one instruction for all lanes (a loop over the lanes, GCC 12 compiles
/// into two half-width square roots joined through the stack).
inline Real sqrt(Real a) {
#if defined(__AVX512F__)
    // All lanes kept by the mask: _mm512_sqrt_pd's undefined source set GCC 12's -Wuninitialized off.
    return reinterpret_cast<Real>(_mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xff), reinterpret_cast<__m512d>(a)));
#elif defined(__AVX__)
    return reinterpret_cast<Real>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(a)));
#elif defined(__SSE2__)
    return reinterpret_cast<Real>(_mm_sqrt_pd(reinterpret_cast<__m128d>(a)));
#else
    Real r;
    for (int l = 0; l < width; ++l) r[l] = std::sqrt(a[l]);
    return r;
#endif
}
inline Real select(Mask m, Real a, Real b) { return m ? a : b; }
#if defined(__AVX512F__)
/// The same on the AVX-512 scan's numbers: a bit per lane.
inline __m512d select(__mmask8 m, __m512d a, __m512d b) { return _mm512_mask_blend_pd(m, b, a); }
#endif
#if defined(__AVX__)
/// The same on the AVX2 scan's numbers: a mask of all-ones or all-zeros doubles.
inline __m256d select(__m256d m, __m256d a, __m256d b) { return _mm256_blendv_pd(b, a, m); }
#endif

/// 1 / sqrt(a) of each lane, for a > 0 and finite; NaN for a = +inf in every build (an
/// overflowed square, e.g. of a trial force, is a numerical failure the run's checks catch, not a
/// silent zero; the Newton steps give NaN there, and elsewhere 0 a is added). With AVX-512 the hardware's estimate
/// (relative error below 2^-14) refined by two Newton steps, y <- y (3/2 - a y^2 / 2), each of
/// which squares the error: within 4 ulps of the correctly rounded result for a normal a (3
/// seen), and to 1e-15 for a subnormal one (tests/core/LanesTest.cpp); all on the multiply-add
/// units. A square root or a division of 8 lanes holds the one divider for some 12 cycles, and a
/// contact took 6 of them (its normal, the spring's turn, the Coulomb cap). Elsewhere
/// 1 / sqrt(a), each step correctly rounded.
inline Real rsqrt(Real a) {
#if defined(__AVX512F__)
    // (a y) (y / 2): a / 2 would round a subnormal a.
    __m512d const x = reinterpret_cast<__m512d>(a);
    __m512d const half = _mm512_set1_pd(0.5), threeHalves = _mm512_set1_pd(1.5);
    __m512d y = _mm512_maskz_rsqrt14_pd(static_cast<__mmask8>(0xff), x);  // maskz: as in sqrt
    for (int step = 0; step < 2; ++step) {
        y = _mm512_mul_pd(y, _mm512_fnmadd_pd(_mm512_mul_pd(x, y), _mm512_mul_pd(y, half), threeHalves));
    }
    return reinterpret_cast<Real>(y);
#else
    return 1.0 / sqrt(a) + 0.0 * a;
#endif
}

/// sqrt(a) and 1 / sqrt(a) of each lane, for a > 0 and finite: with AVX-512 a y and y for
/// y = rsqrt(a) (within 4 ulps each); elsewhere s = sqrt(a) and 1 / s, correctly rounded.
struct RootAndInverse {
    Real root, inverse;
};
inline RootAndInverse rootAndInverse(Real a) {
#if defined(__AVX512F__)
    Real const y = rsqrt(a);
    return {a * y, y};
#else
    Real const root = sqrt(a);
    return {root, 1.0 / root};
#endif
}

/// sqrt(a / b) of each lane, for a >= 0, b > 0 and a / b zero or a normal number: with AVX-512
/// sqrt(a) / sqrt(b) as (a rsqrt(a)) rsqrt(b), without the divider, within 6 ulps (4 seen);
/// elsewhere sqrt(a / b).
inline Real sqrtRatio(Real a, Real b) {
#if defined(__AVX512F__)
    Real const one = broadcast(1.0);
    Real const rootA = select(a > 0.0, a * rsqrt(select(a > 0.0, a, one)), Real{});
    return rootA * rsqrt(b);
#else
    return sqrt(a / b);
#endif
}
inline Real max(Real a, Real b) { return a > b ? a : b; }
/// e^x lane by lane, within an ulp of std::exp (tests/core/LanesTest.cpp): x = n ln 2 + r with
/// n an integer and |r| <= ln 2 / 2 (ln 2 in two parts, the first exact in n ln 2, after Cody and
/// Waite), e^r by its Taylor series to r^13 (the rest below 5e-18 of e^r), times 2^n written into
/// the exponent's bits. One chain of multiply-adds for all lanes, where a call of std::exp per lane
/// was the bridges' largest cost. Below -708 it gives 0 (e^x < 3.4e-308), above 709.78 +inf.
/// The multiply-adds may be fused or not (the target's choice): within an ulp either way.
inline Real exp(Real x) {
    using Integers = long long __attribute__((vector_size(8 * width)));
    Real const inRange = x < -708.0 ? broadcast(-708.0) : (x > 709.78 ? broadcast(709.78) : x);
    Real const shifter = broadcast(0x1.8p52);  // adding it rounds to an integer
    Real const n = (inRange * 1.4426950408889634 + shifter) - shifter;
    Real const r = (inRange - n * 0x1.62e42fee00000p-1) - n * 0x1.a39ef35793c76p-33;
    Real p = broadcast(1.0 / 6227020800.0);  // 1/13!
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    // 2^n as 2^a 2^b, a = floor(n/2), b = n - a: each a normal number for n up to 1024.
    Integers const whole = __builtin_convertvector(n, Integers);
    Integers const a = whole >> 1;
    Integers const bitsA = (a + 1023) << 52, bitsB = (whole - a + 1023) << 52;
    Real twoToA, twoToB;
    std::memcpy(&twoToA, &bitsA, sizeof twoToA);
    std::memcpy(&twoToB, &bitsB, sizeof twoToB);
    Real const e = p * twoToA * twoToB;
    return x < -708.0 ? broadcast(0.0) : (x > 709.78 ? broadcast(__builtin_inf()) : e);
}

/// Whether any lane of a mask is true. With the x86 vector units, one test of all lanes (a loop
/// over the lanes took each lane out to a general register, 12 instructions with AVX-512).
inline bool any(Mask m) {
#if defined(__AVX512F__)
    return _mm512_test_epi64_mask(reinterpret_cast<__m512i>(m), reinterpret_cast<__m512i>(m)) != 0;
#elif defined(__AVX__)
    return _mm256_testz_si256(reinterpret_cast<__m256i>(m), reinterpret_cast<__m256i>(m)) == 0;
#elif defined(__SSE2__)
    return _mm_movemask_pd(reinterpret_cast<__m128d>(m)) != 0;
#else
    long long bits = 0;
    for (int l = 0; l < width; ++l) bits |= m[l];
    return bits != 0;
#endif
}

inline double sqrt(double a) { return std::sqrt(a); }
inline double rsqrt(double a) { return 1.0 / std::sqrt(a) + 0.0 * a; }  // NaN for +inf, as the lanes
inline double sqrtRatio(double a, double b) { return std::sqrt(a / b); }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline double max(double a, double b) { return a > b ? a : b; }
inline bool any(bool m) { return m; }

}  // namespace dem::lanes
