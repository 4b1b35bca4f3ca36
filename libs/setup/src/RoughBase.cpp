#include "dem/setup/RoughBase.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem::setup {

ParticleArrays roughBase(double periodX, double periodY, double diameter, double spacing, double jitter, Random& random,
                         GrainId firstId) {
    if (!(spacing >= 1.0)) throw std::invalid_argument("roughBase: spacing must be >= 1 (grains may not overlap)");
    if (!(jitter >= 0.0) || jitter > 0.5 * (spacing - 1.0) + 1e-12) {
        throw std::invalid_argument("roughBase: jitter must lie in [0, (spacing - 1)/2] so that no two grains overlap");
    }
    // Whole numbers of columns and (an even number of) rows, each no closer than spacing d.
    int const columns = std::max(1, static_cast<int>(std::floor(periodX / (spacing * diameter))));
    int rows = std::max(2, static_cast<int>(std::floor(periodY / (spacing * diameter * std::sqrt(3.0) / 2.0))));
    if (rows % 2 == 1) --rows;
    double const dx = periodX / columns;
    double const dy = periodY / rows;
    if (dx < diameter || dy < diameter * std::sqrt(3.0) / 2.0) {
        throw std::invalid_argument("roughBase: the period is too short for one row of base grains");
    }
    ParticleArrays p;
    p.resize(static_cast<Index>(columns) * rows);
    Index k = 0;
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i, ++k) {
            double const shift = (j % 2 == 1) ? 0.5 * dx : 0.0;
            double const angle = 2.0 * 3.14159265358979323846 * random.uniform();
            double const offset = jitter * diameter * std::sqrt(random.uniform());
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

}  // namespace dem::setup
