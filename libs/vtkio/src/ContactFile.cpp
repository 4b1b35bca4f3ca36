#include "dem/vtkio/ContactFile.hpp"

#include "NumberText.hpp"
#include "NumericArrays.hpp"
#include "PolyDataFile.hpp"
#include "VectorArray.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace dem::vtkio {

namespace {

std::string pairText(std::array<GrainId, 2> const& ids) {
    return std::to_string(ids[0]) + " and " + std::to_string(ids[1]);
}

}  // namespace

void writeContacts(std::filesystem::path const& file, ContactArrays const& c,
                   ParticleArrays const& p, Box const& box, FrameInfo info, WriteFormat format) {
    Index const n = c.size();

    // Two points per line: r_i and the nearest image of r_j seen from i.
    vtkNew<vtkDoubleArray> ends;
    ends->SetNumberOfComponents(3);
    ends->SetNumberOfTuples(2 * n);
    for (Index k = 0; k < n; ++k) {
        Index const i = p.find(c.ids[k][0]);
        Index const j = p.find(c.ids[k][1]);
        if (i < 0 || j < 0) {
            throw std::invalid_argument(file.string() + ": contact between grains " +
                                        pairText(c.ids[k]) + " names a grain that is not there");
        }
        Eigen::Vector3d const ri = p.position.col(i);
        Eigen::Vector3d const separation = ri - p.position.col(j);
        Eigen::Vector3d const image = box.minimumImage(separation);
        // Not across a seam: r_j itself (ri - (ri - rj) may differ from rj in the last bit).
        Eigen::Vector3d const rj =
            image == separation ? Eigen::Vector3d(p.position.col(j)) : Eigen::Vector3d(ri - image);
        ends->SetTuple(2 * k, ri.data());
        ends->SetTuple(2 * k + 1, rj.data());
    }
    vtkNew<vtkPoints> points;
    points->SetData(ends);

    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(2 * n);
    for (Index k = 0; k <= n; ++k) offsets->SetValue(k, 2 * k);
    for (Index k = 0; k < 2 * n; ++k) connectivity->SetValue(k, k);
    vtkNew<vtkCellArray> lines;
    lines->SetData(offsets, connectivity);

    vtkNew<vtkTypeInt64Array> ids;
    ids->SetName("ids");
    ids->SetNumberOfComponents(2);
    ids->SetNumberOfTuples(n);
    for (Index k = 0; k < n; ++k) {
        ids->SetTypedComponent(k, 0, c.ids[k][0]);
        ids->SetTypedComponent(k, 1, c.ids[k][1]);
    }

    vtkNew<vtkDoubleArray> normalForce;
    normalForce->SetName("normalForce");
    normalForce->SetNumberOfValues(n);
    std::copy(c.normalForce.data(), c.normalForce.data() + n, normalForce->GetPointer(0));

    vtkNew<vtkUnsignedCharArray> bridge;
    bridge->SetName("bridge");
    bridge->SetNumberOfValues(n);
    std::copy(c.bridge.begin(), c.bridge.end(), bridge->GetPointer(0));

    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    vtkCellData* data = poly->GetCellData();
    data->AddArray(ids);
    data->AddArray(normalForce);
    data->AddArray(detail::vectorArray("tangentialForce", c.tangentialForce));
    data->AddArray(detail::vectorArray("tangentialSpring", c.tangentialSpring));
    data->AddArray(bridge);
    if (c.rolling) data->AddArray(detail::vectorArray("rollingTorque", c.rollingTorque));

    detail::writePolyData(file, poly, info, format);
}

