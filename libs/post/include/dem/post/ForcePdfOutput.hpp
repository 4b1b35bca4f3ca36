#pragma once
/// \file ForcePdfOutput.hpp
/// forcePdf's outputs (docs/user/case-format.md, "Post-processing outputs"), in
/// postProcessing/forcePdf/<time>/:
///
/// `normalSolid.dat normalFluid.dat tangentialSolid.dat tangentialFluid.dat`, one row per bin,
/// columns `f pdf count fLower fUpper`: f the bin's force over <m> g (normal: tensile rows
/// f < 0 first, then compressive rows f > 0), pdf integrating to 1 over the file.
///
/// `summary`, a dictionary: the time, the normalisation (meanMass, meanDiameter, gravity,
/// forceUnit = <m> g), the boundary (baseZ, boundaryZ, boundarySource: layerProfile when read
/// from its `regions`, computed otherwise), the binning, and for each of `solid` and `fluid` a
/// sub-dictionary of counts (contacts bridges compressive tensile zeroNormal normalBinned
/// normalOutside tangentialCarrying tangentialBinned tangentialOutside), means (meanCompressive
/// meanTensile meanTangential) and the strongest forces with their pairs and heights
/// (strongestCompressive, strongestTensile, strongestTangential: sub-dictionaries f ids z).

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/ForcePdf.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dem::post {

std::vector<std::string> pdfColumns();
std::vector<std::vector<double>> pdfRows(std::vector<PdfBin> const& pdf);

/// The counts, means and strongest forces of one region (the `solid` or `fluid` entry).
caseio::Dictionary regionSummaryDictionary(RegionSummary const& summary);

/// Writes normal<Region>.dat and tangential<Region>.dat for both regions into `folder`.
void writeForcePdfTables(std::filesystem::path const& folder, RegionPdf const& solid, RegionPdf const& fluid);

}  // namespace dem::post
