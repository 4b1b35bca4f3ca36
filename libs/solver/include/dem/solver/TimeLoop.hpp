#pragma once
/// \file TimeLoop.hpp
/// The time step as a short list of named, timed phases (docs/developer/step.md; LAMMPS
/// Verlet::run):
///   firstHalf -> wrap -> rebuildIfNeeded -> computeForces -> secondHalf -> observe
/// (firstHalf, wrap, the dashpot velocities and the cleared accumulators are one pass over the
/// grains, VelocityVerlet::beginStep; gravity and secondHalf another, endStep. Where nothing looks
/// at the grains in between (run, advanceSteps), a step's end and the next step's beginStep are
/// done grain by grain behind the pair loop, as each grain's forces become final.)
/// The loop knows no file format: frames, energy samples and progress go to callbacks.

#include "dem/core/SampleMeans.hpp"
#include "dem/pairloop/PairLoop.hpp"
#include "dem/neighbour/VerletList.hpp"
#include "dem/solver/Domain.hpp"
#include "dem/solver/RunControl.hpp"
#include "dem/solver/Scene.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dem::solver {

/// A run that broke: NaN, an overlap beyond the limit, a runaway speed. The message says what,
/// where (grain ids, time, step) and what to change.
class NumericalFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Frame {
    ParticleArrays const& particles;
    Eigen::Matrix3Xd const& contactForce;  ///< the pair (and wall) forces on each grain, gravity excluded [N]
    ContactArrays const& contacts;
    Box const& box;
    double time;
    Index step;
    double originTime;
    Index originStep;
    /// Where the pairs' grains are looked up, where not all are in `particles` (a subdomain's own
    /// grains, its pairs reaching ghosts); null: `particles`.
    ParticleArrays const* pairEnds = nullptr;
};

struct EnergySample {
    double time;
    Index step;
    double kineticEnergy;     ///< translational, sum over mobile grains [J]
    double rotationalEnergy;  ///< [J]
    double normalizedKE;      ///< mean translational KE per mobile grain / (<m> g <d> / 2)
    std::size_t contacts;
    std::size_t bridges;
};

struct Progress {
    double time;
    Index step;
    Index endStep;
    double normalizedKE;
    std::size_t contacts;
    std::size_t bridges;
    double overlapOverMinDiameter;  ///< largest overlap / d_min
    double wallSeconds;
    double particleStepsPerSecond;  ///< mobile grains x steps / wall seconds, since the start
    double secondsLeft;
};

struct Observers {
    std::function<void(Frame const&)> write;
    std::function<void(EnergySample const&)> energy;
    std::function<void(Progress const&)> progress;
    /// Asked at every energy sample: true ends the run after one more step (which is written).
    std::function<bool(EnergySample const&)> stopWhen;
};

/// No walls: the flow has none (the rough base is made of fixed grains). A wall type adds its
/// forces after the pair forces (apply) and moves at the end of each step (move).
struct NoWalls {
    static constexpr bool active = false;
    void apply(ParticleArrays&, Eigen::Matrix3Xd const&, double) {}
    void move(double) {}
};

/// Wall time per phase [s].
struct PhaseTimes {
    static constexpr std::array<char const*, 5> names{"integrate", "neighbour", "forces", "observe", "checks"};
    std::array<double, 5> seconds{};
};

template <class Law, class Walls = NoWalls>
class TimeLoop {
public:
    enum Phase { integratePhase, neighbourPhase, forcesPhase, observePhase, checksPhase };

    TimeLoop(Law const& law, RunControl const& control, Scene& scene, Walls walls = {})
        : TimeLoop(law, control, scene, nullptr, std::move(walls)) {}

