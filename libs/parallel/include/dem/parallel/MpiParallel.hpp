#pragma once
/// \file MpiParallel.hpp
/// app::Parallel and solver::Domain over MPI (docs/developer/parallel.md). The header names no MPI
/// type: a program that runs in parallel opens an MpiSession in main() and hands its parallel()
/// to the run.

#include "dem/app/Parallel.hpp"

#include <memory>

namespace dem::parallel {

/// MPI_Init_thread on construction (threads: funneled, OpenMP's teams call no MPI), MPI_Finalize
/// on destruction.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(MpiSession const&) = delete;
    MpiSession& operator=(MpiSession const&) = delete;

    /// The ranks of MPI_COMM_WORLD.
    app::Parallel& parallel();

private:
    std::unique_ptr<app::Parallel> world_;
};

}  // namespace dem::parallel
