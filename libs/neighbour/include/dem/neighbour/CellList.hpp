#pragma once
/// \file CellList.hpp
/// Grains binned in cubic-ish cells at least `cellSize` wide, periodic in x and y where the box is,
/// open in z. Periodic images are reached by wrapping cell indices, never by ghost copies.

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace dem::neighbour {

class CellList {
public:
    /// Bin the grains of p into cells no narrower than cellSize [m].
    void build(ParticleArrays const& p, Box const& box, double cellSize);

    std::array<int, 3> const& dimensions() const { return dims_; }
    int cellCount() const { return dims_[0] * dims_[1] * dims_[2]; }

    /// Grains in cell c: indices cellGrains()[cellStart()[c] .. cellStart()[c+1]), in increasing
    /// index (VerletList::build relies on it).
    std::vector<std::int32_t> const& cellStart() const { return start_; }
    std::vector<std::int32_t> const& cellGrains() const { return grains_; }
    int cellOf(Index i) const { return cell_[static_cast<std::size_t>(i)]; }

    /// Bytes held (for the benchmarks' memory per grain).
    std::size_t bytes() const { return (start_.capacity() + grains_.capacity() + cell_.capacity()) * sizeof(std::int32_t); }

    /// The distinct cells adjacent to cell c (itself included), periodic images wrapped; at most 27.
    int neighbourCells(int c, std::array<int, 27>& out) const;

private:
    std::array<int, 3> dims_{1, 1, 1};
    std::array<bool, 3> periodic_{false, false, false};
    std::vector<std::int32_t> start_;
    std::vector<std::int32_t> grains_;
    std::vector<std::int32_t> cell_;
};

}  // namespace dem::neighbour
