#pragma once
/// \file VelocityVerlet.hpp
/// Velocity Verlet for spheres, translation and rotation, in double precision; fixed grains are
/// never integrated. One step of length dt is
///   firstHalf:  v += dt/2 F/m,  w += dt/2 tau/I,  x += dt v
///   (forces at the new positions, with dashpot velocities from dampingVelocities)
///   secondHalf: v += dt/2 F/m,  w += dt/2 tau/I
///
/// The dashpots (gamma_n, gamma_t, the bridge's viscosity) need a velocity at the end of the step,
/// which is not known yet. `lagged` uses the half-step velocity v_{n+1/2} (LAMMPS, LIGGGHTS): its
/// restitution error is first order in dt. `predicted` (the default) uses
/// v* = v_{n+1/2} + dt/2 F_n/m, an explicit estimate of v_{n+1} whose error is second order, so
/// the restitution bias shrinks 4x per halving of dt instead of 2x (docs/physics.md 4.1 and 6.3; the
/// collision tests in tests/integrate measure both).

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
#include <immintrin.h>
#endif

namespace dem::integrate {

enum class DampingVelocity { predicted, lagged };

struct VelocityVerlet {
    DampingVelocity dampingVelocity = DampingVelocity::predicted;

    void firstHalf(ParticleArrays& p, double dt) const {
        double const half = 0.5 * dt;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            p.velocity.col(i) += (half * p.invMass[i]) * p.force.col(i);
            p.angularVelocity.col(i) += (half * p.invInertia[i]) * p.torque.col(i);
            p.position.col(i) += dt * p.velocity.col(i);
        }
    }

    /// The velocities the dashpots see at the end of this step, from p after firstHalf and
    /// before the forces are cleared (F still holds F_n).
    void dampingVelocities(ParticleArrays const& p, double dt, Eigen::Matrix3Xd& velocity,
                           Eigen::Matrix3Xd& angularVelocity) const {
        velocity = p.velocity;
        angularVelocity = p.angularVelocity;
        if (dampingVelocity == DampingVelocity::lagged) return;
        double const half = 0.5 * dt;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            velocity.col(i) += (half * p.invMass[i]) * p.force.col(i);
            angularVelocity.col(i) += (half * p.invInertia[i]) * p.torque.col(i);
        }
    }

    /// The first pass of a step, fused (TimeLoop): firstHalf, the wrap into the periodic box, the
    /// predicted damping velocities (only when dampingVelocity is predicted: the lagged ones are
    /// p.velocity itself, nothing is copied) and the cleared force and torque accumulators, in one
    /// sweep over the grains. The arithmetic of each grain is that of the separate passes, so the
    /// result is the same bit for bit. The buffers must have p's size. Grains [begin, end) only
    /// (end < 0: to the last), so that threads can each take a block of rows: every grain's
    /// arithmetic is its own, and the result does not depend on how the grains are cut.
    /// With `reference` (positions of p's size, the neighbour list's at its build), it returns the
    /// largest squared displacement of these grains from them (Box::displacement) after the wrap:
    /// the list's rebuild check without a pass of its own over the positions. Else 0.
    /// With `finishGravity`, each grain first gets the end of the previous step (endStep's
    /// arithmetic with that gravity, the same bits): the two passes of consecutive steps as one,
    /// where nothing looks at the grains in between (TimeLoop::advanceSteps).
    double beginStep(ParticleArrays& p, double dt, Box const& box, Eigen::Matrix3Xd& velocity,
                     Eigen::Matrix3Xd& angularVelocity, Index begin = 0, Index end = -1,
                     double const* reference = nullptr, Eigen::Vector3d const* finishGravity = nullptr) const {
        double const half = 0.5 * dt;
        bool const finish = finishGravity != nullptr;
        double const g[3] = {finish ? finishGravity->x() : 0.0, finish ? finishGravity->y() : 0.0,
                             finish ? finishGravity->z() : 0.0};
        double const* __restrict__ const m = p.mass.data();
        bool const predict = dampingVelocity == DampingVelocity::predicted;
        bool const px = box.periodicX(), py = box.periodicY();
        double const lx = box.periodX, ly = box.periodY;
        Index const n = p.size();
        double* __restrict__ const x = p.position.data();
        double* __restrict__ const v = p.velocity.data();
        double* __restrict__ const w = p.angularVelocity.data();
        double* __restrict__ const f = p.force.data();
        double* __restrict__ const t = p.torque.data();
        double* __restrict__ const vs = predict ? velocity.data() : nullptr;
        double* __restrict__ const ws = predict ? angularVelocity.data() : nullptr;
        double const* __restrict__ const im = p.invMass.data();
        double const* __restrict__ const ii = p.invInertia.data();
        std::uint8_t const* __restrict__ const fixed = p.fixed.data();
        auto const image = box.displacement();
        double largest = 0.0;
        Index i = begin;
#if defined(__AVX512F__)
        i = beginEight(p, dt, box, velocity, angularVelocity, begin, end < 0 ? n : end, reference, finishGravity, largest);
#elif defined(__AVX2__) && defined(__FMA__)
        i = beginFour(p, dt, box, velocity, angularVelocity, begin, end < 0 ? n : end, reference, finishGravity, largest);
#endif
        for (; i < (end < 0 ? n : end); ++i) {
            Index const a = 3 * i;
            if (fixed[i] == 0) {
                double const km = half * im[i], ki = half * ii[i];
                if (finish) finishGrain(i, km, ki, g, m, v, w, f, t);
                for (int d = 0; d < 3; ++d) {
                    v[a + d] += km * f[a + d];
                    w[a + d] += ki * t[a + d];
                    x[a + d] += dt * v[a + d];
                }
                if (predict) {
                    for (int d = 0; d < 3; ++d) {
                        vs[a + d] = v[a + d] + km * f[a + d];
                        ws[a + d] = w[a + d] + ki * t[a + d];
                    }
                }
            } else if (predict) {
                for (int d = 0; d < 3; ++d) {
                    vs[a + d] = v[a + d];
                    ws[a + d] = w[a + d];
                }
            }
            if (px && (x[a] < 0.0 || x[a] >= lx)) x[a] -= lx * std::floor(x[a] / lx);
            if (py && (x[a + 1] < 0.0 || x[a + 1] >= ly)) x[a + 1] -= ly * std::floor(x[a + 1] / ly);
            if (reference != nullptr) largest = std::max(largest, image.squared(x + a, reference + a));
            for (int d = 0; d < 3; ++d) {
                f[a + d] = 0.0;
                t[a + d] = 0.0;
            }
        }
        return largest;
    }

