// The pair loop (batched for every law, its scan 8 listed pairs at a time with AVX-512, 4 with
// AVX2, else one by one; the old one-pair-at-a-time wet loop is also run directly, whatever the
// build; with and without the per-pair constants) against a brute-force oracle: every pair of grains evaluated with the
// law's one-pair operator(), PairGeometry and pairKinematics, its history kept by grain pair.
// Over several evaluations (springs grow, slide on the Coulomb cap, bridges form and break) the
// forces, torques and pair states agree to round-off, on one thread and on three row blocks.

#include "dem/contact/Laws.hpp"
#include "dem/contact/cohesion/WillettCapillary.hpp"
#include "dem/contact/rolling/ElasticPlasticRolling.hpp"
#include "dem/neighbour/VerletList.hpp"
#include "dem/pairloop/PairLoop.hpp"

#include "LatticeScene.hpp"
#include "OnePairLoop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using namespace dem;

/// The paper's law, or the same scene's grains as Hertz-Mindlin ones (E 1e8 Pa, nu 0.3, e 0.5), and
/// the paper's bridge or Willett's.
template <class Law>
Law paperLaw() {
    Law law{};
    if constexpr (std::is_same_v<decltype(law.normal), contact::HertzSpringDashpot>) {
        auto const elastic = contact::hertzMindlinLaw(1e8, 0.3, 0.5, 0.4, 2600.0);
        law.normal = elastic.normal;
        law.tangential = elastic.tangential;
    } else {
        law.normal = {1e6, 0.5};
        law.tangential = {8e5, 0.5, 0.4};
    }
    if constexpr (Law::hasCohesion) {
        law.cohesion.kappa = 117.52 * 1.0667e-3;
        law.cohesion.bridgeVolume = 1.214e-12;
        law.cohesion.ruptureDistance = contact::RichefeuCapillary::ruptureDistanceOf(1.214e-12, 0.0);
    }
    if constexpr (Law::hasViscous) law.viscous = {0.2, 1.0667e-6};
    if constexpr (Law::hasRolling) law.rolling.friction = 0.1;
    return law;
}

using HertzMindlinWet = contact::ContactLaw<contact::HertzSpringDashpot, contact::MindlinSpringDashpot, contact::RichefeuCapillary,
                                            contact::BridgeViscous>;
using WillettWet = contact::ContactLaw<contact::LinearSpringDashpot, contact::CoulombSpringDashpot, contact::WillettCapillary,
                                       contact::BridgeViscous>;
using RollingDry = contact::ContactLaw<contact::LinearSpringDashpot, contact::CoulombSpringDashpot, contact::NoCohesion,
                                       contact::NoViscous, contact::ElasticPlasticRolling>;
using RollingWet = contact::ContactLaw<contact::LinearSpringDashpot, contact::CoulombSpringDashpot, contact::RichefeuCapillary,
                                       contact::BridgeViscous, contact::ElasticPlasticRolling>;
using RollingHertzMindlin = contact::ContactLaw<contact::HertzSpringDashpot, contact::MindlinSpringDashpot, contact::NoCohesion,
                                                contact::NoViscous, contact::ElasticPlasticRolling>;

/// Smaller and faster than the threads test's lattice: some contacts slide.
void makeScene(ParticleArrays& p, Box& box, unsigned seed, double smallFraction) {
    test::LatticeSpec spec;
    spec.nx = spec.ny = 8;
    spec.nz = 6;
    spec.seed = seed;
    spec.jitter = 0.06;
    spec.speed = 0.2;
    spec.spin = 200.0;
    spec.firstId = 1;
    spec.idStep = 1;
    spec.smallFraction = smallFraction;
    test::latticeScene(p, box, spec);
}

/// Every pair i < j (not two fixed grains), one at a time.
template <class Law>
struct Oracle {
    Law law;
    std::map<std::pair<Index, Index>, contact::PairState> states;
    std::map<std::pair<Index, Index>, Eigen::Vector3d> rolling;  ///< the rolling torque on i (a law with rolling resistance)
    std::map<std::pair<Index, Index>, double> contactForce;       ///< f_contact of the last evaluation

