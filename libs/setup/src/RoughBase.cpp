#include "dem/setup/RoughBase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dem/core/Box.hpp"

namespace dem::setup {

ParticleArrays roughBase(double periodX, double periodY, double diameter, double spacing, double jitter, Random& random,
                         GrainId firstId) {
    if (!(spacing >= 1.0)) throw std::invalid_argument("roughBase: spacing must be >= 1 (grains may not overlap)");
    if (!(jitter >= 0.0) || jitter > 0.5 * (spacing - 1.0) + 1e-12) {
        throw std::invalid_argument("roughBase: jitter must lie in [0, (spacing - 1)/2] so that no two grains overlap");
    }
    // Whole numbers of columns (no closer than spacing d) and of rows, an even number so that the
    // shifted rows fit the period, as many as keep every pair of neighbours from overlapping:
    // neighbours in adjacent rows are sqrt(dx^2/4 + dy^2) apart, at least (1 + 2 jitter) d.
    // Columns: the whole number nearest to periodX / (spacing d) that still fits untouching grains;
    // where the period forces columns closer than spacing d, the jitter shrinks to fit.
    int columns = std::max(1, static_cast<int>(std::lround(periodX / (spacing * diameter))));
    if (periodX / columns < diameter) columns = std::max(1, static_cast<int>(std::floor(periodX / diameter)));
    double const dx = periodX / columns;
    double const shake = std::clamp(0.5 * (dx / diameter - 1.0), 0.0, jitter);
    double const reach = (1.0 + 2.0 * shake) * diameter;
    // Rows: odd rows are shifted by dx/2. An even count keeps that pattern across the periodic
    // seam (rows at least rowGap apart); an odd count puts two unshifted rows side by side at the
    // seam (at least `reach` apart). The densest count that fits wins.
    double const rowGap = std::sqrt(std::max(0.0, reach * reach - 0.25 * dx * dx));
    int const evenRows = 2 * std::max(1, static_cast<int>(std::floor(periodY / (2.0 * std::max(rowGap, 1e-300)))));
    int oddRows = static_cast<int>(std::floor(periodY / reach));
    if (oddRows % 2 == 0) --oddRows;
    int const rows = std::max(evenRows, oddRows);
    double const dy = periodY / rows;
    if (dx < reach * (1.0 - 1e-12) || dy < (rows % 2 == 0 ? rowGap : reach) * (1.0 - 1e-12)) {
        throw std::invalid_argument("roughBase: the period is too short for one row of base grains");
    }
    ParticleArrays p;
    p.resize(static_cast<Index>(columns) * rows);
    Index k = 0;
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i, ++k) {
            double const shift = (j % 2 == 1) ? 0.5 * dx : 0.0;
            double const angle = 2.0 * 3.14159265358979323846 * random.uniform();
            double const offset = shake * diameter * std::sqrt(random.uniform());
            double x = (i + 0.25) * dx + shift + offset * std::cos(angle);
            double y = (j + 0.5) * dy + offset * std::sin(angle);
            x -= periodX * std::floor(x / periodX);
            y -= periodY * std::floor(y / periodY);
            p.position.col(k) << x, y, 0.5 * diameter;
            p.radius[k] = 0.5 * diameter;
            p.fixed[static_cast<std::size_t>(k)] = 1;
            p.id[static_cast<std::size_t>(k)] = firstId + k;
        }
    }
    return p;
}

double widestHole(ParticleArrays const& base, double periodX, double periodY, int samples) {
    Box const box{periodX, periodY};
    double widest = 0.0;
    for (int gx = 0; gx < samples; ++gx) {
        for (int gy = 0; gy < samples; ++gy) {
            Eigen::Vector3d const point((gx + 0.5) * periodX / samples, (gy + 0.5) * periodY / samples, 0.0);
            double nearest = std::numeric_limits<double>::infinity();
            for (Index i = 0; i < base.size(); ++i) {
                Eigen::Vector3d d = box.minimumImage(point - base.position.col(i));
                d.z() = 0.0;
                nearest = std::min(nearest, d.norm() - base.radius[i]);
            }
            widest = std::max(widest, 2.0 * nearest);
        }
    }
    return widest;
}

}  // namespace dem::setup
