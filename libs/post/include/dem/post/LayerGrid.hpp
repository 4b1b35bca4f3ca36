#pragma once
/// \file LayerGrid.hpp
/// The flow height split into equal horizontal layers, numbered 0 (on the base) to count - 1
/// (at the free surface); the paper's 20 layers (section 3.1).

#include <stdexcept>

namespace dem::post {

struct LayerGrid {
    double bottom = 0;  ///< the top of the base [m]
    double top = 0;     ///< the free surface [m]
    int count = 1;      ///< number of layers (>= 1)

    LayerGrid() = default;
    LayerGrid(double bottomZ, double topZ, int layers) : bottom(bottomZ), top(topZ), count(layers) {
        if (layers < 1) throw std::invalid_argument("a layer grid needs at least one layer");
        if (!(topZ > bottomZ)) throw std::invalid_argument("a layer grid needs top > bottom");
    }

    double height() const { return top - bottom; }
    double thickness() const { return height() / count; }
    double lower(int k) const { return k == 0 ? bottom : bottom + k * thickness(); }
    double upper(int k) const { return k == count - 1 ? top : bottom + (k + 1) * thickness(); }
    double centre(int k) const { return 0.5 * (lower(k) + upper(k)); }
};

}  // namespace dem::post
