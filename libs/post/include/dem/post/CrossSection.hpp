#pragma once
/// \file CrossSection.hpp
/// The horizontal area that a layer's packing fraction divides by: the periodic cell
/// periodX * periodY of constant/domain. An open direction (period 0) has no cell length, so
/// the extent of the grains in it is used instead: max(x + R) - min(x - R) over all grains.

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"

namespace dem::post {

struct CrossSection {
    double lengthX = 0;   ///< periodX, or the grains' extent in x when x is open [m]
    double lengthY = 0;   ///< periodY, or the grains' extent in y when y is open [m]
    bool openX = false;   ///< lengthX is the grains' extent (x is not periodic)
    bool openY = false;   ///< lengthY is the grains' extent (y is not periodic)
    double area() const { return lengthX * lengthY; }  ///< [m^2]
};

/// The cross-section of the sample in `box`. std::invalid_argument if an open direction has no
/// grain to measure (p empty).
CrossSection crossSection(ParticleArrays const& p, Box const& box);

}  // namespace dem::post
