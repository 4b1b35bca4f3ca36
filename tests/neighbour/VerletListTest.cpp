// The Verlet list against a brute-force N^2 oracle with periodic images (docs/developer/testing.md,
// "Oracles and invariances"), its rebuild criterion, and the carry-over of pair state (springs, bridges) by
// grain id across rebuilds, reordering and restarts (docs/physics.md 7.3 items 4-5).

#include "dem/contact/Laws.hpp"
#include "dem/pairloop/PairLoop.hpp"
#include "dem/neighbour/VerletList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace {

using namespace dem;
using neighbour::VerletList;
using Eigen::Vector3d;

// docs/physics.md 1: d = 0.8 and 1.6 mm; docs/physics.md 0: d_rupt = 0.1 <d> = 0.1067 mm;
// docs/physics.md 7.3 item 4: skin 0.05 mm.
constexpr double smallRadius = 0.4e-3, largeRadius = 0.8e-3;
constexpr double reach = 0.1067e-3, skin = 0.05e-3;
constexpr double cellSize = 2 * largeRadius + reach + skin;  // the list's cell size

using IdPair = std::pair<GrainId, GrainId>;

IdPair key(GrainId a, GrainId b) { return {std::min(a, b), std::max(a, b)}; }

/// A box periodic in x and y with periods of cellsX and cellsY list cells (0: open).
Box periodicBox(double cellsX, double cellsY) {
    Box box;
    box.periodX = cellsX * cellSize;
    box.periodY = cellsY * cellSize;
    return box;
}

/// n bidisperse grains at random in [0, Lx) x [0, Ly) x [0, Lz), a fraction of them fixed, with
/// shuffled ids unrelated to the index.
ParticleArrays randomGrains(int n, double lx, double ly, double lz, double fixedFraction, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ParticleArrays p;
    p.resize(n);
    std::vector<GrainId> ids(static_cast<std::size_t>(n));
    std::iota(ids.begin(), ids.end(), GrainId{100});
    std::shuffle(ids.begin(), ids.end(), rng);
    for (Index i = 0; i < n; ++i) {
        p.id[static_cast<std::size_t>(i)] = ids[static_cast<std::size_t>(i)] * 3;
        p.radius[i] = u(rng) < 0.5 ? smallRadius : largeRadius;
        p.position.col(i) << lx * u(rng), ly * u(rng), lz * u(rng);
        p.fixed[static_cast<std::size_t>(i)] = u(rng) < fixedFraction ? 1 : 0;
    }
    p.setDensity(2600.0);
    return p;
}

/// Every pair not both fixed whose nearest-image distance is below R_i + R_j + skin, or below
/// R_i + R_j + reach + skin where a bridge joins it.
std::set<IdPair> oracle(ParticleArrays const& p, Box const& box, std::set<IdPair> const& bridged = {}) {
    std::set<IdPair> pairs;
    for (Index i = 0; i < p.size(); ++i) {
        for (Index j = i + 1; j < p.size(); ++j) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0 && p.fixed[static_cast<std::size_t>(j)] != 0) continue;
            auto const ids = key(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]);
            double const cutoff = p.radius[i] + p.radius[j] + skin + (bridged.count(ids) != 0 ? reach : 0.0);
            if (box.minimumImage(p.position.col(i) - p.position.col(j)).norm() < cutoff) pairs.insert(ids);
        }
    }
    return pairs;
}

/// The listed pairs; fails on a duplicate, a row partner j <= i or a fixed-fixed pair.
std::set<IdPair> listed(VerletList const& list, ParticleArrays const& p) {
    std::set<IdPair> pairs;
    EXPECT_EQ(list.offsets().size(), static_cast<std::size_t>(p.size()) + 1);
    list.forEachPair([&](Index i, Index j, std::size_t) {
        EXPECT_GT(j, i) << "a half list holds each pair in the row of its lower index";
        EXPECT_FALSE(p.fixed[static_cast<std::size_t>(i)] != 0 && p.fixed[static_cast<std::size_t>(j)] != 0)
            << "fixed-fixed pair listed";
        bool const inserted = pairs.insert(key(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)])).second;
        EXPECT_TRUE(inserted) << "pair " << p.id[static_cast<std::size_t>(i)] << "-" << p.id[static_cast<std::size_t>(j)]
                              << " listed twice";
    });
    return pairs;
}

