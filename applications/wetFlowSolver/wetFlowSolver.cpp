// wetFlowSolver: the wet granular flow down the rough incline (paper section 3).
// Reads the case, starts from the latest time folder, runs to endTime; see FlowRun.hpp.

#include "dem/app/FlowRun.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"

#include <iostream>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("wetFlowSolver", [&] {
        dem::caseio::CommandLine commandLine({"wetFlowSolver",
                                              "Runs the DEM flow of wet (or dry) grains down the rough periodic incline "
                                              "from the latest time folder to endTime, writing time folders, "
                                              "particles.pvd/contacts.pvd and postProcessing/energy/energy.dat.",
                                              false});
        commandLine.options().add_options()("quiet", "no progress lines");
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        dem::caseio::CaseDirectory const run(commandLine.caseDir());
        return dem::app::runFlowSolver(run, std::cout, std::cerr, {commandLine.has("quiet")});
    });
}
