#include "dem/neighbour/VerletList.hpp"

#include <algorithm>
#include <array>
#include <optional>

#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdexcept>

namespace dem::neighbour {

namespace {
/// The tangential spring and the rolling torque are vectors seen from the pair's first grain (the
/// row grain i): seen from the other grain they are the opposite, since v_t, f_t and w_i - w_j
/// change sign with the order of the pair. The carry-over map keeps every state as seen from the
/// lower id; this turns a state seen from idI (paired with idJ) into that form and back (the
/// operation is its own inverse).
VerletList::Carried fromLowerId(VerletList::Carried s, GrainId idI, GrainId idJ) {
    if (idI > idJ) {
        s.state.tangentialSpring = -s.state.tangentialSpring;
        s.rollingTorque = -s.rollingTorque;
    }
    return s;
}
}  // namespace

VerletList::VerletList(double reach, double skin) : reach_(reach), skin_(skin) {
    if (!(skin > 0.0)) throw std::invalid_argument("VerletList: the skin must be > 0");
    if (!(reach >= 0.0)) throw std::invalid_argument("VerletList: the reach must be >= 0");
}

std::vector<PairHistory> VerletList::historyOf(ContactArrays const& contacts, bool bridges) {
    std::vector<PairHistory> out;
    out.reserve(static_cast<std::size_t>(contacts.size()));
    for (Index k = 0; k < contacts.size(); ++k) {
        auto const& ids = contacts.ids[static_cast<std::size_t>(k)];
        contact::PairState s;
        s.tangentialSpring = contacts.tangentialSpring.col(k);
        s.bridge = bridges ? contacts.bridge[static_cast<std::size_t>(k)] : 0;
        Eigen::Vector3d const rolling = contacts.rolling ? Eigen::Vector3d(contacts.rollingTorque.col(k)) : Eigen::Vector3d::Zero();
        s.contact = s.tangentialSpring.squaredNorm() > 0.0 || rolling.squaredNorm() > 0.0 ? 1 : 0;
        auto const c = fromLowerId({s, rolling}, ids[0], ids[1]);  // given as seen from ids[0]
        out.push_back({PairKey(ids[0], ids[1]), c.state, c.rollingTorque});
    }
    return out;
}

void VerletList::seedHistory(ContactArrays const& contacts, bool bridges) {
    for (auto const& h : historyOf(contacts, bridges)) seeded_[h.key] = {h.state, h.rollingTorque};
}

void VerletList::replaceHistory(std::vector<PairHistory> const& history) {
    offsets_.clear();
    neighbours_.clear();
    states_.clear();
    rolling_.clear();
    builtIds_.clear();
    seeded_.clear();
    for (auto const& h : history) seeded_[h.key] = {h.state, h.rollingTorque};  // seen from the lower id, as the map keeps them
}

void VerletList::build(ParticleArrays const& p, Box const& box) { buildFrom(p, box, nullptr); }

void VerletList::buildFrom(ParticleArrays const& p, Box const& box, std::vector<Index> const* order) {
    Index const n = p.size();
    // The old list, by the grains' indices before this build: the new grain k was old grain
    // order[k] (sortAndBuild) or k. Its states carry over directly when the grains are the same
    // ones; else (a restart's seeds, grains added or removed) through the map by grain ids.
    std::vector<std::int32_t> oldOffsets = std::move(offsets_), oldNeighbours = std::move(neighbours_);
    std::vector<contact::PairState> oldStates = std::move(states_);
    std::vector<Eigen::Vector3d> oldRolling = std::move(rolling_);
    offsets_ = {};
    neighbours_ = {};
    states_ = {};
    rolling_ = {};
    auto const rollingAt = [&](std::size_t k) { return keepRolling_ && k < oldRolling.size() ? oldRolling[k] : Eigen::Vector3d::Zero(); };
    bool direct = seeded_.empty() && static_cast<Index>(builtIds_.size()) == n && static_cast<Index>(oldOffsets.size()) == n + 1;
    for (Index k = 0; direct && k < n; ++k) {
        direct = builtIds_[static_cast<std::size_t>(order != nullptr ? (*order)[static_cast<std::size_t>(k)] : k)] ==
                 p.id[static_cast<std::size_t>(k)];
    }
    if (!direct) {
        for (std::size_t i = 0; i + 1 < oldOffsets.size(); ++i) {
            for (auto k = oldOffsets[i]; k < oldOffsets[i + 1]; ++k) {
                auto const& s = oldStates[static_cast<std::size_t>(k)];
                if (!s.active()) continue;
                GrainId const idI = builtIds_[i], idJ = builtIds_[static_cast<std::size_t>(oldNeighbours[static_cast<std::size_t>(k)])];
                seeded_[PairKey(idI, idJ)] = fromLowerId(Carried{s, rollingAt(static_cast<std::size_t>(k))}, idI, idJ);
            }
        }
    }
    // The state an active pair (i, j) had before this build, seen from i; nullopt for none.
    auto const carried = [&](Index i, Index j) -> std::optional<Carried> {
        if (direct) {
            Index const a = order != nullptr ? (*order)[static_cast<std::size_t>(i)] : i;
            Index const b = order != nullptr ? (*order)[static_cast<std::size_t>(j)] : j;
            Index const row = std::min(a, b);
            auto const first = oldNeighbours.begin() + oldOffsets[static_cast<std::size_t>(row)];
            auto const last = oldNeighbours.begin() + oldOffsets[static_cast<std::size_t>(row) + 1];
            auto const at = std::lower_bound(first, last, static_cast<std::int32_t>(std::max(a, b)));
            if (at == last || *at != std::max(a, b)) return std::nullopt;
            auto const k = static_cast<std::size_t>(at - oldNeighbours.begin());
            if (!oldStates[k].active()) return std::nullopt;
            return fromLowerId({oldStates[k], rollingAt(k)}, a, b);  // turned round where the old row grain is j
        }
        if (seeded_.empty()) return std::nullopt;
        GrainId const idI = p.id[static_cast<std::size_t>(i)], idJ = p.id[static_cast<std::size_t>(j)];
        auto const it = seeded_.find(PairKey(idI, idJ));
        if (it == seeded_.end()) return std::nullopt;
        return fromLowerId(it->second, idI, idJ);
    };

    double const maxRadius = n > 0 ? p.radius.maxCoeff() : 0.0;
    double const cellSize = 2.0 * maxRadius + reach_ + skin_;
    cells_.build(p, box, cellSize);
    // The nearest image by compare and subtract (Box::displacement), equal to Box::minimumImage
    // without its divisions while no two grains are 1.5 periods apart: so for wrapped grains (the
    // time loop wraps them every step); others take minimumImage.
    auto const image = box.displacement();
    bool compact = true;
    if (n > 0) {
        Eigen::Vector3d const span = p.position.rowwise().maxCoeff() - p.position.rowwise().minCoeff();
        compact = (!box.periodicX() || span.x() < 1.5 * box.periodX) && (!box.periodicY() || span.y() < 1.5 * box.periodY);
    }

    // Rows [begin, end) into `out`, row lengths into offsets_[i + 1]; partners unsorted.
    auto const listRows = [&](Index begin, Index end, std::vector<std::int32_t>& out) {
        out.clear();
        std::array<int, 27> stencil{};
        int stencilCell = -1, count = 0;
        auto const& start = cells_.cellStart();
        auto const& grains = cells_.cellGrains();
        double const* const x = p.position.data();
        for (Index i = begin; i < end; ++i) {
            double const ri = p.radius[i];
            bool const fixedI = p.fixed[static_cast<std::size_t>(i)] != 0;
            // Grains sorted in space come cell by cell: the stencil of the last cell serves again.
            if (int const c = cells_.cellOf(i); c != stencilCell) {
                count = cells_.neighbourCells(c, stencil);
                stencilCell = c;
            }
            auto const rowStart = out.size();
            for (int s = 0; s < count; ++s) {
                auto const c = static_cast<std::size_t>(stencil[static_cast<std::size_t>(s)]);
                // A cell lists its grains in increasing index: from its last down to the first j <= i
                // (for grains sorted in space, whole cells before i's are passed over).
                for (auto q = start[c + 1] - 1; q >= start[c]; --q) {
                    auto const j = grains[static_cast<std::size_t>(q)];
                    if (j <= i) break;
                    if (fixedI && p.fixed[static_cast<std::size_t>(j)] != 0) continue;  // base-base pairs never evaluated
                    // Within R_i + R_j + skin, or a bridge joins the pair and it is within reach more.
                    double const near = ri + p.radius[j] + skin_, far = near + reach_;
                    double const d2 = compact ? image.squared(x + 3 * i, x + 3 * static_cast<Index>(j))
                                              : box.minimumImage(p.position.col(i) - p.position.col(j)).squaredNorm();
                    bool listed = d2 < near * near;
                    if (!listed && d2 < far * far) {
                        auto const s0 = carried(i, j);
                        listed = s0 && s0->state.bridge != 0;
                    }
                    if (listed) out.push_back(j);
                }
            }
            offsets_[static_cast<std::size_t>(i) + 1] = static_cast<std::int32_t>(out.size() - rowStart);
        }
    };
    // Rows [begin, end) after offsets_ holds their starts: partners in increasing index (so the
    // list depends only on the positions and bridges), their row grains, the carried states.
    auto const finishRows = [&](Index begin, Index end) {
        for (Index i = begin; i < end; ++i) {
            auto const b = offsets_[static_cast<std::size_t>(i)], e = offsets_[static_cast<std::size_t>(i) + 1];
            std::sort(neighbours_.begin() + b, neighbours_.begin() + e);
#ifdef DEM_PAIR_SCAN_ROWS
            std::fill(rows_.begin() + b, rows_.begin() + e, static_cast<std::int32_t>(i));
#endif
            for (auto k = b; k < e; ++k) {
                if (auto const s = carried(i, neighbours_[static_cast<std::size_t>(k)])) {
                    states_[static_cast<std::size_t>(k)] = s->state;
                    if (keepRolling_) rolling_[static_cast<std::size_t>(k)] = s->rollingTorque;
                }
            }
        }
    };

    // Each thread lists a contiguous block of rows on its own; the blocks are joined in order,
    // so the list is the same on any number of threads.
    // As many as the pair loop: those asked for, else the count of the last partition.
#ifdef _OPENMP
    int const threads = requestedThreads_ > 0 ? requestedThreads_ : std::max(1, threadCount());
#else
    int const threads = 1;
#endif
    rowScratch_.resize(static_cast<std::size_t>(threads));
    offsets_.assign(static_cast<std::size_t>(n) + 1, 0);
    auto const blockBegin = [&](int t) { return n * t / threads; };
    auto const join = [&] {
        for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) offsets_[i + 1] += offsets_[i];
        neighbours_.resize(static_cast<std::size_t>(offsets_.back()));
        states_.assign(neighbours_.size(), contact::PairState{});
        if (keepRolling_) rolling_.assign(neighbours_.size(), Eigen::Vector3d::Zero());
#ifdef DEM_PAIR_SCAN_ROWS
        rows_.resize(neighbours_.size());
#else
        rows_.clear();
#endif
    };
    auto const place = [&](int t) {
        auto const& mine = rowScratch_[static_cast<std::size_t>(t)];
        std::copy(mine.begin(), mine.end(), neighbours_.begin() + offsets_[static_cast<std::size_t>(blockBegin(t))]);
    };
#ifdef _OPENMP
    if (threads > 1) {
#pragma omp parallel num_threads(threads)
        {
            int const team = omp_get_num_threads();
            for (int t = omp_get_thread_num(); t < threads; t += team) listRows(blockBegin(t), blockBegin(t + 1), rowScratch_[static_cast<std::size_t>(t)]);
#pragma omp barrier
#pragma omp single
            join();
            for (int t = omp_get_thread_num(); t < threads; t += team) {
                place(t);
                finishRows(blockBegin(t), blockBegin(t + 1));
            }
        }
    } else
#endif
    {
        for (int t = 0; t < threads; ++t) listRows(blockBegin(t), blockBegin(t + 1), rowScratch_[static_cast<std::size_t>(t)]);
        join();
        for (int t = 0; t < threads; ++t) {
            place(t);
            finishRows(blockBegin(t), blockBegin(t + 1));
        }
    }
    seeded_.clear();
    referencePosition_ = p.position;
    builtIds_ = p.id;
    ++builds_;
    partitionRows();
}