    /// One subdomain of a parallel run: `scene` holds the subdomain's own grains and the history
    /// of the pairs it owns; the ghosts come from `domain`, which outlives the loop.
    TimeLoop(Law const& law, RunControl const& control, Scene& scene, Domain& domain, Walls walls = {})
        : TimeLoop(law, control, scene, &domain, std::move(walls)) {}

private:
    TimeLoop(Law const& law, RunControl const& control, Scene& scene, Domain* domain, Walls walls)
        : law_(law), control_(control), scene_(scene), list_(law.reach(), control.skin), walls_(std::move(walls)),
          domain_(domain != nullptr && domain->exchanges() ? domain : nullptr), collective_(domain) {
        integrator_.dampingVelocity = control.dampingVelocity;
        auto& p = scene_.particles;
        if (p.size() == 0 && collective_ == nullptr) throw std::invalid_argument("TimeLoop: no grains");
        if (!(control.deltaT > 0.0)) throw std::invalid_argument("TimeLoop: deltaT must be > 0");
        if (!(control.skin > 0.0)) throw std::invalid_argument("TimeLoop: skin must be > 0");
        computeScales();
        list_.keepRollingTorques(Law::hasRolling);
        if (domain_ != nullptr) {
            // The ghosts and the history of the pairs they form, as the files left them (no grain
            // changes owner before the first step's rebuild, where an uninterrupted run has its own).
            std::vector<neighbour::PairHistory> history = neighbour::VerletList::historyOf(scene_.history, Law::hasCohesion);
            domain_->redistribute(p, dampingVelocity_, dampingAngularVelocity_, history, false);
            list_.replaceHistory(history);
        } else {
            list_.seedHistory(scene_.history, Law::hasCohesion);
        }
        list_.build(p, scene_.box);
        if (domain_ != nullptr) domain_->indexGhosts(p);
        if (!scene_.hasForces) {
            // A fresh start: F_0 from the initial state, the dashpots seeing the initial velocities;
            // the pair history is left as it was (this evaluation is not a step).
            auto const history = list_.states();
            auto const rolling = list_.rollingTorques();
            p.clearForces();
            refreshPairConstants();
            stats_ = pairloop::computePairForces(law_, list_, p, scene_.box, p.velocity, p.angularVelocity, control_.deltaT,
                                                  nullptr, pairConstantsData());
            if constexpr (Walls::active) walls_.apply(p, p.velocity, control_.deltaT);
            list_.states() = history;
            list_.rollingTorques() = rolling;
        }
        // The stored forces are the contact forces; gravity is added here exactly as in a step,
        // so a restart reconstructs F_n bit for bit.
        scene_.gravity.apply(p);
        scene_.hasForces = true;
        rebuildNext_ = true;  // the first step rebuilds, exactly as after a write
    }

public:
    Index step() const { return scene_.step; }
    double time() const { return scene_.timeAt(scene_.step, control_.deltaT); }
    neighbour::VerletList const& neighbours() const { return list_; }
    PhaseTimes const& phaseTimes() const { return times_; }
    Walls& walls() { return walls_; }
    Walls const& walls() const { return walls_; }
    neighbour::PairLoopStatistics const& lastStatistics() const { return stats_; }
    double meanMass() const { return meanMass_; }
    double meanDiameter() const { return meanDiameter_; }

    /// Sort the grains in space at every list rebuild (off by default): cache locality for large
    /// scenes and small spill blocks for the threads. The grains keep their ids but change index,
    /// so a caller that holds indices across a run must map them by id. The order is a function of
    /// the positions and ids only, and a restart rebuilds at the same steps, so restarts stay exact.
    void sortGrainsInSpace(bool on) { spatialSort_ = on; }
    /// Threads of the pair loop and the integration from the next rebuild on: n > 0 exactly n, 0 automatic
    /// (OMP_NUM_THREADS above 8,192 listed pairs, else one).
    void setThreads(int n) { list_.setThreads(n); }

    /// Bytes of the loop's own work arrays and the list's (not the particle arrays, not the rows
    /// and states), for the benchmarks' memory per grain.
    std::size_t workspaceBytes() const {
        return static_cast<std::size_t>(contactForce_.size() + dampingVelocity_.size() + dampingAngularVelocity_.size()) *
                   sizeof(double) +
               pairConstants_.capacity() * sizeof(typename Law::PairConstants) + list_.workspaceBytes();
    }

