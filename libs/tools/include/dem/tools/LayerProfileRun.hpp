#pragma once
/// \file LayerProfileRun.hpp
/// layerProfile's work (docs/user/layerProfile.md): velocity, packing, temperature and
/// coordination profiles of the selected time folders in nLayers layers from the top of the base
/// to the free surface, the solid-like / fluid-like boundary by the case's criterion; one profile
/// per time, their average (-average) or the time series (-timeSeries). Every selected time
/// folder is read and analysed before anything is written, so bad input writes nothing.

#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/TimeSelection.hpp"

#include <iosfwd>
#include <optional>
#include <string>

namespace dem::tools {

struct LayerProfileOptions {
    caseio::TimeSelection times = caseio::TimeSelection::all();
    bool average = false;     ///< -average
    bool timeSeries = false;  ///< -timeSeries
    bool plot = false;        ///< -plot
    bool bagnold = false;     ///< -bagnold
    std::optional<double> bagnoldExclusion;  ///< -bagnoldExclusion D (needs bagnold)
    std::optional<std::string> criterion;    ///< -criterion NAME, over layerProfileDict's
};

/// Returns 0; InputError for bad input (nothing written then).
int runLayerProfile(caseio::CaseDirectory const& run, LayerProfileOptions const& options, std::ostream& log);

}  // namespace dem::tools
