#include "dem/neighbour/VerletList.hpp"

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdexcept>

namespace dem::neighbour {

namespace {
/// The tangential spring is a vector seen from the pair's first grain (the row grain i): seen from
/// the other grain it is the opposite, since v_t and f_t change sign with the order of the pair.
/// The carry-over map keeps every state as seen from the lower id; this turns a state seen from
/// idI (paired with idJ) into that form and back (the operation is its own inverse).
contact::PairState fromLowerId(contact::PairState s, GrainId idI, GrainId idJ) {
    if (idI > idJ) s.tangentialSpring = -s.tangentialSpring;
    return s;
}
}  // namespace

VerletList::VerletList(double reach, double skin) : reach_(reach), skin_(skin) {
    if (!(skin > 0.0)) throw std::invalid_argument("VerletList: the skin must be > 0");
    if (!(reach >= 0.0)) throw std::invalid_argument("VerletList: the reach must be >= 0");
}

void VerletList::seedHistory(ContactArrays const& contacts) {
    for (Index k = 0; k < contacts.size(); ++k) {
        auto const& ids = contacts.ids[static_cast<std::size_t>(k)];
        contact::PairState s;
        s.tangentialSpring = contacts.tangentialSpring.col(k);
        s.bridge = contacts.bridge[static_cast<std::size_t>(k)];
        s.contact = s.tangentialSpring.squaredNorm() > 0.0 ? 1 : 0;
        seeded_[PairKey(ids[0], ids[1])] = fromLowerId(s, ids[0], ids[1]);  // spring given as seen from ids[0]
    }
}

void VerletList::build(ParticleArrays const& p, Box const& box) {
    // Collect the state of every active pair of the old list, by grain ids.
    for (std::size_t i = 0; i + 1 < offsets_.size(); ++i) {
        for (auto k = offsets_[i]; k < offsets_[i + 1]; ++k) {
            auto const& s = states_[static_cast<std::size_t>(k)];
            if (!s.active()) continue;
            GrainId const idI = builtIds_[i], idJ = builtIds_[static_cast<std::size_t>(neighbours_[static_cast<std::size_t>(k)])];
            seeded_[PairKey(idI, idJ)] = fromLowerId(s, idI, idJ);
        }
    }

    Index const n = p.size();
    double const maxRadius = n > 0 ? p.radius.maxCoeff() : 0.0;
    double const cellSize = 2.0 * maxRadius + reach_ + skin_;
    cells_.build(p, box, cellSize);

    offsets_.assign(static_cast<std::size_t>(n) + 1, 0);
    neighbours_.clear();
    states_.clear();
    std::array<int, 27> stencil{};
    int stencilCell = -1, count = 0;
    auto const& start = cells_.cellStart();
    auto const& grains = cells_.cellGrains();
    // The nearest image by compare and subtract (Box::displacement), equal to Box::minimumImage
    // without its divisions while no two grains are 1.5 periods apart: so for wrapped grains (the
    // time loop wraps them every step); others take minimumImage.
    auto const image = box.displacement();
    double const* const x = p.position.data();
    bool compact = true;
    if (n > 0) {
        Eigen::Vector3d const span = p.position.rowwise().maxCoeff() - p.position.rowwise().minCoeff();
        compact = (!box.periodicX() || span.x() < 1.5 * box.periodX) && (!box.periodicY() || span.y() < 1.5 * box.periodY);
    }
    for (Index i = 0; i < n; ++i) {
        double const ri = p.radius[i];
        bool const fixedI = p.fixed[static_cast<std::size_t>(i)] != 0;
        // Grains sorted in space come cell by cell: the stencil of the last cell serves again.
        if (int const c = cells_.cellOf(i); c != stencilCell) {
            count = cells_.neighbourCells(c, stencil);
            stencilCell = c;
        }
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
                if (!listed && d2 < far * far && !seeded_.empty()) {
                    auto const it = seeded_.find(PairKey(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]));
                    listed = it != seeded_.end() && it->second.bridge != 0;
                }
                if (listed) neighbours_.push_back(j);
            }
        }
        offsets_[static_cast<std::size_t>(i) + 1] = static_cast<std::int32_t>(neighbours_.size());
    }

    // Partners of each row in increasing index, so the list depends only on the positions and bridges.
    states_.resize(neighbours_.size());
    for (Index i = 0; i < n; ++i) {
        auto const b = neighbours_.begin() + offsets_[static_cast<std::size_t>(i)];
        auto const e = neighbours_.begin() + offsets_[static_cast<std::size_t>(i) + 1];
        std::sort(b, e);
    }
#ifdef DEM_PAIR_SCAN_AVX512
    rows_.resize(neighbours_.size());
    for (Index i = 0; i < n; ++i) {
        std::fill(rows_.begin() + offsets_[static_cast<std::size_t>(i)], rows_.begin() + offsets_[static_cast<std::size_t>(i) + 1],
                  static_cast<std::int32_t>(i));
    }
#endif
    if (!seeded_.empty()) {
        for (Index i = 0; i < n; ++i) {
            for (auto k = offsets_[static_cast<std::size_t>(i)]; k < offsets_[static_cast<std::size_t>(i) + 1]; ++k) {
                auto const j = neighbours_[static_cast<std::size_t>(k)];
                GrainId const idI = p.id[static_cast<std::size_t>(i)], idJ = p.id[static_cast<std::size_t>(j)];
                auto const it = seeded_.find(PairKey(idI, idJ));
                if (it != seeded_.end()) states_[static_cast<std::size_t>(k)] = fromLowerId(it->second, idI, idJ);
            }
        }
        seeded_.clear();
    }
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
    build(p, box);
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
