#pragma once
/// \file LayerProfileSettings.hpp
/// system/layerProfileDict (docs/user/case-format.md): how the flow is cut into layers and where the
/// solid-like / fluid-like boundary goes.
///
///     nLayers                20;       // equal layers from the top of the base to the free surface (>= 1)
///     threshold              0.05;     // the paper's 5 % rule, in (0, 1)
///     minVelocityDifference  0.01;     // the smallest layer-to-layer velocity step that can end
///                                      //   the plug, in sqrt(g <d>) (>= 0; 0: the literal rule)
///     base                   meanTop;  // meanTop | highestTop: the top of the base from the fixed grains
///     criterion              shearRate; // shearRate | plugVelocity | neighbourRatio: how the
///                                      //   solid-like layers are told (SolidFluidBoundary.hpp)

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/FlowExtent.hpp"
#include "dem/post/SolidFluidBoundary.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dem::post {

struct LayerProfileSettings {
    int nLayers = 20;
    double threshold = 0.05;
    double minVelocityDifference = 0.01;  ///< in units of sqrt(g <d>)
    BaseSurface base = BaseSurface::meanTop;
    BoundaryCriterion criterion = BoundaryCriterion::shearRate;  // a Bagnold profile is no plug (docs/user/layerProfile.md)

    /// The boundary rule of these settings for velocities in m/s (`velocityUnit`: sqrt(g <d>)
    /// [m/s]), by the settings' criterion or by `other`.
    BoundaryRule rule(double velocityUnit) const { return rule(velocityUnit, criterion); }
    BoundaryRule rule(double velocityUnit, BoundaryCriterion other) const {
        return {threshold, minVelocityDifference * velocityUnit, other};
    }
};

/// The solid-like fraction by each criterion, named solidFractionNeighbourRatio,
/// solidFractionPlugVelocity and solidFractionShearRate (in this order), for comparing the readings
/// of the rule on one profile: regions, boundary.dat, compareWithPaper, parameterStudy.
std::vector<std::string> everyCriterionFractionNames();
/// The regions of the layer velocities `vx` [m/s] on `grid` by each criterion, in the order of
/// everyCriterionFractionNames().
std::vector<Regions> everyCriterionRegions(std::vector<double> const& vx, LayerGrid const& grid,
                                           LayerProfileSettings const& settings, double velocityUnit);
/// The names of profile.dat's columns of each criterion's regions (1 solid-like, 0 fluid-like):
/// regionNeighbourRatio, regionPlugVelocity, regionShearRate.
std::vector<std::string> everyCriterionRegionNames();
/// The fractions of everyCriterionFractionNames() for the layer velocities `vx` [m/s] on `grid`.
std::vector<double> everyCriterionFractions(std::vector<double> const& vx, LayerGrid const& grid,
                                            LayerProfileSettings const& settings, double velocityUnit);

/// A criterion by its name (neighbourRatio, plugVelocity, shearRate); nullopt for another.
std::optional<BoundaryCriterion> criterionNamed(std::string_view name);

/// Reads the dictionary (every key has the default above), with range checks (file:line), and
/// warns on `log` about keywords it does not know.
LayerProfileSettings readLayerProfileSettings(caseio::Dictionary const& dict, std::ostream& log);

}  // namespace dem::post
