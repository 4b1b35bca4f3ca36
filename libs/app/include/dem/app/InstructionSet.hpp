#pragma once
/// \file InstructionSet.hpp
/// Which instruction set a time-loop application runs with, and the run-time choice of a portable
/// build (docs/user/getting-started.md, "One build for every x86-64 processor").
///
/// A portable build (-DDEM_NATIVE=OFF) also builds packGenerator, baseGlue and wetFlowSolver
/// for the x86-64 levels of DEM_INSTRUCTION_SET_VARIANTS (x86-64-v3: AVX2 and FMA; x86-64-v4:
/// AVX-512) into bin/<level>/. Its own executables, built for the x86-64 baseline, start the best
/// of these that the processor runs, in place of themselves (execv: the same process, arguments
/// and environment, so under mpirun too), before they read anything. The environment variable
/// DEM_INSTRUCTION_SET picks one instead: `best` (the default), `baseline`, or a level's name.

#include <string>

namespace dem::app {

/// What this executable was compiled for, for the start-up report: "x86-64-v4 (AVX-512, 8
/// doubles a lane)", "native (AVX2, 4 doubles a lane)", "x86-64 baseline (SSE2, 2 doubles a lane)".
std::string instructionSetDescription();

/// A portable build's executable: replaces this process by bin/<level>/<application> for the
/// level DEM_INSTRUCTION_SET names, or by the best one built that the processor runs; returns
/// where the baseline is to run (asked for, or no level built that the processor runs). Any other
/// build (native, or a level's variant) returns where DEM_INSTRUCTION_SET is unset, `best` or
/// names what this executable is. Throws caseio::InputError for a value it cannot honour (an
/// unknown name, a level this processor lacks or that was not built), with the valid choices.
/// `argv`: main's, passed on unchanged.
void enterInstructionSet(std::string const& application, char* argv[]);

}  // namespace dem::app