struct BoxCase {
    char const* name;
    double cellsX, cellsY;  ///< period in units of the cell size (0: open)
    int grains;
};

TEST(VerletList, MatchesTheBruteForceOracleWithPeriodicImages) {
    // Several box sizes, including 3 and 4 cells wide and periods of 2 and 1 cells, where the
    // 27-cell stencil wraps onto itself: every pair within the cutoff exactly once, nothing else.
    BoxCase const cases[] = {
        {"10 x 8 cells", 10.3, 8.6, 500}, {"3 x 4 cells", 3.2, 4.1, 150}, {"4 x 3 cells", 4.05, 3.01, 150},
        {"2 x 1 cells", 2.5, 1.4, 60},    {"1 x 1 cell", 1.2, 1.05, 30},  {"periodic x only", 3.3, 0.0, 120},
        {"open", 0.0, 0.0, 200},
    };
    std::mt19937 rng(20240611);
    for (auto const& c : cases) {
        for (int trial = 0; trial < 3; ++trial) {
            Box const box = periodicBox(c.cellsX, c.cellsY);
            double const lx = c.cellsX > 0 ? box.periodX : 6e-3, ly = c.cellsY > 0 ? box.periodY : 7e-3;
            auto p = randomGrains(c.grains, lx, ly, 6e-3, 0.3, rng);
            VerletList list(reach, skin);
            list.build(p, box);
            auto const expected = oracle(p, box);
            auto const got = listed(list, p);
            EXPECT_EQ(got, expected) << c.name << " trial " << trial;
            EXPECT_EQ(list.pairCount(), expected.size()) << c.name;
            EXPECT_GT(expected.size(), 10u) << c.name << ": the scene must have pairs";
        }
    }
}

TEST(VerletList, BridgedPairsAreListedOutToTheReach) {
    // Bridges seeded (as from a restart) on every other pair with a gap below 2 (reach + skin):
    // those within reach + skin are listed, those beyond are not, and so are unbridged pairs
    // beyond the skin; the bridges reach the listed pairs' states.
    std::mt19937 rng(20261214);
    Box const box = periodicBox(6.2, 5.3);
    auto p = randomGrains(400, box.periodX, box.periodY, 6e-3, 0.2, rng);
    std::set<IdPair> bridged;
    ContactArrays seeds;
    std::size_t shell = 0, beyond = 0;
    for (Index i = 0; i < p.size(); ++i) {
        for (Index j = i + 1; j < p.size(); ++j) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0 && p.fixed[static_cast<std::size_t>(j)] != 0) continue;
            double const gap = box.minimumImage(p.position.col(i) - p.position.col(j)).norm() - p.radius[i] - p.radius[j];
            if (gap >= 2 * (reach + skin) || (i + j) % 2 != 0) continue;
            bridged.insert(key(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]));
            shell += gap > skin && gap < reach + skin ? 1 : 0;
            beyond += gap > reach + skin ? 1 : 0;
        }
    }
    seeds.resize(static_cast<Index>(bridged.size()));
    Index c = 0;
    for (auto const& [a, b] : bridged) {
        seeds.ids[static_cast<std::size_t>(c)] = {a, b};
        seeds.tangentialSpring.col(c).setZero();
        seeds.bridge[static_cast<std::size_t>(c)] = 1;
        ++c;
    }
    ASSERT_GT(shell, 10u) << "bridged pairs between the skin and reach + skin";
    ASSERT_GT(beyond, 10u) << "bridged pairs beyond reach + skin";
    VerletList list(reach, skin);
    list.seedHistory(seeds);
    list.build(p, box);
    auto const expected = oracle(p, box, bridged);
    EXPECT_EQ(listed(list, p), expected);
    EXPECT_GT(expected.size(), oracle(p, box).size()) << "the bridges lengthen the list";
    std::size_t bridges = 0;
    list.forEachPair([&](Index i, Index j, std::size_t k) {
        auto const ids = key(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]);
        EXPECT_EQ(list.states()[k].bridge, bridged.count(ids)) << ids.first << "-" << ids.second;
        bridges += list.states()[k].bridge;
    });
    EXPECT_EQ(bridges, bridged.size() - beyond) << "every bridge within reach + skin carried over";
}