    /// One step: the named phases, with per-pair forces kept when `record` is given.
    void advance(pairloop::PairForceRecord* record = nullptr) { advanceOne(record, true); }

    /// `count` steps, the same bits as `count` calls of advance(): the end of each step but the
    /// last (gravity and the second half kick) goes into the first pass of the next, one pass
    /// over the grains instead of two, since nothing looks at the grains in between.
    /// `afterEach()` is called after every step: it may look at the neighbour list and the
    /// statistics, not at the grains (whose step may not have ended yet).
    template <class AfterEach = void (*)()>
    void advanceSteps(Index count, AfterEach&& afterEach = [] {}) {
        for (Index k = 0; k < count; ++k) {
            advanceOne(nullptr, k + 1 == count);
            afterEach();
        }
    }

private:
    /// One step. Unless `finish` (or the state checks, or moving walls) asks for the step's end
    /// at once, each grain's end of this step and first pass of the next (beginStep with the
    /// last step's gravity: the same bits) are done behind the pair loop as soon as its forces
    /// are final (computePairForces' trailing pass), while the grain is still in the cache,
    /// instead of in passes of their own over every grain.
    void advanceOne(pairloop::PairForceRecord* record, bool finish) {
        auto& p = scene_.particles;
        double const dt = control_.deltaT;
        // The step's end joins the next step's first pass behind the pair loop unless something
        // may look at the grains first: the caller, the state checks, or moving walls.
        bool const checkDue = control_.checkEvery > 0 && (scene_.step + 1) % control_.checkEvery == 0;
        bool const trail = !finish && !checkDue && !Walls::active && record == nullptr;
        if (begun_) {
            begun_ = false;  // the last step's pair loop began this one
        } else {
            beginStep();
        }
        timed(neighbourPhase, [&] { rebuildIfNeeded(); });
        timed(forcesPhase, [&] { computeForces(record, trail); });
        if (trail) {
            begun_ = true;
        } else {
            timed(integratePhase, [&] {
                forEachBlock([&](Index, Index begin, Index end) {
                    integrator_.endStep(p, dt, scene_.gravity.acceleration, begin, end);  // gravity, then secondHalf
                });
                if constexpr (Walls::active) walls_.move(dt);
            });
        }
        ++scene_.step;
        timed(checksPhase, [&] {
            // A failing overlap check throws with the grains partly in the next step (trailing):
            // nothing is written after a NumericalFailure.
            checked([&] {
                checkOverlap();
                if (checkDue) checkState();
            });
            if (checkDue) checkEnergy();
        });
    }

    /// The rebuild check that rides on a first pass: each block's (or trailing slot's) largest
    /// displacement reset, and the list's reference positions where they fit the grains (else null).
    double const* startDisplacements() {
        blockDisplacement_.assign(std::max<std::size_t>(1, list_.partition().size()), {});
        auto const& reference = list_.referencePositions();
        return reference.cols() == scene_.particles.size() ? reference.data() : nullptr;
    }

    /// A step's first pass over every grain (where the last step did not do it behind its pair loop).
    void beginStep() {
        auto& p = scene_.particles;
        double const dt = control_.deltaT;
        timed(integratePhase, [&] {
            // firstHalf, wrap, the dashpots' velocities and cleared accumulators: one pass.
            if (dampingVelocity_.cols() != p.size()) {
                dampingVelocity_.resize(3, p.size());
                dampingAngularVelocity_.resize(3, p.size());
            }
            // The list's rebuild check rides along: each block's largest displacement since the build.
            double const* const r = startDisplacements();
            forEachBlock([&](Index block, Index begin, Index end) {
                blockDisplacement_[static_cast<std::size_t>(block)].squared = integrator_.beginStep(
                    p, dt, scene_.box, dampingVelocity_, dampingAngularVelocity_, begin, end, r, nullptr);
            });
        });
    }

public:
    /// Whether step s is on the write schedule (RunControl::writeEvery, writeTimeInterval): with a
    /// time interval I, s is the step nearest k I for k = round(t(s) / I).
    bool isWriteStep(Index s) const {
        double const interval = control_.writeTimeInterval, dt = control_.deltaT;
        if (interval > 0.0) {
            double const k = std::round(scene_.timeAt(s, dt) / interval);
            return scene_.originStep + std::llround((k * interval - scene_.originTime) / dt) == s;
        }
        return control_.writeEvery > 0 && s % control_.writeEvery == 0;
    }

