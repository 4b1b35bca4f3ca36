#pragma once
// Hand-made samples with known answers: simple-cubic lattices of touching spheres.

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <numbers>

namespace dem::test {

/// A simple-cubic lattice of spheres of diameter d touching their neighbours, n x n grains per
/// layer over the periodic cell n d x n d: one fixed layer (the base, centres at z = d/2, tops
/// at z = d) under `mobileLayers` mobile layers (centres at z = d + d/2 + j d). Density 2600
/// (Table 1 of the paper). Grain ids 1000 + index.
inline ParticleArrays simpleCubic(int n, int mobileLayers, double d) {
    ParticleArrays p;
    p.resize(static_cast<Index>(n) * n * (mobileLayers + 1));
    Index k = 0;
    for (int layer = 0; layer <= mobileLayers; ++layer) {
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j, ++k) {
                p.id[static_cast<std::size_t>(k)] = 1000 + k;
                p.fixed[static_cast<std::size_t>(k)] = layer == 0 ? 1 : 0;
                p.radius[k] = 0.5 * d;
                p.position.col(k) << (i + 0.5) * d, (j + 0.5) * d, (layer + 0.5) * d;
            }
        }
    }
    p.setDensity(2600.0);
    return p;
}

inline Box periodicCell(int n, double d) { return Box{n * d, n * d}; }

/// The packing fraction of a simple-cubic lattice: one sphere per cube of side d.
inline constexpr double simpleCubicPackingFraction = std::numbers::pi / 6.0;

}  // namespace dem::test
