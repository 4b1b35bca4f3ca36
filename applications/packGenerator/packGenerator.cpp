// packGenerator: the paper's sample preparation, part 1 (section 2.2): a polydisperse packing
// compacted isotropically in a box. Not implemented yet (issue 4): it answers -help.

#include "dem/app/Placeholder.hpp"

int main(int argc, char* argv[]) {
    return dem::app::placeholderMain(argc, argv,
                                     {"packGenerator",
                                      "Generates nGrains grains with diameters uniform by volume on [dMin, dMax] and "
                                      "compacts them isotropically by six servo-controlled walls at confiningStress "
                                      "(system/packGeneratorDict -> constant/packing/particles.vtp).",
                                      false},
                                     "issue 4");
}
