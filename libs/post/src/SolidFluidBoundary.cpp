#include "dem/post/SolidFluidBoundary.hpp"

#include <cmath>
#include <stdexcept>

namespace dem::post {

char const* criterionName(BoundaryCriterion c) {
    switch (c) {
        case BoundaryCriterion::plugVelocity: return "plugVelocity";
        case BoundaryCriterion::shearRate: return "shearRate";
        case BoundaryCriterion::neighbourRatio: break;
    }
    return "neighbourRatio";
}

namespace {

/// plugVelocity: the lowest layer of the plug grown down from the top layer.
int plugBottom(std::vector<double> const& vx, BoundaryRule const& rule) {
    int const n = static_cast<int>(vx.size());
    double sum = vx.back();
    int count = 1, k = n - 1;
    while (k >= 1) {
        double const mean = sum / count, v = vx[static_cast<std::size_t>(k - 1)];
        double const off = std::abs(v - mean);
        if (!(off <= rule.threshold * std::abs(mean) || off <= rule.minDifference)) break;  // NaN joins nothing
        sum += v;
        ++count;
        --k;
    }
    return k;
}

/// shearRate: the lowest layer, from the top, whose shear rate stays within the threshold of the
/// largest; n where even the top layer shears.
int shearBottom(std::vector<double> const& vx, BoundaryRule const& rule) {
    int const n = static_cast<int>(vx.size());
    if (n == 1) return 0;
    // The velocity step across each layer (a centred difference, one-sided at the ends), per layer.
    std::vector<double> step(static_cast<std::size_t>(n));
    double largest = 0.0;
    for (int k = 0; k < n; ++k) {
        int const lo = std::max(0, k - 1), hi = std::min(n - 1, k + 1);
        double const s = std::abs(vx[static_cast<std::size_t>(hi)] - vx[static_cast<std::size_t>(lo)]) / (hi - lo);
        step[static_cast<std::size_t>(k)] = s;
        if (s > largest) largest = s;  // NaN never the largest
    }
    int k = n;
    while (k >= 1) {
        double const s = step[static_cast<std::size_t>(k - 1)];
        if (!(s <= rule.threshold * largest || s <= rule.minDifference)) break;
        --k;
    }
    return k;
}

}  // namespace

Regions findRegions(std::vector<double> const& vx, LayerGrid const& grid, BoundaryRule const& rule) {
    if (vx.size() != static_cast<std::size_t>(grid.count)) {
        throw std::invalid_argument("one velocity per layer is needed");
    }
    Regions r;
    if (rule.criterion != BoundaryCriterion::neighbourRatio) {
        r.firstSolidLayer = rule.criterion == BoundaryCriterion::plugVelocity ? plugBottom(vx, rule) : shearBottom(vx, rule);
        r.boundaryFound = r.firstSolidLayer > 0;
        r.boundaryZ = grid.lower(r.firstSolidLayer);
        r.solidFraction = static_cast<double>(grid.count - r.firstSolidLayer) / grid.count;
        return r;
    }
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
