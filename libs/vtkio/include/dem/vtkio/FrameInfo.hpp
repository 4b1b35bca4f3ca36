#pragma once
/// \file FrameInfo.hpp
/// The field data of a particles.vtp or contacts.vtp: when the frame was taken.

#include <cstdint>

namespace dem::vtkio {

/// Stored as the field-data arrays `time` (Float64, 1 tuple) and `step` (Int64, 1 tuple).
struct FrameInfo {
    double time = 0;        ///< simulated time [s]
    std::int64_t step = 0;  ///< time-step count since the start of the run
};

}  // namespace dem::vtkio
