#pragma once
/// \file VectorArray.hpp
/// A 3 x N Eigen matrix as an N x 3 VTK array. Private to dem_vtkio.

#include <Eigen/Core>

#include <vtkDoubleArray.h>
#include <vtkSmartPointer.h>

#include <algorithm>

namespace dem::vtkio::detail {

/// The memory layouts are the same (column-major Eigen, tuple-major VTK), so this is one copy.
inline vtkSmartPointer<vtkDoubleArray> vectorArray(char const* name, Eigen::Matrix3Xd const& m) {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(m.cols());
    std::copy(m.data(), m.data() + m.size(), array->GetPointer(0));
    return array;
}

}  // namespace dem::vtkio::detail
