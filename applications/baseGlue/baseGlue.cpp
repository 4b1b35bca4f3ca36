// baseGlue: the paper's sample preparation, part 2 (section 2.2): periodic sides, a rough base of
// glued grains, settling under gravity. Not implemented yet (issue 4): it answers -help.

#include "dem/app/Placeholder.hpp"

int main(int argc, char* argv[]) {
    return dem::app::placeholderMain(argc, argv,
                                     {"baseGlue",
                                      "Turns the compacted box of constant/packing into the flow sample: periodic "
                                      "lateral boundaries, a rough base of glued grains, settling under gravity "
                                      "(system/baseGlueDict -> constant/domain and 0/).",
                                      false},
                                     "issue 4");
}
