// forcePdf: the distributions of the normal (compressive, tensile) and tangential contact forces,
// normalised by <m> g, in the solid-like and fluid-like regions (paper section 3.2, Figs. 6 and
// 7); the work is in libs/tools (ForcePdfRun.hpp), the computing in libs/post (ForcePdf.hpp,
// ForceSamples.hpp).
//
//   forcePdf [-case DIR] [-time LIST | -latestTime] [-average] [-plot]

#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/tools/ForcePdfRun.hpp"

#include <iostream>

namespace {

constexpr char const* application = "forcePdf";

int run(int argc, char* argv[]) {
    dem::caseio::CommandLine commandLine(
        {application,
         "Computes the PDFs of the normal (compressive and tensile) and tangential contact forces, normalised by "
         "<m> g, in the solid-like and fluid-like regions (system/forcePdfDict -> "
         "postProcessing/forcePdf/<time>/normalSolid.dat, normalFluid.dat, tangentialSolid.dat, "
         "tangentialFluid.dat, summary).",
         true});
    commandLine.options().add_options()
        ("average", "pool the contacts of the selected time folders into one set of PDFs in "
                    "postProcessing/forcePdf/average_<first>_<last>/ (instead of one set per time)")
        ("plot", "draw PNGs with gnuplot from etc/plot/ beside the tables");
    if (!commandLine.parse(argc, argv, std::cout)) return 0;
    dem::tools::ForcePdfOptions options;
    options.times = commandLine.timeSelection();
    options.average = commandLine.has("average");
    options.plot = commandLine.has("plot");
    return dem::tools::runForcePdf(dem::caseio::CaseDirectory(commandLine.caseDir()), options, std::cout);
}

}  // namespace

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain(application, [&] { return run(argc, argv); });
}