TEST(VerletList, UnwrappedGrainsArePairedByTheirNearestImage) {
    // The build takes the nearest image by compare and subtract while the grains span less than
    // 1.5 periods, and by Box::minimumImage beyond: grains moved out of the box by whole periods
    // (within 1.5 periods; then some by -2 and +3 periods) are listed as the wrapped ones are.
    std::mt19937 rng(20261214);
    Box const box = periodicBox(4.05, 3.3);
    auto const wrapped = randomGrains(150, box.periodX, box.periodY, 6e-3, 0.3, rng);
    VerletList reference(reach, skin);
    reference.build(wrapped, box);
    auto const expected = listed(reference, wrapped);
    ASSERT_EQ(expected, oracle(wrapped, box));
    for (int far = 0; far < 2; ++far) {
        auto p = wrapped;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.position(0, i) < 0.2 * box.periodX) p.position(0, i) += box.periodX;
            if (p.position(1, i) > 0.7 * box.periodY) p.position(1, i) -= box.periodY;
            if (far == 1 && i % 7 == 0) p.position(0, i) -= 2 * box.periodX;
            if (far == 1 && i % 11 == 0) p.position(1, i) += 3 * box.periodY;
        }
        VerletList list(reach, skin);
        list.build(p, box);
        EXPECT_EQ(listed(list, p), expected) << (far ? "beyond 1.5 periods" : "within 1.5 periods");
    }
}

TEST(VerletList, GrainsAcrossThePeriodicSeamArePaired) {
    // Two grains on either side of the seam in x and in y: nearest images 0.03 mm apart (within the skin).
    Box const box = periodicBox(5, 4);
    ParticleArrays p;
    p.resize(3);
    p.id = {7, 3, 5};
    p.radius.setConstant(smallRadius);
    p.position.col(0) << 0.05e-3, 0.05e-3, 1e-3;
    p.position.col(1) << box.periodX - 0.78e-3, 0.1e-3, 1e-3;
    p.position.col(2) << 0.1e-3, box.periodY - 0.78e-3, 1e-3;
    p.setDensity(2600.0);
    VerletList list(reach, skin);
    list.build(p, box);
    EXPECT_EQ(listed(list, p), (std::set<IdPair>{key(7, 3), key(7, 5)}));
}

TEST(VerletList, NeedsRebuildExactlyWhenAGrainMovedMoreThanHalfTheSkin) {
    std::mt19937 rng(7);
    Box const box = periodicBox(4, 4);
    auto p = randomGrains(80, box.periodX, box.periodY, 5e-3, 0.2, rng);
    VerletList list(reach, skin);
    EXPECT_TRUE(list.needsRebuild(p, box)) << "before the first build";
    list.build(p, box);
    EXPECT_FALSE(list.needsRebuild(p, box));
    Vector3d const direction = Vector3d(0.3, -0.8, 0.5).normalized();
    Vector3d const start = p.position.col(17);
    for (double fraction : {0.1, 0.3, 0.49, 0.499}) {
        p.position.col(17) = start + fraction * skin * direction;
        EXPECT_FALSE(list.needsRebuild(p, box)) << fraction;
    }
    for (double fraction : {0.501, 0.51, 1.0, 3.0}) {
        p.position.col(17) = start + fraction * skin * direction;
        EXPECT_TRUE(list.needsRebuild(p, box)) << fraction;
    }
    p.position.col(17) = start;  // the reference is the last build, not the last check
    EXPECT_FALSE(list.needsRebuild(p, box));
    // Wrapping through the periodic seam is no displacement: a grain at x = 0.1 skin moved by
    // -0.3 skin and wrapped to the far side has moved 0.3 skin.
    p.position(0, 3) = 0.1 * skin;
    list.build(p, box);
    p.position(0, 3) = box.wrap(Vector3d(-0.2 * skin, p.position(1, 3), p.position(2, 3))).x();
    EXPECT_GT(p.position(0, 3), box.periodX - skin);
    EXPECT_FALSE(list.needsRebuild(p, box));
    p.position(0, 3) = box.wrap(Vector3d(-0.45 * skin, p.position(1, 3), p.position(2, 3))).x();
    EXPECT_TRUE(list.needsRebuild(p, box));
}