    void evaluate(ParticleArrays& p, Box const& box, double dt) {
        for (Index i = 0; i < p.size(); ++i) {
            for (Index j = i + 1; j < p.size(); ++j) {
                if (p.fixed[static_cast<std::size_t>(i)] != 0 && p.fixed[static_cast<std::size_t>(j)] != 0) continue;
                auto& s = states[{i, j}];
                Eigen::Vector3d const d = box.minimumImage(p.position.col(i) - p.position.col(j));
                double range = p.radius[i] + p.radius[j];
                if (s.bridge != 0) range += law.reach();
                if (d.squaredNorm() > range * range) {
                    Law::release(s);
                    continue;
                }
                double const distance = d.norm();
                contact::PairGeometry const g{d / distance, distance - (p.radius[i] + p.radius[j]), p.radius[i], p.radius[j]};
                auto const k = contact::pairKinematics(g, p.velocity.col(i), p.velocity.col(j), p.angularVelocity.col(i),
                                                       p.angularVelocity.col(j));
                contact::PairForce const f = [&] {
                    if constexpr (Law::hasRolling) {
                        auto [at, _] = rolling.try_emplace({i, j}, Eigen::Vector3d::Zero());
                        return law(g, k, s, at->second, dt);
                    } else {
                        return law(g, k, s, dt);
                    }
                }();
                contactForce[{i, j}] = f.contactForce;
                Eigen::Vector3d const fij = f.normal * g.normal + f.tangential;
                Eigen::Vector3d const turn = g.normal.cross(f.tangential);
                p.force.col(i) += fij;
                p.force.col(j) -= fij;
                p.torque.col(i) += f.rollingTorque - g.armI() * turn;
                p.torque.col(j) -= f.rollingTorque + g.armJ() * turn;
            }
        }
    }
};

/// Which loop evaluates: the build's (computePairForces) or, on one thread, one of the two directly.
enum class Loop { chosen, batched, onePass };