void VerletList::partitionRows() {
    int threads = requestedThreads_;
#ifdef _OPENMP
    if (threads <= 0) threads = neighbours_.size() > 8192 ? omp_get_max_threads() : 1;
#else
    threads = 1;
#endif
    threads = std::max(1, threads);
    auto const n = static_cast<Index>(offsets_.size()) - 1;
    blocks_.resize(static_cast<std::size_t>(threads));
    auto const pairs = static_cast<double>(neighbours_.size());
    Index row = 0;
    for (int t = 0; t < threads; ++t) {
        auto& b = blocks_[static_cast<std::size_t>(t)];
        b.rowBegin = row;
        if (t + 1 == threads) row = n;
        else {
            auto const target = static_cast<std::int64_t>(pairs * (t + 1) / threads);
            while (row < n && offsets_[static_cast<std::size_t>(row)] < target) ++row;
        }
        b.rowEnd = row;
        Index last = b.rowEnd - 1;  // the highest partner of these rows
        for (Index i = b.rowBegin; i < b.rowEnd; ++i) {
            auto const e = offsets_[static_cast<std::size_t>(i) + 1];
            if (e > offsets_[static_cast<std::size_t>(i)]) last = std::max<Index>(last, neighbours_[static_cast<std::size_t>(e) - 1]);
        }
        auto const spill = static_cast<std::size_t>(3 * std::max<Index>(0, last - b.rowEnd + 1));
        b.spillForce.assign(spill, 0.0);
        b.spillTorque.assign(spill, 0.0);
    }
}

