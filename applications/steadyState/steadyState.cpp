// steadyState: when did the flow stop drifting? (docs/physics.md 7.1) The mean kinetic energy of
// postProcessing/energy/energy.dat and the plug boundary of layerProfile -timeSeries in
// consecutive windows; the work is in libs/tools (SteadyStateRun.hpp), the computing in libs/post
// (SteadyState.hpp).
//
//   steadyState [-case DIR] [-plot]

#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/tools/SteadyStateRun.hpp"

#include <iostream>

namespace {

constexpr char const* application = "steadyState";

int run(int argc, char* argv[]) {
    dem::caseio::CommandLine commandLine(
        {application,
         "Finds when the flow became steady (docs/physics.md 7.1): the mean normalizedKE of postProcessing/energy/energy.dat "
         "changes by less than keTolerance between consecutive windows and the plug boundary of "
         "postProcessing/layerProfile/timeSeries/boundary.dat is stable over boundaryWindows windows, to the end of "
         "the run; or, with 'criterion trend;', a straight line through the window means drifts by less than "
         "trendTolerance and not significantly (system/steadyStateDict -> postProcessing/steadyState/windows.dat, "
         "report).",
         false});
    commandLine.options().add_options()("plot", "draw steadyState.png with gnuplot from etc/plot/ beside the tables");
    if (!commandLine.parse(argc, argv, std::cout)) return 0;
    dem::tools::SteadyStateOptions options;
    options.plot = commandLine.has("plot");
    return dem::tools::runSteadyState(dem::caseio::CaseDirectory(commandLine.caseDir()), options, std::cout);
}

}  // namespace

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain(application, [&] { return run(argc, argv); });
}
