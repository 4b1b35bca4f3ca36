#pragma once
/// \file FrameInfo.hpp
/// The field data of a particles.vtp or contacts.vtp: when the frame was taken.

#include <cstdint>

namespace dem::vtkio {

/// Stored as the field-data arrays `time` (Float64, 1 tuple) and `step` (Int64, 1 tuple), and,
/// beyond the contract, the solver clock's origin `originTime` (Float64) and `originStep`
/// (Int64), so that a restarted run computes t(step) = originTime + (step - originStep) dt
/// exactly as the uninterrupted run did.
struct FrameInfo {
    double time = 0;              ///< simulated time [s]
    std::int64_t step = 0;        ///< time-step count since the start of the run
    double originTime = 0;        ///< the clock's origin time [s]
    std::int64_t originStep = 0;  ///< the clock's origin step
};

}  // namespace dem::vtkio
