#pragma once
/// \file PolyDataFile.hpp
/// Whole-file VTK XML PolyData I/O shared by particles.vtp and contacts.vtp: the writer settings
/// of each WriteFormat, the frame's field data, and a reader that turns every failure into one
/// InputError while keeping VTK's own messages off the terminal. Private to dem_vtkio.

#include "dem/vtkio/FrameInfo.hpp"
#include "dem/vtkio/WriteFormat.hpp"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>

namespace dem::vtkio::detail {

/// Add the field data `time` (Float64) and `step` (Int64) to poly, write it in the given format
/// and replace file atomically. Throws std::runtime_error naming the file on failure.
void writePolyData(std::filesystem::path const& file, vtkPolyData* poly, FrameInfo info,
                   WriteFormat format);

/// Read a VTK XML PolyData file. Throws caseio::InputError "<file>: cannot read file (...)" if
/// the file is missing, empty, of another VTK dataset type, not VTK XML or damaged.
vtkSmartPointer<vtkPolyData> readPolyData(std::filesystem::path const& file);

}  // namespace dem::vtkio::detail
