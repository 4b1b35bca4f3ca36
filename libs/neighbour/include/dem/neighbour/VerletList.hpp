#pragma once
/// \file VerletList.hpp
/// A half Verlet list with a skin, in compressed rows: grain i's partners j > i (by index) within
/// R_i + R_j + skin, and those joined by a bridge within R_i + R_j + reach + skin, where reach is
/// how far beyond contact the law acts (d_rupt of a live bridge). A bridge forms only at contact,
/// which a pair beyond R_i + R_j + skin cannot reach before the next build; leaving out the
/// unbridged pairs between the two distances cut the wet flow's list by a sixth (4.71 to 3.95
/// pairs per grain). Pairs of two fixed grains are never listed. It is rebuilt when the largest displacement
/// since the last build exceeds half the skin. Each listed pair carries its contact::PairState; on a
/// rebuild the state of every active pair is carried over by the pair's grain ids, so history
/// survives rebuilds and reordering. A listed pair's tangential spring is seen from its row grain
/// i; where the pair comes back the other way round (j before i) its spring changes sign. For a
/// law with rolling resistance the list keeps each pair's rolling torque alongside its state
/// (keepRollingTorques), carried over and turned round the same way.

#include "dem/contact/PairState.hpp"
#include "dem/core/Box.hpp"
#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/neighbour/CellList.hpp"
#include "dem/simd/InstructionSet.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dem::neighbour {

/// Order-independent key of a pair of grain ids.
struct PairKey {
    GrainId lo;
    GrainId hi;
    PairKey(GrainId a, GrainId b) : lo(a < b ? a : b), hi(a < b ? b : a) {}
    bool operator==(PairKey const&) const = default;
};

