#include "dem/setup/SizeDistribution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem::setup {

std::vector<double> volumeUniformDiameters(std::size_t count, double dMin, double dMax, Random& random) {
    if (!(dMin > 0.0) || !(dMax >= dMin)) throw std::invalid_argument("volumeUniformDiameters: need 0 < dMin <= dMax");
    std::vector<double> d(count);
    double const a = 1.0 / (dMin * dMin), b = 1.0 / (dMax * dMax);
    for (auto& x : d) x = std::clamp(1.0 / std::sqrt(a - random.uniform() * (a - b)), dMin, dMax);
    return d;
}

double volumeFractionBelow(double d, double dMin, double dMax) {
    if (dMax == dMin) return d >= dMax ? 1.0 : 0.0;
    return std::clamp((d - dMin) / (dMax - dMin), 0.0, 1.0);
}

}  // namespace dem::setup
