// forcePdf: distributions of normal (compressive, tensile) and tangential contact forces in the
// solid-like and fluid-like layers (paper section 3.2). Not implemented yet (issue 5): it answers -help.

#include "dem/app/Placeholder.hpp"

int main(int argc, char* argv[]) {
    return dem::app::placeholderMain(argc, argv,
                                     {"forcePdf",
                                      "Computes the PDFs of normal and tangential forces, normalised by <m> g, in the "
                                      "solid-like and fluid-like regions (system/forcePdfDict -> "
                                      "postProcessing/forcePdf/<time>/).",
                                      true},
                                     "issue 5");
}