// -----------------------------------------------------------------------------------------------
// Pair state. The tangential spring of a pair is a vector seen from one of its grains: seen from
// the other one it is the opposite (the relative tangential velocity changes sign with the order
// of the pair, and f_t on j = -f_t on i), so a spring carried to a list that holds the pair the
// other way round must change sign. The bridge and contact flags do not depend on the order.

/// A recognisable state for the pair of ids (lo, hi), its spring seen from the lower id.
contact::PairState stateOf(IdPair const& k) {
    contact::PairState s;
    s.tangentialSpring << 1e-9 * static_cast<double>(k.first), -2e-10 * static_cast<double>(k.second),
        3e-11 * static_cast<double>(k.first + k.second);
    s.bridge = (k.first + k.second) % 2 == 0 ? 1 : 0;
    s.contact = 1;
    return s;
}

/// The state as the list should hold it in the row of grain idI.
contact::PairState asSeenFrom(GrainId idI, GrainId idJ) {
    auto s = stateOf(key(idI, idJ));
    if (idI > idJ) s.tangentialSpring = -s.tangentialSpring;
    return s;
}

void assignStates(VerletList& list, ParticleArrays const& p) {
    list.forEachPair([&](Index i, Index j, std::size_t k) {
        list.states()[k] = asSeenFrom(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]);
    });
}

/// Every listed pair that was in `carried` holds its state, oriented by its row; the others are fresh.
void expectStates(VerletList const& list, ParticleArrays const& p, std::set<IdPair> const& carried, char const* when) {
    int checked = 0, flipped = 0;
    list.forEachPair([&](Index i, Index j, std::size_t k) {
        GrainId const a = p.id[static_cast<std::size_t>(i)], b = p.id[static_cast<std::size_t>(j)];
        auto const& s = list.states()[k];
        if (carried.count(key(a, b)) != 0) {
            auto const expected = asSeenFrom(a, b);
            EXPECT_EQ(s.tangentialSpring, expected.tangentialSpring) << when << ": pair " << a << "-" << b;
            EXPECT_EQ(s.bridge, expected.bridge) << when;
            EXPECT_EQ(s.contact, expected.contact) << when;
            ++checked;
            flipped += a > b ? 1 : 0;
        } else {
            EXPECT_FALSE(s.active()) << when << ": a new pair starts without history";
        }
    });
    EXPECT_GT(checked, 20) << when;
    EXPECT_GT(flipped, 0) << when << ": some pairs must be held from their higher id";
}

TEST(VerletList, PairStateCarriedOverByGrainIdAcrossRebuildAndReorder) {
    std::mt19937 rng(11);
    Box const box = periodicBox(5, 4);
    auto p = randomGrains(200, box.periodX, box.periodY, 5e-3, 0.2, rng);
    VerletList list(reach, skin);
    list.build(p, box);
    assignStates(list, p);
    auto const before = listed(list, p);

    // Small moves and a rebuild: pairs that stay listed keep their state.
    std::normal_distribution<double> jitter(0.0, 0.2 * skin);
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
        p.position.col(i) = box.wrap(p.position.col(i) + Vector3d(jitter(rng), jitter(rng), jitter(rng)));
    }
    list.build(p, box);
    expectStates(list, p, before, "after a rebuild");

    // A reorder of the particle arrays (then a rebuild): the state follows the grain ids.
    std::vector<Index> order(static_cast<std::size_t>(p.size()));
    std::iota(order.begin(), order.end(), Index{0});
    std::shuffle(order.begin(), order.end(), rng);
    auto const stillListed = listed(list, p);
    std::set<IdPair> withHistory;  // listed before and after the moves: those that hold a state
    std::set_intersection(before.begin(), before.end(), stillListed.begin(), stillListed.end(),
                          std::inserter(withHistory, withHistory.begin()));
    p.reorder(order);
    list.build(p, box);
    expectStates(list, p, withHistory, "after a reorder");
    EXPECT_EQ(listed(list, p), stillListed);
}

