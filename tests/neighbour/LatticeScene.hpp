#pragma once
/// \file LatticeScene.hpp
/// The neighbour tests' scene: a jittered nx x ny x nz lattice at 1.2 mm, radii 0.55-0.65 mm
/// (overlaps, gaps within a bridge's reach and beyond), periodic in x and y, the bottom layer
/// fixed, random velocities and spins.

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <random>

namespace dem::test {

struct LatticeSpec {
    int nx = 12, ny = 12, nz = 10;
    unsigned seed = 11;
    double jitter = 0.05;  ///< of the spacing
    double speed = 0.05;   ///< each velocity component within +-speed/2 [m/s]
    double spin = 50.0;    ///< each spin component within +-spin/2 [rad/s]
    GrainId firstId = 1000;
    GrainId idStep = -2;
    double smallFraction = 0.0;  ///< grains of radius 0.05 mm instead, at random: rows with few or no pairs
};

inline void latticeScene(ParticleArrays& p, Box& box, LatticeSpec const& s = {}) {
    std::mt19937 rng(s.seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double const spacing = 1.2e-3;
    box.periodX = s.nx * spacing;
    box.periodY = s.ny * spacing;
    p.resize(static_cast<Index>(s.nx) * s.ny * s.nz);
    Index i = 0;
    for (int z = 0; z < s.nz; ++z)
        for (int y = 0; y < s.ny; ++y)
            for (int x = 0; x < s.nx; ++x, ++i) {
                p.position.col(i) = Eigen::Vector3d((x + 0.5 + s.jitter * u(rng)) * spacing, (y + 0.5 + s.jitter * u(rng)) * spacing,
                                                    (z + 0.5 + s.jitter * u(rng)) * spacing);
                p.radius[i] = 0.55e-3 + 0.1e-3 * u(rng);
                if (s.smallFraction > 0.0 && u(rng) < s.smallFraction) p.radius[i] = 0.05e-3;
                p.fixed[static_cast<std::size_t>(i)] = z == 0 ? 1 : 0;
                p.id[static_cast<std::size_t>(i)] = s.firstId + s.idStep * static_cast<GrainId>(i);
                if (z > 0) {
                    p.velocity.col(i) = s.speed * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
                    p.angularVelocity.col(i) = s.spin * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
                }
            }
    p.setDensity(2600.0);
}

}  // namespace dem::test
