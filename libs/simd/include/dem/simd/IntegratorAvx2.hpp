#pragma once
/// \file IntegratorAvx2.hpp
/// The same pass 4 grains at a time with AVX2 and FMA, for processors without AVX-512.

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/simd/IntegratorArrays.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>

#if !defined(__AVX512F__) && defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

namespace dem::simd {

/// beginEight's work 4 grains at a time with AVX2 (and FMA), for processors without AVX-512:
/// the 12 numbers of each 3-vector of 4 grains in 3 registers, masks as blends.
inline Index beginFour(ParticleArrays& p, double dt, Box const& box, Eigen::Matrix3Xd& velocity,
                       Eigen::Matrix3Xd& angularVelocity, Index begin, Index end, double const* reference,
                       Eigen::Vector3d const* finishGravity, double& largest, bool predict) {
    bool const finish = finishGravity != nullptr;
    auto const [x, v, w, f, t, vs, ws, m, im, ii, fixed] = GrainArrays::of(p, velocity, angularVelocity, predict);
    auto const image = box.displacement();
    // Lane l of register r holds component (4 r + l) % 3 of grain (4 r + l) / 3: the grains'
    // own numbers spread over the registers as (0 0 0 1), (1 1 2 2), (2 3 3 3).
    auto const spread = [](__m256d a, int r) {
        return r == 0 ? _mm256_permute4x64_pd(a, 0x40) : (r == 1 ? _mm256_permute4x64_pd(a, 0xa5) : _mm256_permute4x64_pd(a, 0xfe));
    };
    auto const byComponent = [](int r, double a, double b, double c) {
        double const pattern[3] = {a, b, c};
        return _mm256_setr_pd(pattern[(4 * r) % 3], pattern[(4 * r + 1) % 3], pattern[(4 * r + 2) % 3], pattern[(4 * r + 3) % 3]);
    };
    double const on = std::bit_cast<double>(~0ULL);  // a blend mask's lane: all bits set
    __m256d const step = _mm256_set1_pd(dt), half = _mm256_set1_pd(0.5 * dt), zero = _mm256_setzero_pd();
    __m256d gravity[3], period[3], halfPeriod[3], minusHalfPeriod[3], imagePeriod[3], wraps[3];
    for (int r = 0; r < 3; ++r) {
        gravity[r] = finish ? byComponent(r, finishGravity->x(), finishGravity->y(), finishGravity->z()) : zero;
        period[r] = byComponent(r, box.periodX, box.periodY, 1.0);
        halfPeriod[r] = byComponent(r, image.hx, image.hy, HUGE_VAL);
        minusHalfPeriod[r] = _mm256_sub_pd(zero, halfPeriod[r]);
        imagePeriod[r] = byComponent(r, image.lx, image.ly, 0.0);
        wraps[r] = byComponent(r, box.periodicX() ? on : 0.0, box.periodicY() ? on : 0.0, 0.0);
    }
    __m256d most = zero;
    Index i = begin;
    for (; i + 4 <= end; i += 4) {
        std::ptrdiff_t const a = 3 * i;
        __m256d const km4 = _mm256_mul_pd(half, _mm256_loadu_pd(im + i)), ki4 = _mm256_mul_pd(half, _mm256_loadu_pd(ii + i));
        __m256d const m4 = _mm256_loadu_pd(m + i);
        std::uint32_t flags;
        std::memcpy(&flags, fixed + i, sizeof flags);
        __m256d const mobile4 = _mm256_castsi256_pd(
            _mm256_cmpeq_epi64(_mm256_cvtepu8_epi64(_mm_cvtsi32_si128(static_cast<int>(flags))), _mm256_setzero_si256()));
        __m256d d[3] = {zero, zero, zero};
        for (int r = 0; r < 3; ++r) {
            __m256d const mobile = spread(mobile4, r), km = spread(km4, r), ki = spread(ki4, r);
            double* const xr = x + a + 4 * r;
            __m256d fr = _mm256_loadu_pd(f + a + 4 * r), tr = _mm256_loadu_pd(t + a + 4 * r);
            __m256d vr = _mm256_loadu_pd(v + a + 4 * r), wr = _mm256_loadu_pd(w + a + 4 * r), xv = _mm256_loadu_pd(xr);
            if (finish) {
                fr = _mm256_blendv_pd(fr, _mm256_fmadd_pd(spread(m4, r), gravity[r], fr), mobile);  // f += m g
                vr = _mm256_blendv_pd(vr, _mm256_fmadd_pd(km, fr, vr), mobile);
                wr = _mm256_blendv_pd(wr, _mm256_fmadd_pd(ki, tr, wr), mobile);
            }
            vr = _mm256_blendv_pd(vr, _mm256_fmadd_pd(km, fr, vr), mobile);
            wr = _mm256_blendv_pd(wr, _mm256_fmadd_pd(ki, tr, wr), mobile);
            xv = _mm256_blendv_pd(xv, _mm256_fmadd_pd(step, vr, xv), mobile);
            _mm256_storeu_pd(v + a + 4 * r, vr);
            _mm256_storeu_pd(w + a + 4 * r, wr);
            if (predict) {
                _mm256_storeu_pd(vs + a + 4 * r, _mm256_blendv_pd(vr, _mm256_fmadd_pd(km, fr, vr), mobile));
                _mm256_storeu_pd(ws + a + 4 * r, _mm256_blendv_pd(wr, _mm256_fmadd_pd(ki, tr, wr), mobile));
            }
            // Into [0, L) where periodic: x - L floor(x / L), only where x < 0 or x >= L.
            __m256d const out = _mm256_and_pd(wraps[r], _mm256_or_pd(_mm256_cmp_pd(xv, zero, _CMP_LT_OQ),
                                                                     _mm256_cmp_pd(xv, period[r], _CMP_GE_OQ)));
            if (_mm256_movemask_pd(out) != 0) [[unlikely]] {
                __m256d const turns = _mm256_floor_pd(_mm256_div_pd(xv, period[r]));
                xv = _mm256_blendv_pd(xv, _mm256_fnmadd_pd(turns, period[r], xv), out);
            }
            _mm256_storeu_pd(xr, xv);
            _mm256_storeu_pd(f + a + 4 * r, zero);
            _mm256_storeu_pd(t + a + 4 * r, zero);
            if (reference != nullptr) {
                // r - r_ref by the nearest image (Box::Displacement::apply).
                __m256d dr = _mm256_sub_pd(xv, _mm256_loadu_pd(reference + a + 4 * r));
                __m256d const over = _mm256_cmp_pd(dr, halfPeriod[r], _CMP_GT_OQ);
                __m256d const under = _mm256_andnot_pd(over, _mm256_cmp_pd(dr, minusHalfPeriod[r], _CMP_LT_OQ));
                dr = _mm256_blendv_pd(dr, _mm256_sub_pd(dr, imagePeriod[r]), over);
                d[r] = _mm256_blendv_pd(dr, _mm256_add_pd(dr, imagePeriod[r]), under);
            }
        }
        if (reference != nullptr) {
            // The 4 grains' dx, dy, dz from the 12 lanes, then |d|^2 as Displacement::squared.
            __m256d const dx = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(d[0], d[1], 0x4), d[2], 0x2), 0x6c);
            __m256d const dy = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(d[0], d[1], 0x9), d[2], 0x4), 0xb1);
            __m256d const dz = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(d[0], d[1], 0x2), d[2], 0x9), 0xc6);
            __m256d const squared = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy)));
            most = _mm256_max_pd(squared, most);  // as std::max(most, squared)
        }
    }
    if (reference != nullptr) {
        alignas(32) double lanes[4];
        _mm256_store_pd(lanes, most);
        for (double const l : lanes) largest = std::max(largest, l);
    }
    return i;
}

}  // namespace dem::simd

#endif
