#include "dem/post/SampleMeans.hpp"

#include <cmath>
#include <stdexcept>

namespace dem::post {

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
