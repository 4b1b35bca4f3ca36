#include "dem/neighbour/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dem::neighbour {

void CellList::build(ParticleArrays const& p, Box const& box, double cellSize) {
    if (!(cellSize > 0.0)) throw std::invalid_argument("CellList: cell size must be > 0");
    Index const n = p.size();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(0.0);
    Eigen::Vector3d length = Eigen::Vector3d::Constant(cellSize);
    if (n > 0) {
        lo = p.position.rowwise().minCoeff();
        Eigen::Vector3d const hi = p.position.rowwise().maxCoeff();
        // A NaN would make the grid's dimensions undefined (callers check the state first).
        if (!p.position.allFinite()) throw std::domain_error("CellList: a grain's position is not finite");
        length = (hi - lo).cwiseMax(cellSize);
    }
    periodic_ = {box.periodicX(), box.periodicY(), false};
    double const period[2] = {box.periodX, box.periodY};
    for (int d = 0; d < 3; ++d) {
        if (d < 2 && periodic_[static_cast<std::size_t>(d)]) {
            lo[d] = 0.0;
            length[d] = period[d];
        }
        double const cells = std::floor(length[d] / cellSize);
        dims_[static_cast<std::size_t>(d)] = static_cast<int>(std::clamp(cells, 1.0, 1.0e6));
    }
    // A dilute, spread-out scene must not exhaust memory: at most about 8 cells per grain.
    auto const budget = static_cast<long long>(8 * n + 1024);
    while (static_cast<long long>(dims_[0]) * dims_[1] * dims_[2] > budget) {
        auto& widest = *std::max_element(dims_.begin(), dims_.end());
        widest = std::max(1, widest / 2);
    }
    std::array<double, 3> inverseWidth{};
    for (int d = 0; d < 3; ++d) inverseWidth[static_cast<std::size_t>(d)] = dims_[static_cast<std::size_t>(d)] / length[d];

    cell_.resize(static_cast<std::size_t>(n));
    start_.assign(static_cast<std::size_t>(cellCount()) + 1, 0);
    for (Index i = 0; i < n; ++i) {
        std::array<int, 3> c{};
        for (int d = 0; d < 3; ++d) {
            auto const k = static_cast<std::size_t>(d);
            double x = p.position(d, i) - lo[d];
            if (periodic_[k]) x -= length[d] * std::floor(x / length[d]);
            c[k] = std::clamp(static_cast<int>(x * inverseWidth[k]), 0, dims_[k] - 1);
        }
        int const flat = (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
        cell_[static_cast<std::size_t>(i)] = flat;
        ++start_[static_cast<std::size_t>(flat) + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    grains_.resize(static_cast<std::size_t>(n));
    std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
    for (Index i = 0; i < n; ++i) {
        grains_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_[static_cast<std::size_t>(i)])]++)] =
            static_cast<std::int32_t>(i);
    }
}

int CellList::neighbourCells(int c, std::array<int, 27>& out) const {
    int const cx = c % dims_[0];
    int const cy = (c / dims_[0]) % dims_[1];
    int const cz = c / (dims_[0] * dims_[1]);
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz) {
        int z = cz + dz;
        if (z < 0 || z >= dims_[2]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
            int y = cy + dy;
            if (periodic_[1]) y = (y + dims_[1]) % dims_[1];
            else if (y < 0 || y >= dims_[1]) continue;
            for (int dx = -1; dx <= 1; ++dx) {
                int x = cx + dx;
                if (periodic_[0]) x = (x + dims_[0]) % dims_[0];
                else if (x < 0 || x >= dims_[0]) continue;
                int const flat = (z * dims_[1] + y) * dims_[0] + x;
                if (std::find(out.begin(), out.begin() + count, flat) == out.begin() + count) out[static_cast<std::size_t>(count++)] = flat;
            }
        }
    }
    return count;
}

}  // namespace dem::neighbour