void VerletList::sortAndBuild(ParticleArrays& p, Box const& box, std::vector<Index>& order) {
    Index const n = p.size();
    double const maxRadius = n > 0 ? p.radius.maxCoeff() : 0.0;
    cells_.build(p, box, 2.0 * maxRadius + reach_ + skin_);
    auto const& start = cells_.cellStart();
    auto const& grains = cells_.cellGrains();
    order.assign(grains.begin(), grains.end());
    for (std::size_t c = 0; c + 1 < start.size(); ++c) {
        std::sort(order.begin() + start[c], order.begin() + start[c + 1],
                  [&](Index a, Index b) { return p.id[static_cast<std::size_t>(a)] < p.id[static_cast<std::size_t>(b)]; });
    }
    p.reorder(order);
    buildFrom(p, box, &order);
}

bool VerletList::needsRebuild(ParticleArrays const& p, Box const& box) const {
    if (builds_ == 0 || referencePosition_.cols() != p.position.cols()) return true;
    // The largest displacement since the build (Box::displacement), in blocks that the compiler vectorises.
    double const limit2 = rebuildLimit2();
    auto const image = box.displacement();
    double const* const x = p.position.data();
    double const* const r = referencePosition_.data();
    Index const n = p.size();
    constexpr Index block = 256;
    for (Index b0 = 0; b0 < n; b0 += block) {
        Index const b1 = std::min(n, b0 + block);
        double largest = 0.0;
        for (Index i = b0; i < b1; ++i) largest = std::max(largest, image.squared(x + 3 * i, r + 3 * i));
        if (largest > limit2) return true;
    }
    return false;
}

std::size_t VerletList::workspaceBytes() const {
    std::size_t spill = 0;
    for (auto const& b : blocks_) spill += (b.spillForce.capacity() + b.spillTorque.capacity()) * sizeof(double);
    for (auto const& r : rowScratch_) spill += r.capacity() * sizeof(std::int32_t);
    return rows_.capacity() * sizeof(std::int32_t) + static_cast<std::size_t>(referencePosition_.size()) * sizeof(double) +
           builtIds_.capacity() * sizeof(GrainId) + cells_.bytes() + spill;
}

std::size_t VerletList::contactCount() const {
    std::size_t n = 0;
    for (auto const& s : states_) n += s.contact;
    return n;
}

std::size_t VerletList::bridgeCount() const {
    std::size_t n = 0;
    for (auto const& s : states_) n += s.bridge;
    return n;
}

}  // namespace dem::neighbour
