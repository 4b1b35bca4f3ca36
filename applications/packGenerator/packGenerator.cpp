// packGenerator: the paper's sample preparation, part 1 (section 2.2): a polydisperse packing
// compacted isotropically in a box by six servo-controlled walls. See PackingRun.hpp.

#include "dem/app/InstructionSet.hpp"
#include "dem/app/PackingRun.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"

#include <iostream>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("packGenerator", [&] {
        // A portable build runs its variant for this processor in place of this process.
        dem::app::enterInstructionSet("packGenerator", argv);
        dem::caseio::CommandLine commandLine({"packGenerator",
                                              "Generates nGrains grains with diameters uniform by volume on [dMin, dMax], "
                                              "places them at random in a box and compacts them isotropically by six "
                                              "servo-controlled walls at confiningStress, without gravity "
                                              "(system/packGeneratorDict -> constant/packing/particles.vtp, packingReport).",
                                              false});
        commandLine.options().add_options()("overwrite", "replace an existing constant/packing")("quiet", "no progress lines");
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        dem::caseio::CaseDirectory const run(commandLine.caseDir());
        return dem::app::runPackGenerator(run, std::cout, std::cerr, {commandLine.has("overwrite"), commandLine.has("quiet")});
    });
}