    /// Run to control.endStep, calling the observers.
    void run(Observers const& observers, bool sampleAtStart = false) {
        auto const start = std::chrono::steady_clock::now();
        Index const firstStep = scene_.step;
        if (sampleAtStart && observers.energy) observers.energy(energySample());
        auto lastProgress = start;
        pairloop::PairForceRecord record;
        while (scene_.step < control_.endStep) {
            Index const next = scene_.step + 1;
            bool const writeNow = static_cast<bool>(observers.write) && (isWriteStep(next) || next == control_.endStep);
            // Whether anything below looks at the grains after this step (else its end joins the next step's first pass).
            bool const energyNow = control_.energyEvery > 0 && next % control_.energyEvery == 0 && (observers.energy || observers.stopWhen);
            bool const progressNow = static_cast<bool>(observers.progress) && (next & 63) == 0;
            advanceOne(writeNow ? &record : nullptr, writeNow || energyNow || progressNow || next == control_.endStep);
            if (writeNow) {
                timed(observePhase, [&] {
                    checked([&] { checkState(); });  // never write a broken state,
                    checkEnergy();  // nor one that a runaway reached between two scheduled checks
                    if (domain_ != nullptr) domain_->addFixedGhostForces(scene_.particles, contactForce_, scene_.particles.torque);
                    ContactArrays const contacts = pairloop::activePairs(list_, scene_.particles, &record);
                    observers.write(Frame{scene_.particles, contactForce_, contacts, scene_.box, time(), scene_.step,
                                          scene_.originTime, scene_.originStep});
                });
                rebuildNext_ = true;  // a restart from this frame rebuilds here too: bit-identical
            }
            if (energyNow) {
                timed(observePhase, [&] {
                    auto const sample = energySample();
                    if (observers.energy) observers.energy(sample);
                    if (observers.stopWhen && scene_.step + 1 < control_.endStep && observers.stopWhen(sample)) {
                        control_.endStep = scene_.step + 1;
                    }
                });
            }
            if (progressNow || (observers.progress && scene_.step == control_.endStep)) {
                auto const now = std::chrono::steady_clock::now();
                bool due = std::chrono::duration<double>(now - lastProgress).count() >= control_.progressSeconds;
                if (collective_ != nullptr) due = collective_->fromRoot(due);  // rank 0's clock decides for all
                if (due || scene_.step == control_.endStep) {
                    lastProgress = now;
                    double const wall = std::chrono::duration<double>(now - start).count();
                    double const done = static_cast<double>(scene_.step - firstStep);
                    double const rate = wall > 0.0 ? done / wall : 0.0;
                    auto const e = energySample();
                    observers.progress(Progress{time(), scene_.step, control_.endStep, e.normalizedKE, e.contacts, e.bridges,
                                                stats_.largestOverlap / minDiameter_, wall,
                                                rate * static_cast<double>(mobile_),
                                                rate > 0.0 ? static_cast<double>(control_.endStep - scene_.step) / rate : 0.0});
                }
            }
        }
    }