template <class Law>
void compareWithOracle(bool withConstants, unsigned seed, int threads = 1, Loop loop = Loop::chosen, double smallFraction = 0.0) {
    ParticleArrays loopGrains, oracleGrains;
    Box box;
    makeScene(loopGrains, box, seed, smallFraction);
    oracleGrains = loopGrains;
    Law const law = paperLaw<Law>();
    neighbour::VerletList list(law.reach(), 0.3e-3);
    list.keepRollingTorques(Law::hasRolling);
    list.setThreads(threads);  // row blocks, each thread's forces on later rows through its spill
    list.build(loopGrains, box);
    ASSERT_EQ(list.threadCount(), threads);
    if (smallFraction > 0.0) {
        // The scan's lanes take 8 listed pairs at a time; where their rows are 8 grains or more
        // apart, it gathers the row grains instead of picking them from a few in a row: both ways are run.
        std::vector<std::int32_t> rows;  // the row grain of each listed pair (VerletList::rows in AVX-512 and AVX2 builds)
        for (std::size_t i = 0; i + 1 < list.offsets().size(); ++i) {
            rows.insert(rows.end(), static_cast<std::size_t>(list.offsets()[i + 1] - list.offsets()[i]),
                        static_cast<std::int32_t>(i));
        }
#ifdef DEM_PAIR_SCAN_ROWS
        EXPECT_EQ(rows, list.rows());
#else
        EXPECT_TRUE(list.rows().empty());
#endif
        int spread = 0;
        for (std::size_t k = 0; k + 8 <= rows.size(); k += 8) spread += rows[k + 7] - rows[k] >= 8 ? 1 : 0;
        ASSERT_GT(spread, 5);
        ASSERT_LT(spread, static_cast<int>(rows.size() / 8));
    }
    std::vector<typename Law::PairConstants> constants(list.pairCount());
    pairloop::fillPairConstants(law, list, loopGrains, constants, 0, loopGrains.size());
    Oracle<Law> oracle{law, {}, {}, {}};
    double const dt = 1e-6;  // long steps: springs grow past the cap, gaps open past the reach
    std::size_t contacts = 0, sliding = 0, bridgedApart = 0, rollingOnCap = 0, rollingBelowCap = 0;
    for (int e = 0; e < 30; ++e) {
        loopGrains.clearForces();
        oracleGrains.clearForces();
        auto const* const c = withConstants ? constants.data() : nullptr;
        if (loop == Loop::chosen) {
            pairloop::computePairForces(law, list, loopGrains, box, loopGrains.velocity, loopGrains.angularVelocity, dt,
                                         nullptr, c);
        } else {
            pairloop::detail::NearestImage const image = box.displacement();
            Index const n = loopGrains.size();
            pairloop::detail::Rows const rows{list, loopGrains, image, loopGrains.velocity, loopGrains.angularVelocity, dt,
                                               nullptr, 0, n, n, nullptr, nullptr};
            if (loop == Loop::batched) pairloop::detail::pairRowsBatched(law, rows, c);
            else pairloop::reference::pairRowsOnePass(law, rows, c);
        }
        oracle.evaluate(oracleGrains, box, dt);
        double const forceScale = oracleGrains.force.cwiseAbs().maxCoeff();
        double const torqueScale = oracleGrains.torque.cwiseAbs().maxCoeff();
        ASSERT_GT(forceScale, 0.0);
        EXPECT_LE((loopGrains.force - oracleGrains.force).cwiseAbs().maxCoeff(), 1e-12 * forceScale) << "evaluation " << e;
        EXPECT_LE((loopGrains.torque - oracleGrains.torque).cwiseAbs().maxCoeff(), 1e-12 * torqueScale) << "evaluation " << e;
        // Every listed pair's history as the oracle's; every unlisted pair idle there. Springs
        // to 1e-12 of the longest (a spring that has just formed is ~1e-20 m; fused multiply-adds,
        // -DDEM_NATIVE=ON, round it differently in the oracle's Eigen arithmetic).
        double springScale = 0.0;
        for (auto const& [key, o] : oracle.states) springScale = std::max(springScale, o.tangentialSpring.norm());
        // A Mindlin spring's stiffness goes as sqrt(h), and h is |r_ij| (within 4 ulps with
        // AVX-512's rsqrt-based root) less R_i + R_j, so a contact that has just formed carries
        // that root's error, relative to its small h, into its spring: Mindlin springs agree to
        // 1e-10 of the longest (1.4e-11 seen), the linear law's to 1e-12. A wrong factor or sign
        // would differ by the spring itself.
        double const springTolerance = std::is_same_v<decltype(law.normal), contact::HertzSpringDashpot> ? 1e-10 : 1e-12;
        std::size_t listedActive = 0;
        list.forEachPair([&](Index i, Index j, std::size_t k) {
            auto const& s = list.states()[k];
            auto const& o = oracle.states[{i, j}];
            EXPECT_EQ(s.contact, o.contact) << i << " " << j;
            EXPECT_EQ(s.bridge, o.bridge) << i << " " << j;
            EXPECT_LE((s.tangentialSpring - o.tangentialSpring).norm(), springTolerance * springScale);
            listedActive += s.active() ? 1 : 0;
            contacts += s.contact;
            if (s.contact != 0) {
                // On the cap: |f_t| = mu f_n, i.e. the spring was reset; count those.
                Eigen::Vector3d const d = box.minimumImage(loopGrains.position.col(i) - loopGrains.position.col(j));
                double const h = loopGrains.radius[i] + loopGrains.radius[j] - d.norm();
                double springForce = 0.0, normalForce = 0.0;
                if constexpr (std::is_same_v<decltype(law.normal), contact::HertzSpringDashpot>) {
                    auto const pc = law.pairConstants(loopGrains.radius[i], loopGrains.radius[j]);  // k_H, its damping, then k_t's
                    springForce = pc[2] * s.tangentialSpring.norm();  // the spring is the elastic force over 8 G* sqrt(R*)
                    normalForce = pc[0] * h * std::sqrt(h);
                } else {
                    springForce = law.tangential.stiffness * s.tangentialSpring.norm();
                    normalForce = law.normal.stiffness * h;
                }
                sliding += springForce > 0.9 * law.tangential.friction * normalForce ? 1 : 0;
            }
            if (s.bridge != 0 && s.contact == 0) ++bridgedApart;
            if constexpr (Law::hasRolling) {
                // The rolling torque as the oracle's, and within its cap mu_r R* f_contact.
                // The rolling torque of a pair in contact as the oracle's and within its cap mu_r R* f_contact
                // (this evaluation's contact force; count those on it); none on a bridged pair apart. A
                // pair that left the list's reach keeps what it had, unread (the contact flag says so).
                Eigen::Vector3d const& m = list.rollingTorques()[k];
                if (s.contact != 0) {
                    Eigen::Vector3d const expected = oracle.rolling[{i, j}];
                    EXPECT_LE((m - expected).norm(), 1e-10 * expected.norm())
                        << i << " " << j << ": " << m.transpose() << " against " << expected.transpose();
                    double const limit = law.rolling.friction *
                                         contact::reducedRadius(loopGrains.radius[i], loopGrains.radius[j]) *
                                         oracle.contactForce[{i, j}];
                    // The oracle's f_contact (k_n h - gamma_n dg/dt, which cancels where a contact opens) is the
                    // loop's to about 1e-11 (seen), so the cap holds to 1e-10 here; the law's own cap, exact to
                    // rounding, is tested on one pair (RollingResistanceTest).
                    EXPECT_LE(m.norm(), limit * (1.0 + 1e-10)) << i << " " << j << ": |M| / cap - 1 = " << m.norm() / limit - 1.0;
                    (m.norm() > limit * (1.0 - 1e-9) ? rollingOnCap : rollingBelowCap) += 1;
                } else if (s.active()) {
                    EXPECT_EQ(m.norm(), 0.0) << "a bridged pair apart keeps no rolling torque " << i << " " << j;
                }
            }
        });
        std::size_t oracleActive = 0;
        for (auto const& [key, s] : oracle.states) oracleActive += s.active() ? 1 : 0;
        EXPECT_EQ(listedActive, oracleActive) << "an unlisted pair interacts in the oracle";
        // Move the grains a little (the same in both), so that contacts change.
        for (Index i = 0; i < loopGrains.size(); ++i) {
            if (loopGrains.fixed[static_cast<std::size_t>(i)] != 0) continue;
            loopGrains.position.col(i) += dt * loopGrains.velocity.col(i);
            oracleGrains.position.col(i) = loopGrains.position.col(i);
        }
    }
    // The cases were exercised: contacts, sliding ones, and (wet) bridges held apart.
    EXPECT_GT(contacts, 100u);
    EXPECT_GT(sliding, 10u);
    if constexpr (Law::hasCohesion) {
        EXPECT_GT(bridgedApart, 10u);
    }
    if constexpr (Law::hasRolling) {
        std::printf("[ measured ] rolling torques: %zu evaluations on the cap, %zu below it\n", rollingOnCap, rollingBelowCap);
        EXPECT_GT(rollingOnCap, 10u);
        EXPECT_GT(rollingBelowCap, 10u);
    }
}