TEST(VerletList, SortAndBuildCarriesTheStatesAndTheListIsTheSameOnAnyNumberOfThreads) {
    // sortAndBuild carries the states over through its permutation (no map by ids), and the
    // rows are listed in blocks, one per thread, joined in order: the same list, partners and
    // states on 1, 2 and 3 threads, before and after the sort.
    std::mt19937 rng(12);
    Box const box = periodicBox(9, 8);
    auto const start = randomGrains(900, box.periodX, box.periodY, 5e-3, 0.2, rng);
    std::normal_distribution<double> jitter(0.0, 0.2 * skin);
    std::vector<Vector3d> moves;
    for (Index i = 0; i < start.size(); ++i) moves.emplace_back(jitter(rng), jitter(rng), jitter(rng));
    struct Lists {
        std::vector<std::int32_t> offsets, neighbours;
        std::vector<contact::PairState> states;
    };
    auto const snapshot = [](VerletList const& l) { return Lists{l.offsets(), l.neighbours(), l.states()}; };
    std::vector<Lists> built, sorted;
    for (int threads : {1, 2, 3}) {
        auto p = start;
        VerletList list(reach, skin);
        list.setThreads(threads);
        list.build(p, box);
        built.push_back(snapshot(list));
        assignStates(list, p);
        auto const before = listed(list, p);
        std::set<IdPair> bridged;
        list.forEachPair([&](Index i, Index j, std::size_t k) {
            if (list.states()[k].bridge != 0) bridged.insert(key(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]));
        });
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] == 0) p.position.col(i) = box.wrap(p.position.col(i) + moves[static_cast<std::size_t>(i)]);
        }
        std::vector<Index> order;
        list.sortAndBuild(p, box, order);
        sorted.push_back(snapshot(list));
        auto const after = listed(list, p);
        EXPECT_FALSE(bridged.empty());
        EXPECT_EQ(after, oracle(p, box, bridged)) << threads << " threads: the bridged pairs out to the reach";
        std::set<IdPair> withHistory;
        std::set_intersection(before.begin(), before.end(), after.begin(), after.end(), std::inserter(withHistory, withHistory.begin()));
        expectStates(list, p, withHistory, threads == 1 ? "sorted, 1 thread" : "sorted, several threads");
        EXPECT_NE(std::vector<Index>(order.begin(), order.begin() + 50), [] {
            std::vector<Index> identity(50);
            std::iota(identity.begin(), identity.end(), Index{0});
            return identity;
        }()) << "the sort must move grains";
    }
    for (std::size_t t = 1; t < built.size(); ++t) {
        EXPECT_EQ(built[t].offsets, built[0].offsets) << t + 1 << " threads";
        EXPECT_EQ(built[t].neighbours, built[0].neighbours) << t + 1 << " threads";
        EXPECT_EQ(sorted[t].offsets, sorted[0].offsets) << t + 1 << " threads, sorted";
        EXPECT_EQ(sorted[t].neighbours, sorted[0].neighbours) << t + 1 << " threads, sorted";
        ASSERT_EQ(sorted[t].states.size(), sorted[0].states.size());
        for (std::size_t k = 0; k < sorted[0].states.size(); ++k) {
            EXPECT_EQ(sorted[t].states[k].tangentialSpring, sorted[0].states[k].tangentialSpring) << k;
            EXPECT_EQ(sorted[t].states[k].bridge, sorted[0].states[k].bridge) << k;
            EXPECT_EQ(sorted[t].states[k].contact, sorted[0].states[k].contact) << k;
        }
    }
}