    /// Over every subdomain in a parallel run (a collective call there).
    EnergySample energySample() const {
        auto const& p = scene_.particles;
        double translational = 0.0, rotational = 0.0;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            translational += 0.5 * p.mass[i] * p.velocity.col(i).squaredNorm();
            double const inertia = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
            rotational += 0.5 * inertia * p.angularVelocity.col(i).squaredNorm();
        }
        auto contacts = static_cast<double>(list_.contactCount()), bridges = static_cast<double>(list_.bridgeCount());
        if (domain_ != nullptr) {
            contacts = bridges = 0.0;
            list_.forEachPair([&](Index i, Index j, std::size_t k) {
                if (!ownsPair(p, i, j)) return;
                auto const& s = list_.states()[k];
                contacts += s.contact != 0 ? 1.0 : 0.0;
                bridges += s.bridge != 0 ? 1.0 : 0.0;
            });
        }
        if (collective_ != nullptr) {
            double sums[4] = {translational, rotational, contacts, bridges};
            collective_->sum(sums, 4);
            translational = sums[0];
            rotational = sums[1];
            contacts = sums[2];
            bridges = sums[3];
        }
        double const scale = 0.5 * meanMass_ * gravityScale_ * meanDiameter_;
        double const perGrain = mobile_ > 0 ? translational / static_cast<double>(mobile_) : 0.0;
        return {time(), scene_.step, translational, rotational, perGrain / scale, static_cast<std::size_t>(contacts),
                static_cast<std::size_t>(bridges)};
    }

