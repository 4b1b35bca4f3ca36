// baseGlue: the paper's sample preparation, part 2 (section 2.2): periodic sides, a rough base of
// glued grains, settling under gravity. See BaseGlueRun.hpp.

#include "dem/app/BaseGlueRun.hpp"
#include "dem/app/InstructionSet.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"

#include <iostream>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("baseGlue", [&] {
        // A portable build runs its variant for this processor in place of this process.
        dem::app::enterInstructionSet("baseGlue", argv);
        dem::caseio::CommandLine commandLine({"baseGlue",
                                              "Turns the compacted box of constant/packing into the flow sample: periodic "
                                              "lateral boundaries with the box's lengths, a rough base of glued grains, "
                                              "settling under gravity perpendicular to the base "
                                              "(system/baseGlueDict -> constant/domain and 0/).",
                                              false});
        commandLine.options().add_options()("overwrite", "replace an existing 0/ and constant/domain")("quiet", "no progress lines");
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        dem::caseio::CaseDirectory const run(commandLine.caseDir());
        return dem::app::runBaseGlue(run, std::cout, std::cerr, {commandLine.has("overwrite"), commandLine.has("quiet")});
    });
}
