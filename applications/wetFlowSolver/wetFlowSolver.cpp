// wetFlowSolver: the wet granular flow down the rough incline (paper section 3).
// Reads the case, starts from the latest time folder, runs to endTime; see FlowRun.hpp.

#include "dem/app/FlowRun.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/caseio/InputError.hpp"

#include <boost/program_options.hpp>

#include <iostream>
#include <string>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("wetFlowSolver", [&] {
        dem::caseio::CommandLine commandLine({"wetFlowSolver",
                                              "Runs the DEM flow of wet (or dry) grains down the rough periodic incline "
                                              "from the latest time folder to endTime, writing time folders, "
                                              "particles.pvd/contacts.pvd and postProcessing/energy/energy.dat.",
                                              false});
        commandLine.options().add_options()("quiet", "no progress lines")(
            "perturb", boost::program_options::value<long long>()->value_name("K"),
            "start realization K >= 1 of an ensemble: the start velocities times 1 + 1e-12 u, u uniform in [-1, 1) from "
            "seed K (the flow's chaos makes of it another realization); leave it out to restart that realization");
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        dem::app::FlowRunOptions options;
        options.quiet = commandLine.has("quiet");
        if (commandLine.has("perturb")) {
            options.perturb = commandLine.values()["perturb"].as<long long>();
            if (options.perturb < 1) {
                throw dem::caseio::InputError("-perturb " + std::to_string(options.perturb) +
                                              ": expected a whole number K >= 1 (the realization's seed)");
            }
        }
        dem::caseio::CaseDirectory const run(commandLine.caseDir());
        return dem::app::runFlowSolver(run, std::cout, std::cerr, options);
    });
}