ContactFrame readContactsFrame(std::filesystem::path const& file) {
    using detail::fail;
    vtkSmartPointer<vtkPolyData> poly = detail::readPolyData(file);
    vtkIdType const n = poly->GetNumberOfCells();
    vtkCellData* data = poly->GetCellData();

    vtkDataArray* idsArray = detail::requireArray(file, data, "cell", "ids", "Int64", 2, n);
    vtkDataArray* normalArray =
        detail::requireArray(file, data, "cell", "normalForce", "Float64", 1, n);
    vtkDataArray* tangentialArray =
        detail::requireArray(file, data, "cell", "tangentialForce", "Float64", 3, n);
    vtkDataArray* springArray =
        detail::requireArray(file, data, "cell", "tangentialSpring", "Float64", 3, n);
    vtkDataArray* bridgeArray = detail::requireArray(file, data, "cell", "bridge", "UInt8", 1, n);

    ContactFrame frame;
    ContactArrays& c = frame.contacts;
    c.resize(n);

    detail::IntegerValues const ids = detail::toIntegers(idsArray);
    if (ids.firstBad) {
        fail(file, "ids of contact " + std::to_string(*ids.firstBad / 2) + " include " +
                       ids.badText + " (must be integers)");
    }
    std::set<std::pair<GrainId, GrainId>> seen;
    for (vtkIdType k = 0; k < n; ++k) {
        c.ids[k] = {ids.values[2 * k], ids.values[2 * k + 1]};
        if (c.ids[k][0] == c.ids[k][1]) {
            fail(file, "contact " + std::to_string(k) + " joins grain " +
                           std::to_string(c.ids[k][0]) + " to itself");
        }
        auto const key = std::minmax(c.ids[k][0], c.ids[k][1]);
        if (!seen.insert(key).second) {
            fail(file, "contact between grains " + pairText(c.ids[k]) + " is listed twice");
        }
    }

    std::vector<double> const normal = detail::toDoubles(normalArray);
    std::copy(normal.begin(), normal.end(), c.normalForce.data());
    std::vector<double> const tangential = detail::toDoubles(tangentialArray);
    std::copy(tangential.begin(), tangential.end(), c.tangentialForce.data());
    std::vector<double> const spring = detail::toDoubles(springArray);
    std::copy(spring.begin(), spring.end(), c.tangentialSpring.data());
    // A law with rolling resistance's history: optional (files of the other laws have none).
    c.rolling = data->GetArray("rollingTorque") != nullptr;
    if (c.rolling) {
        std::vector<double> const rolling =
            detail::toDoubles(detail::requireArray(file, data, "cell", "rollingTorque", "Float64", 3, n));
        std::copy(rolling.begin(), rolling.end(), c.rollingTorque.data());
    }

    detail::IntegerValues const bridge = detail::toIntegers(bridgeArray);
    for (vtkIdType k = 0; k < n; ++k) {
        std::string const pair = "contact between grains " + pairText(c.ids[k]);
        if (bridge.firstBad && *bridge.firstBad == k) {
            fail(file, "bridge of " + pair + " is " + bridge.badText + " (must be 0 or 1)");
        }
        std::int64_t const flag = bridge.values[k];
        if (flag != 0 && flag != 1) {
            fail(file, "bridge of " + pair + " is " + std::to_string(flag) + " (must be 0 or 1)");
        }
        c.bridge[k] = static_cast<std::uint8_t>(flag);
        if (!std::isfinite(c.normalForce[k]))
            fail(file, "normalForce of " + pair + " is not finite");
        if (!c.tangentialForce.col(k).allFinite()) {
            fail(file, "tangentialForce of " + pair + " is not finite");
        }
        if (!c.tangentialSpring.col(k).allFinite()) {
            fail(file, "tangentialSpring of " + pair + " is not finite");
        }
        if (!c.rollingTorque.col(k).allFinite()) {
            fail(file, "rollingTorque of " + pair + " is not finite");
        }
    }

    detail::FrameFields const fields = detail::readFrameFields(file, poly->GetFieldData());
    frame.hasTime = fields.time.has_value();
    frame.hasStep = fields.step.has_value();
    frame.info.time = fields.time.value_or(0.0);
    frame.info.step = fields.step.value_or(0);
    return frame;
}

ContactArrays readContacts(std::filesystem::path const& file) {
    return readContactsFrame(file).contacts;
}

}  // namespace dem::vtkio
