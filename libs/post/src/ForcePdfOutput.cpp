#include "dem/post/ForcePdfOutput.hpp"

#include "dem/caseio/Table.hpp"

namespace dem::post {

std::vector<std::string> pdfColumns() { return {"f", "pdf", "count", "fLower", "fUpper"}; }

std::vector<std::vector<double>> pdfRows(std::vector<PdfBin> const& pdf) {
    std::vector<std::vector<double>> rows;
    for (auto const& b : pdf) rows.push_back({b.f, b.density, static_cast<double>(b.count), b.lower, b.upper});
    return rows;
}

namespace {

caseio::Dictionary strongest(StrongestForce const& s) {
    caseio::Dictionary d;
    d.set("found", s.found);
    if (s.found) {
        d.set("f", s.f);
        d.set("ids", std::vector<double>{static_cast<double>(s.ids[0]), static_cast<double>(s.ids[1])});
        d.set("z", s.midpointZ);
    }
    return d;
}

}  // namespace

caseio::Dictionary regionSummaryDictionary(RegionSummary const& s) {
    caseio::Dictionary d;
    d.set("contacts", s.contacts);
    d.set("bridges", s.bridges);
    d.set("compressive", s.compressive);
    d.set("tensile", s.tensile);
    d.set("zeroNormal", s.zeroNormal);
    d.set("normalBinned", s.normalBinned);
    d.set("normalOutside", s.compressive + s.tensile - s.normalBinned);
    d.set("tangentialCarrying", s.tangentialCarrying);
    d.set("tangentialBinned", s.tangentialBinned);
    d.set("tangentialOutside", s.tangentialCarrying - s.tangentialBinned);
    d.set("meanCompressive", s.meanCompressive);
    d.set("meanTensile", s.meanTensile);
    d.set("meanTangential", s.meanTangential);
    d.set("strongestCompressive", strongest(s.strongestCompressive));
    d.set("strongestTensile", strongest(s.strongestTensile));
    d.set("strongestTangential", strongest(s.strongestTangential));
    return d;
}

void writeForcePdfTables(std::filesystem::path const& folder, RegionPdf const& solid, RegionPdf const& fluid) {
    caseio::writeTable(folder / "normalSolid.dat", pdfColumns(), pdfRows(solid.normal));
    caseio::writeTable(folder / "normalFluid.dat", pdfColumns(), pdfRows(fluid.normal));
    caseio::writeTable(folder / "tangentialSolid.dat", pdfColumns(), pdfRows(solid.tangential));
    caseio::writeTable(folder / "tangentialFluid.dat", pdfColumns(), pdfRows(fluid.tangential));
}

}  // namespace dem::post