TEST(PairLoopOracle, DryBatchedLoopMatchesOnePairAtATime) { compareWithOracle<contact::DryContact>(false, 3); }
TEST(PairLoopOracle, WetLoopMatchesOnePairAtATime) { compareWithOracle<contact::WetContact>(false, 4); }
TEST(PairLoopOracle, WetLoopWithPairConstantsMatchesOnePairAtATime) { compareWithOracle<contact::WetContact>(true, 5); }
TEST(PairLoopOracle, CapillaryLoopMatchesOnePairAtATime) { compareWithOracle<contact::CapillaryContact>(true, 6); }
TEST(PairLoopOracle, WetLoopBatchedMatchesOnePairAtATime) { compareWithOracle<contact::WetContact>(true, 9, 1, Loop::batched); }
TEST(PairLoopOracle, WetLoopBatchedWithoutConstantsMatchesOnePairAtATime) {
    compareWithOracle<contact::WetContact>(false, 10, 1, Loop::batched);
}
TEST(PairLoopOracle, CapillaryLoopBatchedMatchesOnePairAtATime) { compareWithOracle<contact::CapillaryContact>(true, 11, 1, Loop::batched); }
TEST(PairLoopOracle, WetLoopOnePairAtATimeMatchesOnePairAtATime) { compareWithOracle<contact::WetContact>(true, 12, 1, Loop::onePass); }
TEST(PairLoopOracle, DryLoopOnASparseSceneMatchesOnePairAtATime) {
    compareWithOracle<contact::DryContact>(false, 13, 1, Loop::chosen, 0.5);
}
TEST(PairLoopOracle, WetLoopOnASparseSceneMatchesOnePairAtATime) {
    compareWithOracle<contact::WetContact>(true, 14, 1, Loop::batched, 0.5);
}
TEST(PairLoopOracle, DryBatchedLoopOnThreeThreadsMatchesOnePairAtATime) { compareWithOracle<contact::DryContact>(false, 7, 3); }
TEST(PairLoopOracle, WetLoopOnThreeThreadsMatchesOnePairAtATime) { compareWithOracle<contact::WetContact>(true, 8, 3); }
TEST(PairLoopOracle, HertzMindlinLoopMatchesOnePairAtATime) { compareWithOracle<contact::HertzMindlinContact>(true, 15); }
TEST(PairLoopOracle, HertzMindlinLoopWithoutConstantsMatchesOnePairAtATime) {
    compareWithOracle<contact::HertzMindlinContact>(false, 16, 1, Loop::batched);
}
TEST(PairLoopOracle, WetHertzMindlinLoopOnThreeThreadsMatchesOnePairAtATime) { compareWithOracle<HertzMindlinWet>(true, 17, 3); }
TEST(PairLoopOracle, WillettLoopMatchesOnePairAtATime) { compareWithOracle<WillettWet>(true, 18); }
TEST(PairLoopOracle, WillettLoopBatchedWithoutConstantsMatchesOnePairAtATime) { compareWithOracle<WillettWet>(false, 19, 1, Loop::batched); }
TEST(PairLoopOracle, RollingLoopMatchesOnePairAtATime) { compareWithOracle<RollingDry>(false, 20); }
TEST(PairLoopOracle, RollingLoopOnePairAtATimeMatchesOnePairAtATime) { compareWithOracle<RollingDry>(false, 21, 1, Loop::onePass); }
TEST(PairLoopOracle, WetRollingLoopOnThreeThreadsMatchesOnePairAtATime) { compareWithOracle<RollingWet>(true, 22, 3); }
TEST(PairLoopOracle, RollingHertzMindlinLoopMatchesOnePairAtATime) { compareWithOracle<RollingHertzMindlin>(true, 23); }

