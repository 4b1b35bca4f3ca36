// reconstructCase: the processor folders of a decomposed case merged back into its serial layout,
// as OpenFOAM's reconstructPar does, so that every post-processing application reads the result
// unchanged. See Decomposition.hpp.

#include "dem/app/Decomposition.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"

#include <iostream>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("reconstructCase", [&] {
        dem::caseio::CommandLine commandLine({"reconstructCase",
                                              "Merges the selected time folders of processor0/ ... processorN-1/ (default: "
                                              "all of processor0's) into time folders of the case, grains by id and every "
                                              "contact once, and updates particles.pvd and contacts.pvd; times the case "
                                              "already has are left as they are.",
                                              true});
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        dem::caseio::CaseDirectory const run(commandLine.caseDir());
        return dem::app::runReconstructCase(run, std::cout, commandLine.timeSelection());
    });
}
