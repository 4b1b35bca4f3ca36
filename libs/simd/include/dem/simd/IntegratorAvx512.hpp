#pragma once
/// \file IntegratorAvx512.hpp
/// The first pass of a Velocity Verlet step (integrate::VelocityVerlet::beginStep), 8 grains at a time
/// with AVX-512. `predict`: the damping velocities are predicted (DampingVelocity::predicted).

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/simd/IntegratorArrays.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>

#if defined(__AVX512F__)
#include <immintrin.h>

namespace dem::simd {

/// beginStep's grains 8 at a time from `begin` on, as long as 8 are left before `end`, with
/// AVX-512: the 24 numbers of each 3-vector of 8 grains in 3 registers, the grains' own
/// numbers (1 / m, m, fixed) spread over them by permutes. Lane by lane the arithmetic of
/// the scalar loop, multiply-adds where GCC fuses it there (the same bits). Folds the 8 grains'
/// largest squared displacement into `largest`; returns the first grain left to the scalar loop.
/// The scalar loop took some 120 instructions per grain, each number through memory (stores
/// and reloads between the kicks, the drift, the wrap and the displacement).
inline Index beginEight(ParticleArrays& p, double dt, Box const& box, Eigen::Matrix3Xd& velocity,
                        Eigen::Matrix3Xd& angularVelocity, Index begin, Index end, double const* reference,
                        Eigen::Vector3d const* finishGravity, double& largest, bool predict) {
    bool const finish = finishGravity != nullptr;
    auto const [x, v, w, f, t, vs, ws, m, im, ii, fixed] = GrainArrays::of(p, velocity, angularVelocity, predict);
    auto const image = box.displacement();
    // Lane l of register r holds component (8 r + l) % 3 of grain (8 r + l) / 3.
    __m512i const spread[3] = {_mm512_setr_epi64(0, 0, 0, 1, 1, 1, 2, 2), _mm512_setr_epi64(2, 3, 3, 3, 4, 4, 4, 5),
                               _mm512_setr_epi64(5, 5, 6, 6, 6, 7, 7, 7)};
    // [r][c]: the lanes of register r that hold component c.
    constexpr __mmask8 component[3][3] = {{0x49, 0x92, 0x24}, {0x92, 0x24, 0x49}, {0x24, 0x49, 0x92}};
    auto const byComponent = [&](int r, double a, double b, double c) {
        __m512d out = _mm512_set1_pd(c);
        out = _mm512_mask_mov_pd(out, component[r][0], _mm512_set1_pd(a));
        return _mm512_mask_mov_pd(out, component[r][1], _mm512_set1_pd(b));
    };
    __m512d const step = _mm512_set1_pd(dt), half = _mm512_set1_pd(0.5 * dt), zero = _mm512_setzero_pd();
    __m512d gravity[3], period[3], halfPeriod[3];
    __mmask8 wraps[3];
    for (int r = 0; r < 3; ++r) {
        gravity[r] = finish ? byComponent(r, finishGravity->x(), finishGravity->y(), finishGravity->z()) : zero;
        period[r] = byComponent(r, box.periodX, box.periodY, 1.0);
        halfPeriod[r] = byComponent(r, image.hx, image.hy, HUGE_VAL);
        wraps[r] = static_cast<__mmask8>((box.periodicX() ? component[r][0] : 0) | (box.periodicY() ? component[r][1] : 0));
    }
    __m512d const imagePeriod[3] = {byComponent(0, image.lx, image.ly, 0.0), byComponent(1, image.lx, image.ly, 0.0),
                                    byComponent(2, image.lx, image.ly, 0.0)};
    __m512d most = zero;
    Index i = begin;
    for (; i + 8 <= end; i += 8) {
        std::ptrdiff_t const a = 3 * i;
        __m512d const km8 = _mm512_mul_pd(half, _mm512_loadu_pd(im + i)), ki8 = _mm512_mul_pd(half, _mm512_loadu_pd(ii + i));
        __m512d const m8 = _mm512_loadu_pd(m + i);
        __mmask8 const mobile8 = _mm512_cmpeq_epi64_mask(
            _mm512_cvtepu8_epi64(_mm_loadl_epi64(reinterpret_cast<__m128i const*>(fixed + i))), _mm512_setzero_si512());
        __m512i const mobileLanes = _mm512_maskz_set1_epi64(mobile8, 1);
        __m512d d[3] = {zero, zero, zero};
        for (int r = 0; r < 3; ++r) {
            __mmask8 const mobile = _mm512_test_epi64_mask(_mm512_permutexvar_epi64(spread[r], mobileLanes), _mm512_set1_epi64(1));
            __m512d const km = _mm512_permutexvar_pd(spread[r], km8), ki = _mm512_permutexvar_pd(spread[r], ki8);
            double* const xr = x + a + 8 * r;
            __m512d fr = _mm512_loadu_pd(f + a + 8 * r), tr = _mm512_loadu_pd(t + a + 8 * r);
            __m512d vr = _mm512_loadu_pd(v + a + 8 * r), wr = _mm512_loadu_pd(w + a + 8 * r), xv = _mm512_loadu_pd(xr);
            if (finish) {
                fr = _mm512_mask3_fmadd_pd(_mm512_permutexvar_pd(spread[r], m8), gravity[r], fr, mobile);  // f += m g
                vr = _mm512_mask_mov_pd(vr, mobile, _mm512_fmadd_pd(km, fr, vr));
                wr = _mm512_mask_mov_pd(wr, mobile, _mm512_fmadd_pd(ki, tr, wr));
            }
            vr = _mm512_mask_mov_pd(vr, mobile, _mm512_fmadd_pd(km, fr, vr));
            wr = _mm512_mask_mov_pd(wr, mobile, _mm512_fmadd_pd(ki, tr, wr));
            xv = _mm512_mask_mov_pd(xv, mobile, _mm512_fmadd_pd(step, vr, xv));
            _mm512_storeu_pd(v + a + 8 * r, vr);
            _mm512_storeu_pd(w + a + 8 * r, wr);
            if (predict) {
                _mm512_storeu_pd(vs + a + 8 * r, _mm512_mask_mov_pd(vr, mobile, _mm512_fmadd_pd(km, fr, vr)));
                _mm512_storeu_pd(ws + a + 8 * r, _mm512_mask_mov_pd(wr, mobile, _mm512_fmadd_pd(ki, tr, wr)));
            }
            // Into [0, L) where periodic: x - L floor(x / L), only where x < 0 or x >= L.
            __mmask8 const out = wraps[r] & (_mm512_cmp_pd_mask(xv, zero, _CMP_LT_OQ) |
                                             _mm512_cmp_pd_mask(xv, period[r], _CMP_GE_OQ));
            if (out != 0) [[unlikely]] {
                __m512d const turns = _mm512_roundscale_pd(_mm512_div_pd(xv, period[r]), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
                xv = _mm512_mask_mov_pd(xv, out, _mm512_fnmadd_pd(turns, period[r], xv));
            }
            _mm512_storeu_pd(xr, xv);
            _mm512_storeu_pd(f + a + 8 * r, zero);
            _mm512_storeu_pd(t + a + 8 * r, zero);
            if (reference != nullptr) {
                // r - r_ref by the nearest image (Box::Displacement::apply).
                __m512d dr = _mm512_sub_pd(xv, _mm512_loadu_pd(reference + a + 8 * r));
                __mmask8 const over = _mm512_cmp_pd_mask(dr, halfPeriod[r], _CMP_GT_OQ);
                __mmask8 const under = _mm512_cmp_pd_mask(dr, _mm512_sub_pd(zero, halfPeriod[r]), _CMP_LT_OQ);
                dr = _mm512_mask_sub_pd(dr, over, dr, imagePeriod[r]);
                d[r] = _mm512_mask_add_pd(dr, under & ~over, dr, imagePeriod[r]);
            }
        }
        if (reference != nullptr) {
            // The 8 grains' dx, dy, dz from the 24 lanes, then |d|^2 as Displacement::squared.
            __m512d comp[3];
            for (int c = 0; c < 3; ++c) {
                __m512i const idx = _mm512_add_epi64(_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 18, 21), _mm512_set1_epi64(c));
                __mmask8 const high = _mm512_cmpge_epi64_mask(idx, _mm512_set1_epi64(16));
                comp[c] = _mm512_mask_blend_pd(high, _mm512_permutex2var_pd(d[0], idx, d[1]), _mm512_permutexvar_pd(idx, d[2]));
            }
            __m512d const squared = _mm512_fmadd_pd(comp[2], comp[2], _mm512_fmadd_pd(comp[0], comp[0], _mm512_mul_pd(comp[1], comp[1])));
            most = _mm512_max_pd(squared, most);  // as std::max(most, squared)
        }
    }
    if (reference != nullptr) largest = std::max(largest, _mm512_reduce_max_pd(most));
    return i;
}

}  // namespace dem::simd

#endif
