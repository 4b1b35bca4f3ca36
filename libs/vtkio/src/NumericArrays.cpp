#include "NumericArrays.hpp"

#include "NumberText.hpp"

#include "dem/caseio/InputError.hpp"

#include <vtkAbstractArray.h>

#include <cmath>
#include <limits>
#include <type_traits>

namespace dem::vtkio::detail {

std::string xmlTypeName(int vtkDataType) {
    switch (vtkDataType) {
        case VTK_FLOAT: return "Float32";
        case VTK_DOUBLE: return "Float64";
        case VTK_CHAR:
        case VTK_SIGNED_CHAR: return "Int8";
        case VTK_UNSIGNED_CHAR: return "UInt8";
        case VTK_SHORT: return "Int16";
        case VTK_UNSIGNED_SHORT: return "UInt16";
        case VTK_INT: return "Int32";
        case VTK_UNSIGNED_INT: return "UInt32";
        case VTK_LONG: return sizeof(long) == 8 ? "Int64" : "Int32";
        case VTK_UNSIGNED_LONG: return sizeof(long) == 8 ? "UInt64" : "UInt32";
        case VTK_LONG_LONG:
        case VTK_ID_TYPE: return "Int64";
        case VTK_UNSIGNED_LONG_LONG: return "UInt64";
        case VTK_BIT: return "Bit";
        case VTK_STRING: return "String";
        default: return vtkImageScalarTypeNameMacro(vtkDataType);
    }
}

void fail(std::filesystem::path const& file, std::string const& what) {
    throw caseio::InputError(file.string() + ": " + what);
}

namespace {

std::string componentText(int components) {
    return std::to_string(components) + (components == 1 ? " component" : " components");
}

}  // namespace

vtkDataArray* requireArray(std::filesystem::path const& file, vtkDataSetAttributes* data,
                           std::string_view where, std::string_view name,
                           std::string_view expectedType, int components, vtkIdType tuples) {
    std::string const label = std::string(where) + " array '" + std::string(name) + "'";
    vtkAbstractArray* abstract = data ? data->GetAbstractArray(std::string(name).c_str()) : nullptr;
    if (!abstract) {
        fail(file, "missing " + label + " (expected " + std::string(expectedType) + ", " +
                       componentText(components) + ")");
    }
    auto* array = vtkDataArray::SafeDownCast(abstract);
    if (!array || !visitNumeric(array, [](auto const*, vtkIdType) {})) {
        fail(file, label + " has type " + xmlTypeName(abstract->GetDataType()) +
                       ", expected a number type (" + std::string(expectedType) + ")");
    }
    if (array->GetNumberOfComponents() != components) {
        fail(file, label + " has " + componentText(array->GetNumberOfComponents()) + ", expected " +
                       std::to_string(components));
    }
    if (array->GetNumberOfTuples() != tuples) {
        fail(file, label + " has " + std::to_string(array->GetNumberOfTuples()) +
                       " tuples, expected " + std::to_string(tuples) + " (one per " +
                       std::string(where) + ")");
    }
    return array;
}

std::vector<double> toDoubles(vtkDataArray* array) {
    std::vector<double> out;
    visitNumeric(array,
                 [&](auto const* values, vtkIdType count) { out.assign(values, values + count); });
    return out;
}

IntegerValues toIntegers(vtkDataArray* array) {
    IntegerValues out;
    visitNumeric(array, [&](auto const* values, vtkIdType count) {
        using T = std::remove_cv_t<std::remove_pointer_t<decltype(values)>>;
        out.values.resize(static_cast<std::size_t>(count));
        for (vtkIdType k = 0; k < count; ++k) {
            T const v = values[k];
            if constexpr (std::is_floating_point_v<T>) {
                // An integral value inside [-2^63, 2^63): both bounds are exact doubles.
                double const x = static_cast<double>(v);
                bool const integral = std::isfinite(x) && std::floor(x) == x &&
                                      x >= -9223372036854775808.0 && x < 9223372036854775808.0;
                if (!integral) {
                    out.firstBad = k;
                    out.badText = shortestText(x);
                    return;
                }
                out.values[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(x);
            } else if constexpr (std::is_unsigned_v<T> && sizeof(T) == 8) {
                if (v > static_cast<T>(std::numeric_limits<std::int64_t>::max())) {
                    out.firstBad = k;
                    out.badText = std::to_string(v);
                    return;
                }
                out.values[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(v);
            } else {
                out.values[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(v);
            }
        }
    });
    return out;
}

namespace {

/// The one number of field-data array `name`, or nothing if the array is absent.
vtkDataArray* singleValueArray(std::filesystem::path const& file, vtkFieldData* fieldData,
                               char const* name, std::string_view expectedType) {
    vtkAbstractArray* abstract = fieldData ? fieldData->GetAbstractArray(name) : nullptr;
    if (!abstract) return nullptr;
    auto* array = vtkDataArray::SafeDownCast(abstract);
    if (!array || !visitNumeric(array, [](auto const*, vtkIdType) {}) ||
        array->GetNumberOfValues() != 1) {
        fail(file, "field data '" + std::string(name) + "' must hold one number (" +
                       std::string(expectedType) + "), found " +
                       std::to_string(abstract->GetNumberOfValues()) + " values of type " +
                       xmlTypeName(abstract->GetDataType()));
    }
    return array;
}

}  // namespace

FrameFields readFrameFields(std::filesystem::path const& file, vtkFieldData* fieldData) {
    FrameFields fields;
    if (vtkDataArray* time = singleValueArray(file, fieldData, "time", "Float64")) {
        double const t = toDoubles(time).front();
        if (!std::isfinite(t)) fail(file, "field data 'time' is " + shortestText(t));
        fields.time = t;
    }
    if (vtkDataArray* step = singleValueArray(file, fieldData, "step", "Int64")) {
        IntegerValues const s = toIntegers(step);
        if (s.firstBad) fail(file, "field data 'step' is " + s.badText + " (must be an integer)");
        fields.step = s.values.front();
    }
    if (vtkDataArray* origin = singleValueArray(file, fieldData, "originTime", "Float64")) {
        double const t = toDoubles(origin).front();
        if (!std::isfinite(t)) fail(file, "field data 'originTime' is " + shortestText(t));
        fields.originTime = t;
    }
    if (vtkDataArray* origin = singleValueArray(file, fieldData, "originStep", "Int64")) {
        IntegerValues const s = toIntegers(origin);
        if (s.firstBad) fail(file, "field data 'originStep' is " + s.badText + " (must be an integer)");
        fields.originStep = s.values.front();
    }
    return fields;
}

}  // namespace dem::vtkio::detail