private:
    template <class F>
    void timed(Phase phase, F&& f) {
        auto const t0 = std::chrono::steady_clock::now();
        f();
        times_.seconds[phase] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    /// f(block, begin, end) over the grains, cut as the pair loop's rows are (VerletList::partition):
    /// with several threads each takes its own block, so a thread integrates the grains whose
    /// forces it summed, and they stay in its cache. A per-grain pass gives the same bits on any cut.
    /// One block (0) over all grains when the partition does not fit them (before the first build).
    template <class F>
    void forEachBlock(F&& f) {
        auto const& blocks = list_.partition();
        Index const n = scene_.particles.size();
        int const threads = static_cast<int>(blocks.size());
        if (threads <= 1 || blocks.back().rowEnd != n) {
            f(Index{0}, Index{0}, n);
            return;
        }
#ifdef _OPENMP
#pragma omp parallel num_threads(threads)
        {
            // A team smaller than asked takes the blocks in turn (computePairForces does the same).
            for (int t = omp_get_thread_num(); t < threads; t += omp_get_num_threads()) {
                auto const& b = blocks[static_cast<std::size_t>(t)];
                f(Index{t}, b.rowBegin, b.rowEnd);
            }
        }
#else
        for (int t = 0; t < threads; ++t) {
            auto const& b = blocks[static_cast<std::size_t>(t)];
            f(Index{t}, b.rowBegin, b.rowEnd);
        }
#endif
    }

    void rebuildIfNeeded() {
        auto& p = scene_.particles;
        // The largest squared displacement of the step's first pass (0 before any: a first build).
        double largest = 0.0;
        for (auto const& d : blockDisplacement_) largest = std::max(largest, d.squared);
        bool const lost = std::any_of(blockDisplacement_.begin(), blockDisplacement_.end(),
                                      [](auto const& d) { return !std::isfinite(d.squared); });
        bool rebuild = rebuildNext_ || lost || list_.needsRebuildAfter(largest, p.size());
        if (domain_ != nullptr) {
            // One decision for every subdomain (the largest displacement over all), and a grain
            // lost on any of them stops them all.
            std::string failure;
            if (lost || !p.position.allFinite()) failure = failureOf([&] { checkState(); });
            rebuild = domain_->agree(failure, rebuild);
            auto& v = mutableDashpotVelocity();
            auto& w = mutableDashpotAngularVelocity();
            if (!rebuild) {
                domain_->updateGhosts(p.position, v, w);
                return;
            }
            std::vector<neighbour::PairHistory> history =
                list_.activeHistory(p, [&](Index i, Index j) { return ownsPair(p, i, j); });
            domain_->redistribute(p, dampingVelocity_, dampingAngularVelocity_, history, true);
            list_.replaceHistory(history);
        }
        if (rebuild) {
            // A grain thrown out of the finite range (an unstable step) stops the run here, with
            // its id, before the cell list is asked to place it.
            if (lost || !p.position.allFinite()) checkState();
            // Grains sorted in space at every rebuild (a function of positions and ids only, so a
            // restart, which rebuilds at the same steps, sorts the same way); the dashpot
            // velocities move with them.
            if (!spatialSort_) {
                list_.build(p, scene_.box);
            } else {
                list_.sortAndBuild(p, scene_.box, order_);
                if (integrator_.dampingVelocity == integrate::DampingVelocity::predicted) {
                    permute(dampingVelocity_);
                    permute(dampingAngularVelocity_);
                }
            }
            rebuildNext_ = false;
            if (domain_ != nullptr) domain_->indexGhosts(p);
        }
    }

    Eigen::Matrix3Xd& mutableDashpotVelocity() {
        return integrator_.dampingVelocity == integrate::DampingVelocity::predicted ? dampingVelocity_ : scene_.particles.velocity;
    }
    Eigen::Matrix3Xd& mutableDashpotAngularVelocity() {
        return integrator_.dampingVelocity == integrate::DampingVelocity::predicted ? dampingAngularVelocity_
                                                                                      : scene_.particles.angularVelocity;
    }

    /// The message of the NumericalFailure that f throws (empty: none).
    template <class F>
    static std::string failureOf(F&& f) {
        try {
            f();
        } catch (NumericalFailure const& failure) {
            return failure.what();
        }
        return {};
    }

    /// Runs the local checks f: in a parallel run every subdomain learns of a failure on any.
    template <class F>
    void checked(F&& f) {
        if (collective_ == nullptr) {
            f();
            return;
        }
        collective_->agree(failureOf(f), false);
    }


    void permute(Eigen::Matrix3Xd& m) {
        scratch_.resize(3, m.cols());
        for (std::size_t k = 0; k < order_.size(); ++k) scratch_.col(static_cast<Eigen::Index>(k)) = m.col(order_[k]);
        m.swap(scratch_);
    }

    Eigen::Matrix3Xd const& dashpotVelocity() const {
        return integrator_.dampingVelocity == integrate::DampingVelocity::predicted ? dampingVelocity_
                                                                                      : scene_.particles.velocity;
    }
    Eigen::Matrix3Xd const& dashpotAngularVelocity() const {
        return integrator_.dampingVelocity == integrate::DampingVelocity::predicted ? dampingAngularVelocity_
                                                                                      : scene_.particles.angularVelocity;
    }

    /// The pair forces; with `trail`, each grain's end of the step and the next step's first pass
    /// behind the pair loop (the rebuild check's displacements with them, per block).
    void computeForces(pairloop::PairForceRecord* record, bool trail = false) {
        auto& p = scene_.particles;
        // The accumulators were cleared and the dashpot velocities set by beginStep.
        refreshPairConstants();
        if (trail) {
            double const* const r = startDisplacements();
            double const dt = control_.deltaT;
            Eigen::Vector3d const* const gravity = &scene_.gravity.acceleration;
            auto next = pairloop::trailingPass([&, r, dt, gravity](int slot, Index begin, Index end) {
                double& largest = blockDisplacement_[static_cast<std::size_t>(slot)].squared;
                largest = std::max(largest, integrator_.beginStep(p, dt, scene_.box, dampingVelocity_, dampingAngularVelocity_, begin,
                                                                  end, r, gravity));
            });
            stats_ = pairloop::computePairForces(law_, list_, p, scene_.box, dashpotVelocity(), dashpotAngularVelocity(),
                                                  control_.deltaT, record, pairConstantsData(), next);
        } else {
            stats_ = pairloop::computePairForces(law_, list_, p, scene_.box, dashpotVelocity(), dashpotAngularVelocity(),
                                                  control_.deltaT, record, pairConstantsData());
        }
        if constexpr (Walls::active) walls_.apply(p, dashpotVelocity(), control_.deltaT);
        if (record != nullptr) contactForce_ = p.force;  // what particles.vtp stores as `force`; gravity comes in endStep
    }

    /// The law's per-pair constants (a function of the radii, such as the bridge's pull and decay
    /// rate), computed once per list build; a law without any keeps no array.
    void refreshPairConstants() {
        if constexpr (Law::constantColumns > 0) {
            if (constantsBuild_ == list_.buildCount()) return;
            pairConstants_.resize(list_.pairCount());
            forEachBlock([&](Index, Index begin, Index end) {
                pairloop::fillPairConstants(law_, list_, scene_.particles, pairConstants_, begin, end);
            });
            constantsBuild_ = list_.buildCount();
        }
    }
    typename Law::PairConstants const* pairConstantsData() const {
        if constexpr (Law::constantColumns > 0) return pairConstants_.data();
        else return nullptr;
    }

    std::string where() const {
        std::ostringstream s;
        s.precision(6);
        s << "at t = " << time() << " s (step " << scene_.step << ")";
        return s.str();
    }

    void checkOverlap() const {
        if (stats_.largestOverlapRatio <= control_.maxOverlapRatio) return;
        auto const& p = scene_.particles;
        std::ostringstream s;
        s.precision(3);
        s << "numerical failure " << where() << ": grains " << p.id[static_cast<std::size_t>(stats_.overlapI)] << " and "
          << p.id[static_cast<std::size_t>(stats_.overlapJ)] << " overlap by " << stats_.largestOverlapRatio
          << " of the smaller radius (" << limitText("maxOverlap", control_.maxOverlapRatio)
          << "). The contacts are too soft for the impact speeds or deltaT is beyond the stability limit:"
             " reduce deltaT in " << control_.settingsFile << ", or check kn and the initial overlaps";
        throw NumericalFailure(s.str());
    }

    /// "limit maxOverlap 0.05" where the limit is a keyword of the settings, else "limit 0.05".
    std::string limitText(char const* keyword, double value) const {
        std::ostringstream s;
        s << "limit " << (control_.limitsAreKeywords ? std::string(keyword) + " " : std::string()) << value;
        return s.str();
    }

    void checkState() const {
        auto const& p = scene_.particles;
        double fastest = 0.0;
        Index fastestGrain = -1;
        for (Index i = 0; i < p.size(); ++i) {
            if (!p.position.col(i).allFinite() || !p.velocity.col(i).allFinite() || !p.angularVelocity.col(i).allFinite()) {
                std::ostringstream s;
                s << "numerical failure " << where() << ": grain " << p.id[static_cast<std::size_t>(i)]
                  << " has a non-finite position or velocity (NaN or inf). The time step is beyond the stability"
                     " limit or a parameter is extreme: reduce deltaT in " << control_.settingsFile;
                throw NumericalFailure(s.str());
            }
            double const speed = p.velocity.col(i).norm();
            if (speed > fastest) {
                fastest = speed;
                fastestGrain = i;
            }
        }
        double const travel = fastest * control_.deltaT / minRadius_;
        if (travel > control_.maxStepTravel) {
            std::ostringstream s;
            s.precision(3);
            s << "numerical failure " << where() << ": grain " << p.id[static_cast<std::size_t>(fastestGrain)]
              << " runs away at " << fastest << " m/s, " << travel << " of the smallest radius per step ("
              << limitText("maxStepTravel", control_.maxStepTravel) << "). Energy is being created: reduce deltaT in "
              << control_.settingsFile;
            throw NumericalFailure(s.str());
        }
    }

    /// Runaway energy: the mechanical energy less the work of gravity, E = KE + KE_rot - W_g,
    /// never grows in a dissipative scene, except by the little that elastic and capillary energy
    /// release. W_g accumulates the power sum m g.v by the trapezoidal rule over the checks.
    /// A growth of E beyond maxEnergyGain x N <m> g <d> / 2 since its lowest value is a failure.
    void checkEnergy() {
        auto const& p = scene_.particles;
        double kinetic = 0.0, power = 0.0;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            double const inertia = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
            kinetic += 0.5 * p.mass[i] * p.velocity.col(i).squaredNorm() + 0.5 * inertia * p.angularVelocity.col(i).squaredNorm();
            power += p.mass[i] * scene_.gravity.acceleration.dot(p.velocity.col(i));
        }
        if (collective_ != nullptr) {
            double sums[2] = {kinetic, power};
            collective_->sum(sums, 2);
            kinetic = sums[0];
            power = sums[1];
        }
        if (energyChecks_ > 0) {
            gravityWork_ += 0.5 * (power + lastPower_) * static_cast<double>(scene_.step - lastEnergyStep_) * control_.deltaT;
        }
        lastPower_ = power;
        lastEnergyStep_ = scene_.step;
        double const mechanical = kinetic - gravityWork_;
        lowestMechanical_ = energyChecks_++ == 0 ? mechanical : std::min(lowestMechanical_, mechanical);
        double const unit = static_cast<double>(mobile_) * 0.5 * meanMass_ * gravityScale_ * meanDiameter_;
        double const created = (mechanical - lowestMechanical_) / unit;
        if (control_.maxEnergyGain > 0.0 && created > control_.maxEnergyGain) {
            std::ostringstream s;
            s.precision(3);
            s << "numerical failure " << where() << ": runaway energy: " << created
              << " N <m> g <d>/2 of kinetic energy created beyond the work of gravity ("
              << limitText("maxEnergyGain", control_.maxEnergyGain) << "). The integration is unstable: reduce deltaT in "
              << control_.settingsFile;
            throw NumericalFailure(s.str());
        }
    }

    void computeScales() {
        auto const& p = scene_.particles;
        if (collective_ != nullptr) {
            minRadius_ = collective_->minimum(p.size() > 0 ? p.radius.minCoeff() : HUGE_VAL);
            double count = static_cast<double>(p.mobileCount());
            collective_->sum(&count, 1);
            mobile_ = static_cast<Index>(count);
        } else {
            minRadius_ = p.radius.minCoeff();
            mobile_ = p.mobileCount();
        }
        minDiameter_ = 2.0 * minRadius_;
        // The means do not depend on the order of the grains (sampleMeans sums by id).
        SampleMeans const means = mobile_ == 0 ? SampleMeans{} : collective_ != nullptr ? collective_->sampleMeans(p) : sampleMeans(p);
        meanMass_ = means.meanMass;
        meanDiameter_ = means.meanDiameter;
        double const g = scene_.gravity.acceleration.norm();
        gravityScale_ = g > 0.0 ? g : 9.81;  // the energy unit of a scene without gravity uses standard g
    }

    Law law_;
    RunControl control_;
    Scene& scene_;
    neighbour::VerletList list_;
    Walls walls_;
    Domain* domain_ = nullptr;      ///< the subdomains' exchange; null where there is one subdomain
    Domain* collective_ = nullptr;  ///< sums and agreements over the subdomains (a parallel run, even on one)
    Eigen::Matrix3Xd contactForce_;
    integrate::VelocityVerlet integrator_;
    Eigen::Matrix3Xd dampingVelocity_;
    Eigen::Matrix3Xd dampingAngularVelocity_;
    Eigen::Matrix3Xd scratch_;
    /// Each block's (or trailing slot's) largest squared displacement since the build (beginStep),
    /// on a cache line of its own: the threads update theirs at every run of grains behind the
    /// pair loop.
    struct alignas(64) Displacement {
        double squared = 0.0;
    };
    std::vector<Displacement> blockDisplacement_;
    std::vector<Index> order_;
    std::vector<typename Law::PairConstants> pairConstants_;
    long long constantsBuild_ = -1;
    neighbour::PairLoopStatistics stats_;
    PhaseTimes times_;
    bool rebuildNext_ = true;
    bool spatialSort_ = false;
    bool begun_ = false;  ///< the last step's pair loop ended it and began this one (trailing pass)
    Index mobile_ = 0;
    long long energyChecks_ = 0;
    Index lastEnergyStep_ = 0;
    double lastPower_ = 0.0, gravityWork_ = 0.0, lowestMechanical_ = 0.0;
    double minRadius_ = 0.0, minDiameter_ = 0.0, meanMass_ = 0.0, meanDiameter_ = 0.0, gravityScale_ = 9.81;
};

}  // namespace dem::solver
