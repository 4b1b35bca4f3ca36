#pragma once
/// \file TimeSeries.hpp
/// layerProfile -timeSeries: the flow's evolution over the selected time folders (the paper's
/// Fig. 3a and the solid-like layer's depth in time, section 3.1).
///
/// `boundary.dat`, one row per time folder, columns
///     time baseZ surfaceZ flowHeight boundaryZ boundaryHeightByD solidFraction
///     surfaceVelocityNorm normalizedKE flowHeightByD solidFractionNeighbourRatio
///     solidFractionPlugVelocity solidFractionShearRate
/// (heights ...Z in case coordinates [m], ...ByD above the top of the base over <d>; normalizedKE of the frame itself: <m v^2/2> / (<m> g <d>/2) over its mobile grains).
///
/// `kineticEnergy.dat`: the rows of postProcessing/energy/energy.dat within the selected times,
/// columns `time normalizedKE kineticEnergy`.

#include "dem/post/FrameProfile.hpp"
#include "dem/post/LayerProfileSettings.hpp"
#include "dem/post/PlainTable.hpp"

#include <string>
#include <vector>

namespace dem::post {

std::vector<std::string> boundarySeriesColumns();
std::vector<double> boundarySeriesRow(FrameProfile const& frame, LayerProfileSettings const& settings);

std::vector<std::string> kineticEnergyColumns();
/// The rows of energy.dat (columns `time`, `normalizedKE`, `kineticEnergy`) with from <= time <= to.
std::vector<std::vector<double>> kineticEnergyRows(PlainTable const& energy, double from, double to);

}  // namespace dem::post
