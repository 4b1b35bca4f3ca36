#pragma once
/// \file LayerAverages.hpp
/// What each layer holds (issue 5): the packing fraction, the mass-weighted mean velocity, the
/// granular temperature and the coordination number.
///
/// A grain belongs to a layer in proportion to the fraction f_i of its volume inside the layer
/// (exact sphere-slab volumes), so a grain cut by a layer boundary is shared, never counted
/// twice, and the averages are as smooth as the packing fraction. With m_i the mass of grain i,
/// over the mobile grains (fixed == 0):
///     velocity      V = sum m_i f_i v_i / sum m_i f_i
///     temperature   T = sum m_i f_i |v_i - V|^2 / (3 sum m_i f_i)            [m^2/s^2]
///     coordination  Z = sum f_i z_i / sum f_i, z_i the grain's touching contacts
/// and over all grains, fixed ones included (they fill space too):
///     packingFraction  phi = sum V_i f_i / (A t),  t the layer thickness, A the cross-section.
/// A layer without mobile grains has NaN velocity, temperature and coordination.

#include "dem/core/ParticleArrays.hpp"
#include "dem/post/LayerGrid.hpp"

#include <Eigen/Core>

#include <vector>

namespace dem::post {

struct LayerAverages {
    double packingFraction = 0;    ///< phi
    double mobileGrains = 0;       ///< sum f_i over the mobile grains: how many grains the layer holds
    double mobileMass = 0;         ///< sum m_i f_i [kg]
    Eigen::Vector3d velocity{0, 0, 0};  ///< V [m/s]
    double temperature = 0;        ///< T [m^2/s^2]
    double coordination = 0;       ///< Z (NaN when no contact counts were given)
};

/// The averages of every layer of `grid`. p.mass must be set (ParticleArrays::setDensity);
/// `contactsPerGrain` is one count per grain of p (touchingContactsPerGrain), or empty when
/// there are no contacts to count (coordination is then NaN). std::invalid_argument if the
/// area is not positive or contactsPerGrain has the wrong size.
std::vector<LayerAverages> layerAverages(ParticleArrays const& p, LayerGrid const& grid, double area,
                                         std::vector<int> const& contactsPerGrain);

}  // namespace dem::post
