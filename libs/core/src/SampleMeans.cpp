#include "dem/core/SampleMeans.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace dem {

SampleMeans sampleMeans(ParticleArrays const& p) {
    // Summed in ascending id order, so that the means do not depend on the order the grains are
    // stored in (a restart from a spatially sorted frame gets kappa to the last bit).
    std::vector<Index> mobile;
    mobile.reserve(static_cast<std::size_t>(p.size()));
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] == 0) mobile.push_back(i);
    }
    if (mobile.empty()) throw std::invalid_argument("the sample has no mobile grain (every grain is fixed)");
    std::sort(mobile.begin(), mobile.end(),
              [&](Index a, Index b) { return p.id[static_cast<std::size_t>(a)] < p.id[static_cast<std::size_t>(b)]; });
    SampleMeans s;
    s.mobileGrains = static_cast<Index>(mobile.size());
    double diameters = 0.0, masses = 0.0;
    for (Index i : mobile) {
        diameters += 2.0 * p.radius[i];
        masses += p.mass.size() > i ? p.mass[i] : 0.0;
    }
    s.meanDiameter = diameters / static_cast<double>(s.mobileGrains);
    s.meanMass = masses / static_cast<double>(s.mobileGrains);
    return s;
}

}  // namespace dem
