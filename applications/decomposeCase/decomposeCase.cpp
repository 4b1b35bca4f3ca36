// decomposeCase: a case cut into subdomains for a run on several processes, as OpenFOAM's
// decomposePar does (system/decomposeParDict -> processor0/ ... processorN-1/). See Decomposition.hpp.

#include "dem/app/Decomposition.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"

#include <iostream>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("decomposeCase", [&] {
        dem::caseio::CommandLine commandLine({"decomposeCase",
                                              "Cuts the case into the subdomains of system/decomposeParDict (method simple: "
                                              "n (nx ny 1) slabs across and along the flow) and writes processor0/ ... "
                                              "processorN-1/, each with its own grains, mobile and fixed, and the contact "
                                              "history it owns, for the selected time folders (default: the latest).",
                                              true});
        commandLine.options().add_options()("force", "replace existing processor folders");
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        dem::caseio::CaseDirectory const run(commandLine.caseDir());
        dem::app::DecomposeOptions options;
        if (!commandLine.timeSelection().selectsAll()) options.times = commandLine.timeSelection();
        options.force = commandLine.has("force");
        return dem::app::runDecomposeCase(run, std::cout, options);
    });
}
