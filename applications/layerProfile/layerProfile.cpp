// layerProfile: velocity and packing profiles in nLayers layers, and the solid-like / fluid-like
// boundary by the paper's 5 % rule (section 3.1). Not implemented yet (issue 5): it answers -help.

#include "dem/app/Placeholder.hpp"

int main(int argc, char* argv[]) {
    return dem::app::placeholderMain(argc, argv,
                                     {"layerProfile",
                                      "Computes packing fraction and velocity profiles over nLayers layers of the flow "
                                      "and finds the solid-like / fluid-like boundary "
                                      "(system/layerProfileDict -> postProcessing/layerProfile/<time>/).",
                                      true},
                                     "issue 5");
}
