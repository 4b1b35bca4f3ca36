#include "dem/post/SolidFluidBoundary.hpp"

#include <cmath>
#include <stdexcept>

namespace dem::post {

Regions findRegions(std::vector<double> const& vx, LayerGrid const& grid, BoundaryRule const& rule) {
    if (vx.size() != static_cast<std::size_t>(grid.count)) {
        throw std::invalid_argument("one velocity per layer is needed");
    }
    Regions r;
    for (int k = grid.count - 1; k >= 1; --k) {
        double const above = vx[static_cast<std::size_t>(k)], below = vx[static_cast<std::size_t>(k - 1)];
        double const step = above - below;  // NaN when either layer is empty: never true below
        if (step > rule.threshold * std::abs(below) && step > rule.minDifference) {
            r.firstSolidLayer = k;
            r.boundaryFound = true;
            break;
        }
    }
    r.boundaryZ = grid.lower(r.firstSolidLayer);
    r.solidFraction = static_cast<double>(grid.count - r.firstSolidLayer) / grid.count;
    return r;
}

}  // namespace dem::post
