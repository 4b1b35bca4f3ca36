#pragma once
/// \file ParticleFile.hpp
/// particles.vtp: one VTK XML PolyData point per grain (docs/user/case-format.md, "Time folders").
///
/// Point arrays (the contract): `id` Int64, `radius` Float64, `velocity` Float64 x3,
/// `angularVelocity` Float64 x3, `fixed` UInt8; field data `time` Float64 and `step` Int64.
/// Each point also carries a vertex cell so that ParaView draws it.

#include "dem/core/ParticleArrays.hpp"
#include "dem/vtkio/FrameInfo.hpp"
#include "dem/vtkio/WriteFormat.hpp"

#include <filesystem>

namespace dem::vtkio {

/// Write the grains of p (centre, id, radius, velocity, angularVelocity, fixed; and, beyond the
/// contract, `force` and `torque` Float64 x3: the contact forces, which the solver stores without
/// gravity, and torques of the last step, which a bit-exact restart needs) and the frame info to
/// file, replacing it atomically (a reader never sees a half-written file).
/// Without `withForces` the file has no `force` and `torque` (as a hand-made or baseGlue's start,
/// which a run begins by computing them): copied files keep what their original had.
/// Throws std::runtime_error (std::system_error from caseio::writeFileAtomically) naming the
/// file if it cannot be written.
void writeParticles(std::filesystem::path const& file, ParticleArrays const& p, FrameInfo info,
                    WriteFormat format, bool withForces = true);

/// What readParticles found: the grains, and the field data where the file has it.
struct ParticleFrame {
    ParticleArrays particles;  ///< mass, invMass and invInertia are zero (set from the density)
    FrameInfo info;            ///< zero where the file lacks `time` / `step`
    bool hasTime = false;      ///< the file has field data `time`
    bool hasStep = false;      ///< the file has field data `step`
    bool hasOrigin = false;    ///< the file has field data `originTime` and `originStep`
    bool hasForces = false;    ///< the file has point arrays `force` and `torque` (a restart)
};

/// Read a particles.vtp written by writeParticles or by hand with any VTK tool. Any numeric
/// storage type is accepted for each array (e.g. Int32 ids, Float32 radii) and converted; every
/// contract array must be present with its component count. Ids must be integers and unique,
/// fixed 0 or 1, radius finite and > 0, positions and velocities finite. Extra arrays are ignored.
/// Throws caseio::InputError "<file>: <what is wrong>" for any problem, including a missing,
/// empty, truncated or non-PolyData file; VTK's own diagnostics are kept off the terminal.
ParticleFrame readParticles(std::filesystem::path const& file);

}  // namespace dem::vtkio