#ifdef DEM_PAIR_SCAN_AVX2
// The AVX2 scan's compression (no compressing store there): for each of the 16 masks of 4 lanes,
// the table's permutes bring the chosen lanes' doubles and 32-bit words to the front in order,
// as the scan applies them.
TEST(PairLoopOracle, AvxTwoScanCompressesTheChosenLanesInOrder) {
    auto const& table = simd::compressPermutes;
    for (int m = 0; m < 16; ++m) {
        std::vector<int> chosen;
        for (int l = 0; l < 4; ++l) {
            if ((m >> l & 1) != 0) chosen.push_back(l);
        }
        __m256d const doubles = _mm256_setr_pd(10.5, 11.5, 12.5, 13.5);
        __m256i const words = _mm256_setr_epi32(20, 21, 22, 23, -1, -1, -1, -1);
        alignas(32) double d[4];
        alignas(32) std::int32_t w[8];
        _mm256_store_pd(d, _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(
                               _mm256_castpd_si256(doubles), _mm256_load_si256(reinterpret_cast<__m256i const*>(table.doubles[m])))));
        _mm256_store_si256(reinterpret_cast<__m256i*>(w),
                           _mm256_permutevar8x32_epi32(words, _mm256_load_si256(reinterpret_cast<__m256i const*>(table.words[m]))));
        for (std::size_t a = 0; a < chosen.size(); ++a) {
            EXPECT_EQ(d[a], 10.5 + chosen[a]) << "mask " << m << ", entry " << a;
            EXPECT_EQ(w[a], 20 + chosen[a]) << "mask " << m << ", entry " << a;
        }
    }
}
#endif

}  // namespace
