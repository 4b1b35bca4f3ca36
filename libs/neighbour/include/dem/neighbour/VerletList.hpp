#pragma once
/// \file VerletList.hpp
/// A half Verlet list with a skin, in compressed rows: grain i's partners j > i (by index) within
/// R_i + R_j + reach + skin, where reach is how far beyond contact the law acts (d_rupt of a live
/// bridge). Pairs of two fixed grains are never listed. It is rebuilt when the largest displacement
/// since the last build exceeds half the skin. Each listed pair carries its contact::PairState; on a
/// rebuild the state of every active pair is carried over by the pair's grain ids, so history
/// survives rebuilds and reordering. A listed pair's tangential spring is seen from its row grain
/// i; where the pair comes back the other way round (j before i) its spring changes sign.

#include "dem/contact/PairState.hpp"
#include "dem/core/Box.hpp"
#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/neighbour/CellList.hpp"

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

class VerletList {
public:
    /// reach: the law's range beyond contact [m]; skin: the list's margin [m] (> 0).
    VerletList(double reach, double skin);

    double reach() const { return reach_; }
    double skin() const { return skin_; }

    /// Rebuild from the current positions, carrying over the state of active pairs.
    void build(ParticleArrays const& p, Box const& box);

    /// True when some grain moved more than skin/2 since the last build (or none was made).
    bool needsRebuild(ParticleArrays const& p, Box const& box) const;

    /// Restart: the pair states (springs, bridges) of contacts.vtp, used by the next build. Each
    /// spring is seen from the pair's first grain ids[0], as activePairs writes it.
    void seedHistory(ContactArrays const& contacts);

    /// Row i: partners neighbours()[offsets()[i] .. offsets()[i+1]), states() alongside.
    std::vector<std::int32_t> const& offsets() const { return offsets_; }
    std::vector<std::int32_t> const& neighbours() const { return neighbours_; }
    std::vector<contact::PairState>& states() { return states_; }
    std::vector<contact::PairState> const& states() const { return states_; }
    std::size_t pairCount() const { return neighbours_.size(); }
    long long buildCount() const { return builds_; }

    /// Bytes held besides the rows and states (reference positions, ids, cells), for the benchmarks.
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
    std::vector<contact::PairState> states_;
    Eigen::Matrix3Xd referencePosition_;
    std::vector<GrainId> builtIds_;  // ids at the last build, for carrying state over
    std::unordered_map<PairKey, contact::PairState, PairKeyHash> seeded_;
    long long builds_ = 0;
};

}  // namespace dem::neighbour
