#include "dem/vtkio/ParticleFile.hpp"

#include "NumberText.hpp"
#include "NumericArrays.hpp"
#include "PolyDataFile.hpp"
#include "VectorArray.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <string>
#include <unordered_set>

namespace dem::vtkio {

void writeParticles(std::filesystem::path const& file, ParticleArrays const& p, FrameInfo info,
                    WriteFormat format, bool withForces) {
    Index const n = p.size();

    vtkNew<vtkPoints> points;
    points->SetData(detail::vectorArray("Points", p.position));

    // One vertex cell per point: offsets 0..n, connectivity 0..n-1.
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    for (Index i = 0; i < n; ++i) {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);

    vtkNew<vtkTypeInt64Array> id;
    id->SetName("id");
    id->SetNumberOfValues(n);
    std::copy(p.id.begin(), p.id.end(), id->GetPointer(0));

    vtkNew<vtkDoubleArray> radius;
    radius->SetName("radius");
    radius->SetNumberOfValues(n);
    std::copy(p.radius.data(), p.radius.data() + n, radius->GetPointer(0));

    vtkNew<vtkUnsignedCharArray> fixed;
    fixed->SetName("fixed");
    fixed->SetNumberOfValues(n);
    std::copy(p.fixed.begin(), p.fixed.end(), fixed->GetPointer(0));

    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(verts);
    vtkPointData* data = poly->GetPointData();
    data->AddArray(id);
    data->AddArray(radius);
    data->AddArray(detail::vectorArray("velocity", p.velocity));
    data->AddArray(detail::vectorArray("angularVelocity", p.angularVelocity));
    data->AddArray(fixed);
    if (withForces) {
        data->AddArray(detail::vectorArray("force", p.force));
        data->AddArray(detail::vectorArray("torque", p.torque));
    }

    detail::writePolyData(file, poly, info, format);
}

ParticleFrame readParticles(std::filesystem::path const& file) {
    using detail::fail;
    vtkSmartPointer<vtkPolyData> poly = detail::readPolyData(file);
    vtkIdType const n = poly->GetNumberOfPoints();
    vtkPointData* data = poly->GetPointData();

    vtkDataArray* idArray = detail::requireArray(file, data, "point", "id", "Int64", 1, n);
    vtkDataArray* radiusArray =
        detail::requireArray(file, data, "point", "radius", "Float64", 1, n);
    vtkDataArray* velocityArray =
        detail::requireArray(file, data, "point", "velocity", "Float64", 3, n);
    vtkDataArray* angularArray =
        detail::requireArray(file, data, "point", "angularVelocity", "Float64", 3, n);
    vtkDataArray* fixedArray = detail::requireArray(file, data, "point", "fixed", "UInt8", 1, n);

    ParticleFrame frame;
    ParticleArrays& p = frame.particles;
    p.resize(n);

    detail::IntegerValues ids = detail::toIntegers(idArray);
    if (ids.firstBad) {
        fail(file, "id of point " + std::to_string(*ids.firstBad) + " is " + ids.badText +
                       " (must be an integer)");
    }
    p.id = std::move(ids.values);
    std::unordered_set<GrainId> seen;
    seen.reserve(static_cast<std::size_t>(n));
    for (GrainId gid : p.id) {
        if (!seen.insert(gid).second) fail(file, "duplicate grain id " + std::to_string(gid));
    }
    auto const grain = [&](vtkIdType i) { return "grain " + std::to_string(p.id[i]); };

    if (n > 0) {
        std::vector<double> const position = detail::toDoubles(poly->GetPoints()->GetData());
        std::copy(position.begin(), position.end(), p.position.data());
    }
    std::vector<double> const radius = detail::toDoubles(radiusArray);
    std::copy(radius.begin(), radius.end(), p.radius.data());
    std::vector<double> const velocity = detail::toDoubles(velocityArray);
    std::copy(velocity.begin(), velocity.end(), p.velocity.data());
    std::vector<double> const angular = detail::toDoubles(angularArray);
    std::copy(angular.begin(), angular.end(), p.angularVelocity.data());

    detail::IntegerValues const fixed = detail::toIntegers(fixedArray);
    for (vtkIdType i = 0; i < n; ++i) {
        if (fixed.firstBad && *fixed.firstBad == i) {
            fail(file, "fixed of " + grain(i) + " is " + fixed.badText + " (must be 0 or 1)");
        }
        std::int64_t const flag = fixed.values[i];
        if (flag != 0 && flag != 1) {
            fail(file,
                 "fixed of " + grain(i) + " is " + std::to_string(flag) + " (must be 0 or 1)");
        }
        p.fixed[i] = static_cast<std::uint8_t>(flag);

        double const r = p.radius[i];
        if (!(r > 0) || !std::isfinite(r)) {
            fail(file, "radius of " + grain(i) + " is " + detail::shortestText(r) +
                           " (must be > 0 and finite)");
        }
        if (!p.position.col(i).allFinite())
            fail(file, "position of " + grain(i) + " is not finite");
        if (!p.velocity.col(i).allFinite())
            fail(file, "velocity of " + grain(i) + " is not finite");
        if (!p.angularVelocity.col(i).allFinite()) {
            fail(file, "angularVelocity of " + grain(i) + " is not finite");
        }
    }

    // The restart extras: forces and torques of the last step, both or neither.
    bool const hasForce = data->GetArray("force") != nullptr;
    bool const hasTorque = data->GetArray("torque") != nullptr;
    if (hasForce != hasTorque) {
        fail(file, std::string("point array '") + (hasForce ? "torque" : "force") +
                       "' is missing (a restart needs both force and torque)");
    }
    if (hasForce) {
        std::vector<double> const force =
            detail::toDoubles(detail::requireArray(file, data, "point", "force", "Float64", 3, n));
        std::copy(force.begin(), force.end(), p.force.data());
        std::vector<double> const torque =
            detail::toDoubles(detail::requireArray(file, data, "point", "torque", "Float64", 3, n));
        std::copy(torque.begin(), torque.end(), p.torque.data());
        for (vtkIdType i = 0; i < n; ++i) {
            if (!p.force.col(i).allFinite() || !p.torque.col(i).allFinite()) {
                fail(file, "force or torque of " + grain(i) + " is not finite");
            }
        }
        frame.hasForces = true;
    }

    detail::FrameFields const fields = detail::readFrameFields(file, poly->GetFieldData());
    frame.hasTime = fields.time.has_value();
    frame.hasStep = fields.step.has_value();
    frame.hasOrigin = fields.originTime.has_value() && fields.originStep.has_value();
    frame.info.time = fields.time.value_or(0.0);
    frame.info.step = fields.step.value_or(0);
    frame.info.originTime = fields.originTime.value_or(frame.info.time);
    frame.info.originStep = fields.originStep.value_or(frame.info.step);
    return frame;
}

}  // namespace dem::vtkio
