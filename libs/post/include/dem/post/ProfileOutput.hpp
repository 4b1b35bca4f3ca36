#pragma once
/// \file ProfileOutput.hpp
/// layerProfile's outputs (docs/user/case-format.md, "Post-processing outputs"):
///
/// `profile.dat`, one row per layer, bottom to top, columns
///     z zByD phi vx vxNorm region vy vz v vNorm temperature temperatureNorm coordination
///     mobileGrains zLower zUpper
/// z: the layer's centre height (case coordinates) [m]; zByD = (z - baseZ) / <d>, the height
/// above the top of the base in mean diameters; phi: packing fraction; vx, vy, vz: the
/// mass-weighted mean velocity [m/s]; v its magnitude; vxNorm, vNorm over sqrt(g <d>);
/// region 1 solid-like, 0 fluid-like; temperature T [m^2/s^2] and T / (g <d>); coordination:
/// touching contacts per mobile grain (nan without contacts.vtp); mobileGrains: how many mobile
/// grains the layer holds (volume fractions summed); zLower, zUpper: the layer's bounds [m].
///
/// `regions`, a dictionary with at least boundaryZ, solidFraction and surfaceVelocityNorm
/// (see regionsDictionary for every key).
///
/// The averaged profile (-average) has the columns
///     z zByD phi vx vxNorm region zErr zByDErr phiErr vxErr vxNormErr vNorm vNormErr
///     temperatureNorm temperatureNormErr coordination coordinationErr
/// where <name>Err is the standard error of the mean over the frames.

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/FrameProfile.hpp"
#include "dem/post/LayerProfileSettings.hpp"
#include "dem/post/ProfileAverage.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dem::post {

/// profile.dat's columns: `region` is by the settings' criterion (named in `regions`), then
/// regionNeighbourRatio, regionPlugVelocity and regionShearRate give each criterion's.
std::vector<std::string> profileColumns();
std::vector<std::vector<double>> profileRows(FrameProfile const& frame, LayerProfileSettings const& settings);

std::vector<std::string> averagedProfileColumns();
std::vector<std::vector<double>> averagedProfileRows(ProfileAverage const& average, LayerProfileSettings const& settings);

/// The `regions` dictionary of one frame: time; nLayers threshold minVelocityDifference base
/// (the settings used); meanDiameter meanMass velocityUnit crossSectionArea; baseZ surfaceZ
/// flowHeight flowHeightByD bulkPackingFraction; boundaryFound boundaryLayer boundaryZ
/// boundaryHeight boundaryHeightByD solidThickness solidFraction; surfaceVelocity
/// surfaceVelocityNorm normalizedKE. Heights named ...Z are case coordinates [m]; ...Height
/// are above the top of the base [m]; ...ByD over <d>.
caseio::Dictionary regionsDictionary(FrameProfile const& frame, LayerProfileSettings const& settings);

/// The `regions` dictionary of an average: the same keys where they apply, with the times
/// averaged (`times`, `frames`) and the standard errors flowHeightErr, surfaceVelocityNormErr.
caseio::Dictionary averagedRegionsDictionary(ProfileAverage const& average, LayerProfileSettings const& settings);

/// What forcePdf takes from a `regions` file.
struct RegionBounds {
    double baseZ = 0;      ///< top of the base [m]
    double boundaryZ = 0;  ///< the solid-like / fluid-like boundary line [m]
};

/// Reads baseZ and boundaryZ from a `regions` dictionary (InputError naming the file).
RegionBounds readRegionBounds(std::filesystem::path const& file, std::string const& displayName);

}  // namespace dem::post
