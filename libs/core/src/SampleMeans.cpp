#include "dem/core/SampleMeans.hpp"

#include <stdexcept>

namespace dem {

SampleMeans sampleMeans(ParticleArrays const& p) {
    SampleMeans s;
    double diameters = 0.0, masses = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
        ++s.mobileGrains;
        diameters += 2.0 * p.radius[i];
        masses += p.mass.size() > i ? p.mass[i] : 0.0;
    }
    if (s.mobileGrains == 0) throw std::invalid_argument("the sample has no mobile grain (every grain is fixed)");
    s.meanDiameter = diameters / static_cast<double>(s.mobileGrains);
    s.meanMass = masses / static_cast<double>(s.mobileGrains);
    return s;
}

}  // namespace dem
