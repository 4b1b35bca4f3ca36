#include "dem/post/SampleMeans.hpp"

#include <cmath>
#include <stdexcept>

namespace dem::post {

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

double velocityUnit(double gravity, SampleMeans const& means) { return std::sqrt(gravity * means.meanDiameter); }

double forceUnit(double gravity, SampleMeans const& means) { return means.meanMass * gravity; }

double normalizedKineticEnergy(ParticleArrays const& p, double gravity) {
    SampleMeans const means = sampleMeans(p);
    double energy = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
        energy += 0.5 * p.mass[i] * p.velocity.col(i).squaredNorm();
    }
    double const perGrain = energy / static_cast<double>(means.mobileGrains);
    return perGrain / (0.5 * means.meanMass * gravity * means.meanDiameter);
}

}  // namespace dem::post