#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
    /// The arrays the lanes' passes read and write (vs, ws: the predicted damping velocities, or
    /// null where they are the grains' own).
    struct GrainArrays {
        double *x, *v, *w, *f, *t, *vs, *ws;
        double const *m, *im, *ii;
        std::uint8_t const* fixed;
        static GrainArrays of(ParticleArrays& p, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity, bool predict) {
            return {p.position.data(),  p.velocity.data(),  p.angularVelocity.data(), p.force.data(),
                    p.torque.data(),    predict ? velocity.data() : nullptr,            predict ? angularVelocity.data() : nullptr,
                    p.mass.data(),      p.invMass.data(),   p.invInertia.data(),       p.fixed.data()};
        }
    };
#endif

#if defined(__AVX512F__)
    /// beginStep's grains 8 at a time from `begin` on, as long as 8 are left before `end`, with
    /// AVX-512: the 24 numbers of each 3-vector of 8 grains in 3 registers, the grains' own
    /// numbers (1 / m, m, fixed) spread over them by permutes. Lane by lane the arithmetic of
    /// the scalar loop, multiply-adds where GCC fuses it there (the same bits). Folds the 8 grains'
    /// largest squared displacement into `largest`; returns the first grain left to the scalar loop.
    /// The scalar loop took some 120 instructions per grain, each number through memory (stores
    /// and reloads between the kicks, the drift, the wrap and the displacement).
    Index beginEight(ParticleArrays& p, double dt, Box const& box, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity,
                     Index begin, Index end, double const* reference, Eigen::Vector3d const* finishGravity,
                     double& largest) const {
        bool const finish = finishGravity != nullptr;
        bool const predict = dampingVelocity == DampingVelocity::predicted;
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
#endif

#if !defined(__AVX512F__) && defined(__AVX2__) && defined(__FMA__)
    /// beginEight's work 4 grains at a time with AVX2 (and FMA), for processors without AVX-512:
    /// the 12 numbers of each 3-vector of 4 grains in 3 registers, masks as blends.
    Index beginFour(ParticleArrays& p, double dt, Box const& box, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity,
                    Index begin, Index end, double const* reference, Eigen::Vector3d const* finishGravity, double& largest) const {
        bool const finish = finishGravity != nullptr;
        bool const predict = dampingVelocity == DampingVelocity::predicted;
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
#endif

    /// The last pass of a step, fused (TimeLoop): F += m g on the mobile grains, then secondHalf;
    /// grains [begin, end) only (end < 0: to the last).
    void endStep(ParticleArrays& p, double dt, Eigen::Vector3d const& gravity, Index begin = 0, Index end = -1) const {
        double const half = 0.5 * dt;
        Index const n = p.size();
        double* __restrict__ const v = p.velocity.data();
        double* __restrict__ const w = p.angularVelocity.data();
        double* __restrict__ const f = p.force.data();
        double const* __restrict__ const t = p.torque.data();
        double const* __restrict__ const m = p.mass.data();
        double const* __restrict__ const im = p.invMass.data();
        double const* __restrict__ const ii = p.invInertia.data();
        std::uint8_t const* __restrict__ const fixed = p.fixed.data();
        double const g[3] = {gravity.x(), gravity.y(), gravity.z()};
        for (Index i = begin; i < (end < 0 ? n : end); ++i) {
            if (fixed[i] != 0) continue;
            finishGrain(i, half * im[i], half * ii[i], g, m, v, w, f, t);
        }
    }

    /// endStep's arithmetic on mobile grain i: F += m g, then v += dt/2 F/m, w += dt/2 tau/I
    /// (km = dt/2 / m, ki = dt/2 / I).
    static void finishGrain(Index i, double km, double ki, double const* g, double const* __restrict__ m, double* __restrict__ v,
                            double* __restrict__ w, double* __restrict__ f, double const* __restrict__ t) {
        Index const a = 3 * i;
        for (int d = 0; d < 3; ++d) {
            f[a + d] += m[i] * g[d];
            v[a + d] += km * f[a + d];
            w[a + d] += ki * t[a + d];
        }
    }

    void secondHalf(ParticleArrays& p, double dt) const {
        double const half = 0.5 * dt;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            p.velocity.col(i) += (half * p.invMass[i]) * p.force.col(i);
            p.angularVelocity.col(i) += (half * p.invInertia[i]) * p.torque.col(i);
        }
    }
};

}  // namespace dem::integrate
