// layerProfile: velocity and packing profiles in nLayers layers from the top of the base to the
// free surface, and the solid-like / fluid-like boundary (paper section 3.1); the work is in
// libs/tools (LayerProfileRun.hpp), the computing in libs/post (FrameProfile.hpp and what it includes).
//
//   layerProfile [-case DIR] [-time LIST | -latestTime] [-average] [-timeSeries] [-plot]
//                [-bagnold] [-bagnoldExclusion D] [-criterion NAME]

#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/tools/LayerProfileRun.hpp"

#include <iostream>

namespace {

constexpr char const* application = "layerProfile";

int run(int argc, char* argv[]) {
    dem::caseio::CommandLine commandLine(
        {application,
         "Computes packing fraction, velocity, granular temperature and coordination profiles over nLayers equal "
         "layers from the top of the base to the free surface, and finds the solid-like / fluid-like boundary by the "
         "paper's 5 % rule (system/layerProfileDict -> postProcessing/layerProfile/<time>/profile.dat, regions).",
         true});
    commandLine.options().add_options()
        ("average", "average the selected time folders layer by layer, with standard errors, into "
                    "postProcessing/layerProfile/average_<first>_<last>/ (instead of one profile per time; "
                    "needs two folders or more)")
        ("timeSeries", "the boundary height, flow height, surface velocity and kinetic energy against time over "
                       "the selected folders, and normalizedKE from postProcessing/energy/energy.dat, into "
                       "postProcessing/layerProfile/timeSeries/ (instead of one profile per time)")
        ("plot", "draw PNGs with gnuplot from etc/plot/ beside the tables")
        ("bagnold", "fit the Bagnold profile v = A [H^1.5 - (H - z)^1.5], and v = vs - C (H - z)^n with n free, to "
                    "each profile written (with -average: to the average) over the bulk, into bagnoldFit and "
                    "bagnoldFit.dat beside it (bagnoldFit.png with -plot)")
        ("criterion", boost::program_options::value<std::string>()->value_name("NAME"),
         "the solid-like rule instead of layerProfileDict's `criterion`: neighbourRatio (a layer is solid-like while "
         "its velocity exceeds the one below by less than the threshold of it), plugVelocity (while it is within the "
         "threshold of the plug's mean), shearRate (while its shear rate is below the threshold of the largest)")
        ("bagnoldExclusion", boost::program_options::value<double>()->value_name("D"),
         "with -bagnold: the layers whose centres lie within D <d> of the base or of the free surface are left "
         "out of the fit (default 2)");
    if (!commandLine.parse(argc, argv, std::cout)) return 0;
    dem::tools::LayerProfileOptions options;
    options.times = commandLine.timeSelection();
    options.average = commandLine.has("average");
    options.timeSeries = commandLine.has("timeSeries");
    options.plot = commandLine.has("plot");
    options.bagnold = commandLine.has("bagnold");
    if (commandLine.has("bagnoldExclusion")) options.bagnoldExclusion = commandLine.values()["bagnoldExclusion"].as<double>();
    if (commandLine.has("criterion")) options.criterion = commandLine.values()["criterion"].as<std::string>();
    return dem::tools::runLayerProfile(dem::caseio::CaseDirectory(commandLine.caseDir()), options, std::cout);
}

}  // namespace

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain(application, [&] { return run(argc, argv); });
}
