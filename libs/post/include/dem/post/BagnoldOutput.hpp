#pragma once
/// \file BagnoldOutput.hpp
/// layerProfile -bagnold: the Bagnold fit (BagnoldFit.hpp) of the profile layerProfile writes,
/// in units of <d> (heights above the top of the base) and sqrt(g <d>) (the down-slope velocity).
///
/// `bagnoldFit` (a dictionary): flowHeightByD exclusionByD zFromByD zToByD points; amplitude
/// amplitudeError amplitudeRms (v = A [H^1.5 - (H - z)^1.5]); exponent exponentError
/// surfaceVelocity surfaceVelocityError coefficient coefficientError baseVelocity rms
/// (v = vs - C (H - z)^n).
///
/// `bagnoldFit.dat`: the two fitted curves, columns `zByD fixedExponent freeExponent`, over
/// the fitted range, for the plot.

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/BagnoldFit.hpp"
#include "dem/post/FrameProfile.hpp"
#include "dem/post/ProfileAverage.hpp"

#include <string>
#include <vector>

namespace dem::post {

/// Fits the profile of one frame, or of an average; `exclusion` in <d>.
BagnoldFit fitBagnold(FrameProfile const& frame, double exclusion);
BagnoldFit fitBagnold(ProfileAverage const& average, double exclusion);

caseio::Dictionary bagnoldFitDictionary(BagnoldFit const& fit);

std::vector<std::string> bagnoldCurveColumns();
/// `samples` >= 2 rows evenly over [zFrom, zTo].
std::vector<std::vector<double>> bagnoldCurveRows(BagnoldFit const& fit, int samples = 50);

}  // namespace dem::post
