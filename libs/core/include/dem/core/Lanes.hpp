#pragma once
/// \file Lanes.hpp
/// Several doubles side by side as one value (GCC's and Clang's vector extensions), for the
/// batched pair loop: + - * / and comparisons act lane by lane, select() blends two values by
/// a mask without a branch. The same template code runs on plain doubles (bool masks, ?:), so a
/// law part is written once for one pair and for `lanes` pairs, with the same arithmetic in each
/// lane, bit for bit. Lanes: 8 with AVX-512, 4 with AVX, else 2 (SSE2, every x86-64; elsewhere
/// the compiler uses what the target has, or plain doubles).

#include <cmath>
#include <cstring>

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

inline Real sqrt(Real a) {
    Real r;
    for (int l = 0; l < width; ++l) r[l] = std::sqrt(a[l]);
    return r;
}
inline Real select(Mask m, Real a, Real b) { return m ? a : b; }
inline Real max(Real a, Real b) { return a > b ? a : b; }
/// Whether any lane of a mask is true.
inline bool any(Mask m) {
    long long bits = 0;
    for (int l = 0; l < width; ++l) bits |= m[l];
    return bits != 0;
}

inline double sqrt(double a) { return std::sqrt(a); }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline double max(double a, double b) { return a > b ? a : b; }
inline bool any(bool m) { return m; }

}  // namespace dem::lanes
