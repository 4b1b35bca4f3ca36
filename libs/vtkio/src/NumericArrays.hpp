#pragma once
/// \file NumericArrays.hpp
/// Reading VTK data arrays of any numeric storage type, with the contract's checks and messages.
/// Private to dem_vtkio (it includes VTK).

#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkType.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dem::vtkio::detail {

/// Call visit(values, count) with the array's values as a typed pointer, whatever numeric type it
/// stores. Returns false (without calling) for a non-numeric type such as Bit.
template <class Visitor>
bool visitNumeric(vtkDataArray* array, Visitor&& visit) {
    void* data = array->GetNumberOfValues() > 0 ? array->GetVoidPointer(0) : nullptr;
    vtkIdType const count = array->GetNumberOfValues();
    switch (array->GetDataType()) {
        case VTK_FLOAT: visit(static_cast<float const*>(data), count); return true;
        case VTK_DOUBLE: visit(static_cast<double const*>(data), count); return true;
        case VTK_CHAR: visit(static_cast<char const*>(data), count); return true;
        case VTK_SIGNED_CHAR: visit(static_cast<signed char const*>(data), count); return true;
        case VTK_UNSIGNED_CHAR: visit(static_cast<unsigned char const*>(data), count); return true;
        case VTK_SHORT: visit(static_cast<short const*>(data), count); return true;
        case VTK_UNSIGNED_SHORT:
            visit(static_cast<unsigned short const*>(data), count);
            return true;
        case VTK_INT: visit(static_cast<int const*>(data), count); return true;
        case VTK_UNSIGNED_INT: visit(static_cast<unsigned int const*>(data), count); return true;
        case VTK_LONG: visit(static_cast<long const*>(data), count); return true;
        case VTK_UNSIGNED_LONG: visit(static_cast<unsigned long const*>(data), count); return true;
        case VTK_LONG_LONG: visit(static_cast<long long const*>(data), count); return true;
        case VTK_UNSIGNED_LONG_LONG:
            visit(static_cast<unsigned long long const*>(data), count);
            return true;
        case VTK_ID_TYPE: visit(static_cast<vtkIdType const*>(data), count); return true;
        default: return false;
    }
}

/// The VTK XML name of a data type ("Float64", "Int32", "UInt8", "String"...).
std::string xmlTypeName(int vtkDataType);

/// Builds the one user-facing message of a bad file: "<file>: <what>".
[[noreturn]] void fail(std::filesystem::path const& file, std::string const& what);

/// The array `name` of a point or cell data block, checked against the contract: present,
/// numeric, with `components` components and `tuples` tuples. `where` is "point" or "cell" and
/// `expectedType` the contract's type ("Float64"), both for the messages.
vtkDataArray* requireArray(std::filesystem::path const& file, vtkDataSetAttributes* data,
                           std::string_view where, std::string_view name,
                           std::string_view expectedType, int components, vtkIdType tuples);

/// Every value of a numeric array as a double (exact for every type but 64-bit integers beyond
/// 2^53, which no float-valued contract array should hold).
std::vector<double> toDoubles(vtkDataArray* array);

/// Every value of a numeric array as an exact 64-bit integer. A value that is not an integer
/// (1.5, NaN) or does not fit is reported by its value index and text; values then stays partial.
struct IntegerValues {
    std::vector<std::int64_t> values;
    std::optional<vtkIdType> firstBad;  ///< index of the first value that is not an int64
    std::string badText;                ///< that value as text
};
IntegerValues toIntegers(vtkDataArray* array);

/// What the field data says about the frame: `time` (a finite number) and `step` (an integer),
/// each optional, each with one value if present.
struct FrameFields {
    std::optional<double> time;
    std::optional<std::int64_t> step;
    std::optional<double> originTime;
    std::optional<std::int64_t> originStep;
};
FrameFields readFrameFields(std::filesystem::path const& file, vtkFieldData* fieldData);

}  // namespace dem::vtkio::detail
