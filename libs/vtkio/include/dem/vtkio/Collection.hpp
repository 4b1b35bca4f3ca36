#pragma once
/// \file Collection.hpp
/// ParaView collections: particles.pvd and contacts.pvd in the case root list the .vtp files of
/// every time folder with their time values, so ParaView opens the run as one time series.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dem::vtkio {

/// Write a .pvd (`<VTKFile type="Collection">`) with one `<DataSet timestep=... file=...>` per
/// entry (time value, file path relative to the .pvd such as "0.01/particles.vtp"), in the
/// given order. Times are written in shortest round-trip form, so they read back exactly.
/// The file is replaced atomically (caseio::writeFileAtomically). Throws std::runtime_error
/// (std::system_error) naming the file if it cannot be written.
void writeCollection(std::filesystem::path const& pvdFile,
                     std::vector<std::pair<double, std::string>> const& entries);

/// Rewrite caseRoot/particles.pvd and caseRoot/contacts.pvd from a time listing (time value,
/// folder name relative to caseRoot): each lists, sorted by time, the folders that hold its
/// .vtp (or, where there is none, its .pvtp: a parallel run's pieces). A collection that would list nothing is not written, and a stale one is removed.
void updateCollections(std::filesystem::path const& caseRoot,
                       std::vector<std::pair<double, std::string>> const& timeFolders);

}  // namespace dem::vtkio

namespace dem::vtkio {

/// A parallel run's frame as one data set for ParaView: `pvtpFile` (a .pvtp, VTK's PPolyData)
/// lists `pieces` (paths relative to the .pvtp's folder, such as
/// "../../processor1/0.01/particles.vtp") and declares the point, cell and point-coordinate arrays
/// of `firstPiece`, which every piece shares. Written atomically.
void writePieces(std::filesystem::path const& pvtpFile, std::filesystem::path const& firstPiece,
                 std::vector<std::string> const& pieces);

}  // namespace dem::vtkio
