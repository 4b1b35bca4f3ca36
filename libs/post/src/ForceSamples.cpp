#include "dem/post/ForceSamples.hpp"

#include <stdexcept>
#include <string>

namespace dem::post {

void ForceSamples::append(ForceSamples const& other) {
    solid.insert(solid.end(), other.solid.begin(), other.solid.end());
    fluid.insert(fluid.end(), other.fluid.begin(), other.fluid.end());
}

ForceSamples splitByRegion(ParticleArrays const& p, ContactArrays const& c, double baseZ, double boundaryZ,
                           double forceUnit) {
    if (!(forceUnit > 0.0)) throw std::invalid_argument("the force unit <m> g must be > 0");
    bool const allSolid = boundaryZ <= baseZ;
    ForceSamples s;
    for (Index k = 0; k < c.size(); ++k) {
        auto const& pair = c.ids[static_cast<std::size_t>(k)];
        Index const i = p.find(pair[0]), j = p.find(pair[1]);
        if (i < 0 || j < 0) {
            throw std::invalid_argument("a contact names grain " + std::to_string(i < 0 ? pair[0] : pair[1]) +
                                        ", which is not in the particles");
        }
        ContactForce f;
        f.normal = c.normalForce[k] / forceUnit;
        f.tangential = c.tangentialForce.col(k).norm() / forceUnit;
        f.midpointZ = 0.5 * (p.position(2, i) + p.position(2, j));
        f.ids = pair;
        f.bridge = c.bridge[static_cast<std::size_t>(k)] != 0;
        (allSolid || f.midpointZ >= boundaryZ ? s.solid : s.fluid).push_back(f);
    }
    return s;
}

}  // namespace dem::post