struct PairKeyHash {
    std::size_t operator()(PairKey const& k) const noexcept {
        auto const h = static_cast<std::uint64_t>(k.lo) * 0x9E3779B97F4A7C15ULL ^ (static_cast<std::uint64_t>(k.hi) + 0x7F4A7C15ULL);
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

/// A pair's history by the pair's grain ids, its spring and rolling torque seen from the lower
/// id: what a parallel run hands from one subdomain to another with the grains (solver::Domain).
struct PairHistory {
    PairKey key;
    contact::PairState state;
    Eigen::Vector3d rollingTorque = Eigen::Vector3d::Zero();  ///< a law with rolling resistance's, else zero [N m]
};

/// What one force evaluation saw, for the progress line and the failure checks.
struct PairLoopStatistics {
    double largestOverlap = 0.0;      ///< max h over the pairs in contact [m]
    double largestOverlapRatio = 0.0; ///< max h / min(R_i, R_j)
    Index overlapI = -1;              ///< the pair with the largest ratio (indices)
    Index overlapJ = -1;

    /// A pair (i, j) in contact with overlap h and smaller radius R_min. The ratio h / R_min is
    /// divided out only where it may be a new largest (a statistic: a tie to an ulp may go either
    /// way); one division per contact was measurable.
    void addOverlap(double h, double smallerRadius, Index i, Index j) {
        if (h > largestOverlapRatio * smallerRadius) {
            double const ratio = h / smallerRadius;
            if (ratio > largestOverlapRatio) {
                largestOverlapRatio = ratio;
                overlapI = i;
                overlapJ = j;
            }
        }
        largestOverlap = std::max(largestOverlap, h);
    }

    /// Fold in the statistics of rows that come later (the first largest ratio wins, as in one pass).
    void merge(PairLoopStatistics const& later) {
        if (later.largestOverlapRatio > largestOverlapRatio) {
            largestOverlapRatio = later.largestOverlapRatio;
            overlapI = later.overlapI;
            overlapJ = later.overlapJ;
        }
        largestOverlap = std::max(largestOverlap, later.largestOverlap);
    }
};

/// One thread's share of the pair loop: rows [rowBegin, rowEnd), and the forces and torques it
/// puts on grains rowEnd .. rowEnd + spill/3 - 1 (rows of later threads), added in afterwards.
struct RowBlock {
    Index rowBegin = 0;
    Index rowEnd = 0;
    std::vector<double> spillForce;
    std::vector<double> spillTorque;
    PairLoopStatistics statistics;
};

class VerletList {
public:
    /// A pair's state and rolling torque (the carry-over map's entries, seen from the lower id).
    struct Carried {
        contact::PairState state;
        Eigen::Vector3d rollingTorque = Eigen::Vector3d::Zero();
    };

    /// reach: the law's range beyond contact [m]; skin: the list's margin [m] (> 0).
    VerletList(double reach, double skin);

    double reach() const { return reach_; }
    double skin() const { return skin_; }

    /// Rebuild from the current positions and bridges, carrying over the state of active pairs.
    void build(ParticleArrays const& p, Box const& box);

    /// Sort the grains in space (by cell, then by id: a function of the positions and ids only),
    /// reorder p accordingly and rebuild. `order` receives the permutation applied (new k = old
    /// order[k]) so that the caller can move its own per-grain arrays with the grains.
    void sortAndBuild(ParticleArrays& p, Box const& box, std::vector<Index>& order);

    /// Threads for the pair loop: 0 (the default) takes OpenMP's maximum at each build, for lists of
    /// more than a few thousand pairs; n > 0 fixes it.
    void setThreads(int n) { requestedThreads_ = n; }
    int threadCount() const { return static_cast<int>(blocks_.size()); }
    std::vector<RowBlock>& partition() { return blocks_; }

    /// True when some grain moved more than skin/2 since the last build (or none was made).
    bool needsRebuild(ParticleArrays const& p, Box const& box) const;
    /// The same decision from the largest squared displacement since the build, where the
    /// caller measured it in a pass of its own (TimeLoop: in the integrator's first pass, each
    /// thread over its own grains). Box::displacement against referencePositions().
    bool needsRebuildAfter(double largestSquaredDisplacement, Index grains) const {
        return builds_ == 0 || referencePosition_.cols() != grains || largestSquaredDisplacement > rebuildLimit2();
    }
    /// The positions at the last build (empty before the first).
    Eigen::Matrix3Xd const& referencePositions() const { return referencePosition_; }

    /// Keep a rolling torque per listed pair beside its state (a law with rolling resistance:
    /// ContactLaw::hasRolling), carried over with it; none is kept otherwise.
    void keepRollingTorques(bool keep) {
        keepRolling_ = keep;
        rolling_.assign(keep ? states_.size() : 0, Eigen::Vector3d::Zero());
    }
    bool keepsRollingTorques() const { return keepRolling_; }
    /// The rolling torque on the row grain of each listed pair, alongside states() (empty unless
    /// kept); meaningful where the pair's state says it is in contact, zero elsewhere [N m].
    std::vector<Eigen::Vector3d>& rollingTorques() { return rolling_; }
    std::vector<Eigen::Vector3d> const& rollingTorques() const { return rolling_; }

    /// Restart: the pair states (springs, bridges) of contacts.vtp, used by the next build. Each
    /// spring is seen from the pair's first grain ids[0], as activePairs writes it.
    /// Without `bridges` (a dry law) the bridges are dropped: those of a wet history (a sample
    /// settled wet) would otherwise stay flagged on pairs that never leave contact.
    void seedHistory(ContactArrays const& contacts, bool bridges = true);
    /// The same states by grain ids, each spring seen from the lower id (what seedHistory seeds).
    static std::vector<PairHistory> historyOf(ContactArrays const& contacts, bool bridges = true);

    /// The next build takes its pair states from `history` alone, not from this list (a parallel
    /// run: the states of the pairs' owners, gathered from the subdomains).
    void replaceHistory(std::vector<PairHistory> const& history);
    /// The active pairs' states by grain ids, those for which keep(i, j) holds (i the row grain).
    template <class Keep>
    std::vector<PairHistory> activeHistory(ParticleArrays const& p, Keep&& keep) const {
        std::vector<PairHistory> out;
        forEachPair([&](Index i, Index j, std::size_t k) {
            auto const& s = states_[k];
            if (!s.active() || !keep(i, j)) return;
            GrainId const idI = p.id[static_cast<std::size_t>(i)], idJ = p.id[static_cast<std::size_t>(j)];
            PairHistory h{PairKey(idI, idJ), s, keepRolling_ ? rolling_[k] : Eigen::Vector3d::Zero()};
            if (idI > idJ) {
                h.state.tangentialSpring = -h.state.tangentialSpring;
                h.rollingTorque = -h.rollingTorque;
            }
            out.push_back(h);
        });
        return out;
    }

    /// Row i: partners neighbours()[offsets()[i] .. offsets()[i+1]), states() alongside.
    std::vector<std::int32_t> const& offsets() const { return offsets_; }
    std::vector<std::int32_t> const& neighbours() const { return neighbours_; }
    /// The row grain i of each listed pair, alongside neighbours(): for the pair loop's scan,
    /// which takes the pairs lanes at a time across rows (AVX-512 or AVX2). Empty in builds
    /// without such a scan (DEM_PAIR_SCAN_ROWS), which do not need it.
    std::vector<std::int32_t> const& rows() const { return rows_; }
    std::vector<contact::PairState>& states() { return states_; }
    std::vector<contact::PairState> const& states() const { return states_; }
    std::size_t pairCount() const { return neighbours_.size(); }

    /// Calls f(i, j, k) for every listed pair, row by row: i the row (the lower index), j the
    /// partner, k the pair's slot in neighbours() and states(). For the loops outside the step
    /// (checks, set-up, tests); the step's pair loops walk the rows themselves.
    template <class F>
    void forEachPair(F&& f) const {
        for (std::size_t i = 0; i + 1 < offsets_.size(); ++i) {
            for (auto k = static_cast<std::size_t>(offsets_[i]); k < static_cast<std::size_t>(offsets_[i + 1]); ++k) {
                f(static_cast<Index>(i), static_cast<Index>(neighbours_[k]), k);
            }
        }
    }
    long long buildCount() const { return builds_; }

    /// Bytes held besides the offsets, partners and states (each pair's row, reference positions,
    /// ids, cells), for the benchmarks.
    std::size_t workspaceBytes() const;

    /// Counts of pairs in contact and joined by a bridge, from the states.
    std::size_t contactCount() const;
    std::size_t bridgeCount() const;

private:
    double reach_;
    double skin_;
    CellList cells_;
    std::vector<std::int32_t> offsets_;
    std::vector<std::int32_t> neighbours_;
    std::vector<std::int32_t> rows_;
    std::vector<contact::PairState> states_;
    Eigen::Matrix3Xd referencePosition_;
    std::vector<GrainId> builtIds_;  // ids at the last build, for carrying state over
    std::vector<Eigen::Vector3d> rolling_;
    bool keepRolling_ = false;
    std::unordered_map<PairKey, Carried, PairKeyHash> seeded_;
    long long builds_ = 0;
    int requestedThreads_ = 0;
    std::vector<RowBlock> blocks_;
    std::vector<std::vector<std::int32_t>> rowScratch_;  ///< each build thread's partners, joined in order
    void buildFrom(ParticleArrays const& p, Box const& box, std::vector<Index> const* order);
    void partitionRows();
    /// A grain may move skin/2 between builds: the square of that.
    double rebuildLimit2() const { return 0.25 * skin_ * skin_; }
};

}  // namespace dem::neighbour
