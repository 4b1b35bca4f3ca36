// wetFlowSolver: the wet granular flow down the rough incline (paper section 3).
// Reads the case, starts from the latest time folder, runs to endTime; see FlowRun.hpp.

#include "dem/app/FlowRun.hpp"
#include "dem/app/InstructionSet.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/caseio/InputError.hpp"

#ifdef DEM_HAVE_MPI
#include "dem/parallel/MpiParallel.hpp"
#endif

#include <boost/program_options.hpp>

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

int main(int argc, char* argv[]) {
#ifdef DEM_HAVE_MPI
    // MPI lives as long as main: a parallel run's ranks finalize after the run, whatever its end.
    std::unique_ptr<dem::parallel::MpiSession> mpi;
#endif
    // The ranks other than 0 of a parallel run print only their own failures.
    std::ostringstream quiet;
    bool rankZero = true;
    int const status = dem::caseio::guardedMain("wetFlowSolver", [&] {
        // A portable build runs its variant for this processor in place of this process.
        dem::app::enterInstructionSet("wetFlowSolver", argv);
        dem::caseio::CommandLine commandLine({"wetFlowSolver",
                                              "Runs the DEM flow of wet (or dry) grains down the rough periodic incline "
                                              "from the latest time folder to endTime, writing time folders, "
                                              "particles.pvd/contacts.pvd and postProcessing/energy/energy.dat.",
                                              false});
        commandLine.options().add_options()("quiet", "no progress lines")(
            "perturb", boost::program_options::value<long long>()->value_name("K"),
            "start realization K >= 1 of an ensemble: the start velocities times 1 + 1e-12 u, u uniform in [-1, 1) from "
            "seed K (the flow's chaos makes of it another realization); leave it out to restart that realization")(
            "parallel",
            "one rank of a decomposed run (mpirun -np N wetFlowSolver -parallel, N = numberOfSubdomains of "
            "system/decomposeParDict; decomposeCase first): each rank runs its processor<k>/ folder");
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
        if (commandLine.has("parallel")) {
#ifdef DEM_HAVE_MPI
            mpi = std::make_unique<dem::parallel::MpiSession>(argc, argv);
            options.parallel = &mpi->parallel();
            rankZero = options.parallel->rank() == 0;
#else
            throw dem::caseio::InputError(
                "-parallel: this wetFlowSolver was built without MPI; install Open MPI (libopenmpi-dev openmpi-bin, "
                "etc/installDependencies) and build again (./Allwmake)");
#endif
        }
        dem::caseio::CaseDirectory const run(commandLine.caseDir());
        return dem::app::runFlowSolver(run, rankZero ? std::cout : quiet, std::cerr, options);
    });
    return status;
}