TEST(VerletList, SeededHistoryFollowsTheIdsOfEachContact) {
    // A restart gives pairs as (ids[0], ids[1]) with the spring seen from ids[0] (the order
    // activePairs writes: row grain first). The list may hold the pair either way round.
    std::mt19937 rng(5);
    Box const box = periodicBox(4, 4);
    auto p = randomGrains(150, box.periodX, box.periodY, 5e-3, 0.2, rng);
    VerletList probe(reach, skin);
    probe.build(p, box);
    auto const pairs = listed(probe, p);
    ContactArrays history;
    history.resize(static_cast<Index>(pairs.size()));
    Index c = 0;
    for (auto const& k : pairs) {
        bool const reversed = c % 2 == 1;  // half of them given from the higher id
        GrainId const first = reversed ? k.second : k.first, second = reversed ? k.first : k.second;
        auto const s = asSeenFrom(first, second);
        history.ids[static_cast<std::size_t>(c)] = {first, second};
        history.tangentialSpring.col(c) = s.tangentialSpring;
        history.bridge[static_cast<std::size_t>(c)] = s.bridge;
        ++c;
    }
    VerletList list(reach, skin);
    list.seedHistory(history);
    list.build(p, box);
    expectStates(list, p, pairs, "after seeding");

    // Round trip through activePairs (what a write step puts in contacts.vtp) into a reordered copy.
    ContactArrays const written = pairloop::activePairs(list, p, nullptr);
    EXPECT_EQ(written.size(), static_cast<Index>(pairs.size()));
    std::vector<Index> order(static_cast<std::size_t>(p.size()));
    std::iota(order.rbegin(), order.rend(), Index{0});  // reversed: every pair changes orientation
    p.reorder(order);
    VerletList restarted(reach, skin);
    restarted.seedHistory(written);
    restarted.build(p, box);
    expectStates(restarted, p, pairs, "after a restart into reversed arrays");
}

// -----------------------------------------------------------------------------------------------
// The pair loop's handling of the bridge state (docs/physics.md 3, "Bridge state").

TEST(PairLoop, BridgeStateThroughTheListedPair) {
    contact::WetContact law{};
    law.normal = {1e6, 0.5};
    law.tangential = {8e5, 0.5, 0.4};
    law.cohesion.kappa = 0.1254;
    law.cohesion.bridgeVolume = 1.214e-12;
    law.cohesion.ruptureDistance = contact::RichefeuCapillary::ruptureDistanceOf(1.214e-12, 0.0);
    law.viscous = {0.2, 1.07e-6};
    double const dRupt = law.reach();
    ParticleArrays p;
    p.resize(2);
    p.id = {1, 2};
    p.radius.setConstant(smallRadius);
    p.setDensity(2600.0);
    Box box;
    VerletList list(law.reach(), skin);
    p.position.col(1) << 2 * smallRadius + 0.5 * skin, 0, 0;
    list.build(p, box);  // listed, and kept at every gap below: the grains are placed without a build
    ASSERT_EQ(list.pairCount(), 1u);
    auto place = [&](double gap) {
        p.position.col(0).setZero();
        p.position.col(1) << 2 * smallRadius + gap, 0, 0;
        p.clearForces();
        return pairloop::computePairForces(law, list, p, box, p.velocity, p.angularVelocity, 1.2e-7);
    };
    place(0.5 * dRupt);
    EXPECT_EQ(p.force.norm(), 0.0) << "no bridge without a prior contact";
    EXPECT_EQ(list.bridgeCount(), 0u);
    place(-1e-9);
    EXPECT_EQ(list.bridgeCount(), 1u);
    EXPECT_EQ(list.contactCount(), 1u);
    place(0.9 * dRupt);
    EXPECT_EQ(list.bridgeCount(), 1u);
    EXPECT_EQ(list.contactCount(), 0u);
    EXPECT_GT(p.force(0, 0), 0.0) << "i (on the left) pulled towards j (+x)";
    EXPECT_EQ(p.force(0, 0), -p.force(0, 1));
    place(1.001 * dRupt);
    EXPECT_EQ(list.bridgeCount(), 0u) << "broken beyond d_rupt";
    EXPECT_EQ(p.force.norm(), 0.0);
    place(0.5 * dRupt);
    EXPECT_EQ(p.force.norm(), 0.0) << "not re-formed without contact";
}

}  // namespace
