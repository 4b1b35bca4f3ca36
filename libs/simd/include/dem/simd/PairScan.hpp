#pragma once
/// \file PairScan.hpp
/// What the vector scans of the pair loop share (PairScanAvx512.hpp, PairScanAvx2.hpp,
/// PairGathers.hpp): a pair state's flags as 8-byte words, the listed pairs a scan reads, the
/// release of pairs that stopped interacting, and the batches' advance. The pair loop
/// (libs/pairloop) passes its own types in: nothing here names a law, a list or a batch.

#include "dem/core/ParticleArrays.hpp"
#include "dem/simd/InstructionSet.hpp"

#include <cstddef>
#include <cstdint>

namespace dem::simd {

#ifdef DEM_PAIR_SCAN_ROWS
/// A pair state as 8-byte words, for the vector loads and gathers of the scans and gathers: the
/// tangential spring in the first three, the bridge and contact flags sharing one word, read as
/// one. State: the pair loop's pair state (contact::PairState).
template <class State>
struct StateWords {
    static_assert(sizeof(State) % 8 == 0 && offsetof(State, bridge) / 8 == offsetof(State, contact) / 8);
    static_assert(offsetof(State, tangentialSpring) == 0);
    static constexpr int perState = static_cast<int>(sizeof(State) / 8);
    static constexpr int flagWord = static_cast<int>(offsetof(State, bridge) / 8);
    static constexpr long long bridgeBits = 0xffLL << (8 * (offsetof(State, bridge) % 8));
    static constexpr long long contactBits = 0xffLL << (8 * (offsetof(State, contact) % 8));
};

/// What a vector scan reads of the list: the states, partners and row grains of its listed
/// pairs [begin, end).
template <class State>
struct ListedPairs {
    State* states;
    std::int32_t const* partners;
    std::int32_t const* rowOf;
    std::int32_t begin, end;
};

/// The pairs of a vector scan's lanes `released` (bits from the lane of list entry k0 on), which
/// no longer interact with a spring or bridge left, let go of them (rare).
template <class Law, class State>
void releaseLanes(State* states, std::int32_t k0, unsigned released) {
    while (released != 0) [[unlikely]] {
        Law::release(states[k0 + __builtin_ctz(released)]);
        released &= released - 1;
    }
}

/// A batch that got `added` pairs at its end: evaluated once it has no room for `lanes` more (a
/// vector scan's group), then `after()`.
template <int lanes, class Candidates, class EvaluateBatch, class After>
void advanceBatch(Candidates& t, int& size, int added, EvaluateBatch&& evaluateBatch, After&& after) {
    size += added;
    if (size > Candidates::capacity - lanes) {
        t.size = size;
        evaluateBatch();
        size = 0;
        after();
    }
}
#endif

}  // namespace dem::simd
