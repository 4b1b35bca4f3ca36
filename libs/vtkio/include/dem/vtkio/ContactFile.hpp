#pragma once
/// \file ContactFile.hpp
/// contacts.vtp: one VTK XML PolyData line cell per interacting pair (docs/user/case-format.md,
/// "Time folders").
///
/// Cell arrays (the contract): `ids` Int64 x2, `normalForce` Float64, `tangentialForce`
/// Float64 x3, `tangentialSpring` Float64 x3, `bridge` UInt8, and for a law with rolling
/// resistance `rollingTorque` Float64 x3; field data `time` Float64 and `step` Int64. Each line has its own two points: the centre of the first grain i and the
/// nearest image of the second grain j seen from i, r_i - box.minimumImage(r_i - r_j), so a pair
/// across a periodic boundary is drawn as a short line over the seam, not across the box.

#include "dem/core/Box.hpp"
#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/vtkio/FrameInfo.hpp"
#include "dem/vtkio/WriteFormat.hpp"

#include <filesystem>

namespace dem::vtkio {

/// Write the pairs of c, drawn between the centres of the grains of p that they name, replacing
/// file atomically. Throws std::invalid_argument if a pair names a grain id that p does not have,
/// std::runtime_error (std::system_error from caseio::writeFileAtomically) naming the file if
/// it cannot be written.
void writeContacts(std::filesystem::path const& file, ContactArrays const& c,
                   ParticleArrays const& p, Box const& box, FrameInfo info, WriteFormat format);

/// What readContactsFrame found: the pairs, and the field data where the file has it.
struct ContactFrame {
    ContactArrays contacts;
    FrameInfo info;        ///< zero where the file lacks `time` / `step`
    bool hasTime = false;  ///< the file has field data `time`
    bool hasStep = false;  ///< the file has field data `step`
};

/// Read a contacts.vtp. As strict as readParticles: every contract cell array must be present
/// with its component count (any numeric storage type is converted); ids must be integers,
/// forces and springs finite, bridge 0 or 1; a pair may not join a grain to itself or appear
/// twice. Whether the ids name grains of a particles.vtp is for the caller to check.
/// The line geometry is not read. Throws caseio::InputError "<file>: <what is wrong>".
ContactFrame readContactsFrame(std::filesystem::path const& file);

/// readContactsFrame(file).contacts.
ContactArrays readContacts(std::filesystem::path const& file);

}  // namespace dem::vtkio
