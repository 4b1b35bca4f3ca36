#include "dem/app/SceneIO.hpp"

#include "dem/caseio/InputError.hpp"
#include "dem/caseio/TimeName.hpp"
#include "dem/vtkio/Collection.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <set>
#include <sstream>

namespace dem::app {

namespace fs = std::filesystem;

solver::Scene readScene(caseio::TimeFolder const& folder, Box const& box, std::ostream& log, bool whole) {
    fs::path const particlesFile = folder.path / "particles.vtp";
    if (!fs::exists(particlesFile)) {
        throw caseio::InputError(folder.name + "/particles.vtp: missing (every time folder a run starts from needs one)");
    }
    auto frame = vtkio::readParticles(particlesFile);
    solver::Scene scene;
    scene.particles = std::move(frame.particles);
    scene.box = box;
    scene.hasForces = frame.hasForces;
    scene.step = frame.info.step;
    if (frame.hasOrigin) {
        scene.originTime = frame.info.originTime;
        scene.originStep = frame.info.originStep;
    } else {
        scene.originTime = frame.hasTime ? frame.info.time : folder.value;
        scene.originStep = scene.step;
    }
    auto& p = scene.particles;
    if (whole && p.empty()) throw caseio::InputError(folder.name + "/particles.vtp: holds no grains");
    if (whole && p.mobileCount() == 0) {
        throw caseio::InputError(folder.name + "/particles.vtp: every grain is fixed; nothing can flow");
    }

    // Finite but absurd (the file format holds any double; a run cannot): a coordinate so far out
    // that its last digit is coarser than the grains' overlaps, radii spanning more decades than
    // any sample does (the cell list's cells follow the largest grain).
    if (!p.empty()) {
        constexpr double farthest = 1e6, widestSpan = 1e6;
        Eigen::Index largest = 0, smallest = 0;
        p.radius.maxCoeff(&largest);
        p.radius.minCoeff(&smallest);
        auto const grain = [&](Index i) { return "grain " + std::to_string(p.id[static_cast<std::size_t>(i)]); };
        if (p.radius[largest] > widestSpan * p.radius[smallest]) {
            std::ostringstream s;
            s << folder.name << "/particles.vtp: the radius of " << grain(largest) << " (" << p.radius[largest]
              << " m) is more than " << widestSpan << " times that of " << grain(smallest) << " (" << p.radius[smallest]
              << " m): no sample spans that many decades; check the units";
            throw caseio::InputError(s.str());
        }
        double const reach = farthest * 2.0 * p.radius[largest];
        for (Index i = 0; i < p.size(); ++i) {
            if (double const far = p.position.col(i).cwiseAbs().maxCoeff(); far > reach) {
                std::ostringstream s;
                s << folder.name << "/particles.vtp: the position of " << grain(i) << " has a coordinate of " << far
                  << " m, beyond " << farthest << " largest diameters (" << reach
                  << " m) from the origin: too far to resolve the grains' overlaps; check the units";
                throw caseio::InputError(s.str());
            }
        }
    }

    // Fixed grains never move: a velocity in the file is ignored, and said so.
    Index movingFixed = 0;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] == 0) continue;
        if (p.velocity.col(i).squaredNorm() > 0.0 || p.angularVelocity.col(i).squaredNorm() > 0.0) ++movingFixed;
        p.velocity.col(i).setZero();
        p.angularVelocity.col(i).setZero();
    }
    if (movingFixed > 0) {
        log << "Warning: " << folder.name << "/particles.vtp: " << movingFixed
            << " fixed grains have a velocity; fixed grains never move, so it is ignored\n";
    }
    // Periodic directions: each grain must lie inside the box (positions are wrapped into it).
    for (Index i = 0; i < p.size(); ++i) p.position.col(i) = box.wrap(p.position.col(i));

    fs::path const contactsFile = folder.path / "contacts.vtp";
    if (fs::exists(contactsFile)) {
        scene.history = vtkio::readContacts(contactsFile);
        if (whole) checkHistory(scene, folder.name + "/contacts.vtp");
    } else if (scene.hasForces) {
        log << "Warning: " << folder.name << "/contacts.vtp is missing: the run starts without contact history"
            << " (tangential springs and liquid bridges start from zero)\n";
    }
    return scene;
}

void checkHistory(solver::Scene const& scene, std::string const& label) {
    auto const& p = scene.particles;
    requirePairsOfGrains(scene.history, p, label);
    {
        for (Index k = 0; k < scene.history.size(); ++k) {
            auto const& ids = scene.history.ids[static_cast<std::size_t>(k)];
            // A spring is the tangential displacement stored while a contact sticks: the Coulomb
            // cap keeps it far below the grains' size, so one longer than both diameters is not a
            // state any run wrote (its force would overflow at the first step).
            double const span = 2.0 * (p.radius[p.find(ids[0])] + p.radius[p.find(ids[1])]);
            double const spring = scene.history.tangentialSpring.col(k).stableNorm();
            if (!(spring <= span)) {
                std::ostringstream s;
                s << label << ": tangentialSpring of the contact between grains " << ids[0] << " and "
                  << ids[1] << " is " << spring << " m long, more than the two diameters (" << span
                  << " m): no contact sticks that far; check the file";
                throw caseio::InputError(s.str());
            }
        }
    }
}

void requirePairsOfGrains(ContactArrays const& history, ParticleArrays const& grains, std::string const& label) {
    for (Index k = 0; k < history.size(); ++k) {
        for (auto const gid : history.ids[static_cast<std::size_t>(k)]) {
            if (grains.find(gid) < 0) {
                throw caseio::InputError(label + ": pair " + std::to_string(k) + " names grain " + std::to_string(gid) +
                                         ", which is not in particles.vtp");
            }
        }
    }
}

void copyGrain(ParticleArrays const& from, Index i, ParticleArrays& to, Index j) {
    to.position.col(j) = from.position.col(i);
    to.velocity.col(j) = from.velocity.col(i);
    to.angularVelocity.col(j) = from.angularVelocity.col(i);
    to.force.col(j) = from.force.col(i);
    to.torque.col(j) = from.torque.col(i);
    to.radius[j] = from.radius[i];
    to.mass[j] = from.mass[i];
    to.invMass[j] = from.invMass[i];
    to.invInertia[j] = from.invInertia[i];
    to.id[static_cast<std::size_t>(j)] = from.id[static_cast<std::size_t>(i)];
    to.fixed[static_cast<std::size_t>(j)] = from.fixed[static_cast<std::size_t>(i)];
}

void copyPair(ContactArrays const& from, Index i, ContactArrays& to, Index j) {
    to.ids[static_cast<std::size_t>(j)] = from.ids[static_cast<std::size_t>(i)];
    to.normalForce[j] = from.normalForce[i];
    to.tangentialForce.col(j) = from.tangentialForce.col(i);
    to.tangentialSpring.col(j) = from.tangentialSpring.col(i);
    to.bridge[static_cast<std::size_t>(j)] = from.bridge[static_cast<std::size_t>(i)];
    to.rollingTorque.col(j) = from.rollingTorque.col(i);
    if (from.rolling) to.rolling = true;
}

TimeFolderWriter::TimeFolderWriter(caseio::CaseDirectory const& run, ControlSettings const& control)
    : run_(run), control_(control) {}

std::string TimeFolderWriter::uniqueName(double t) const {
    auto const times = run_.times();
    // A name within half a step of t: rounded further, two steps' names could come in the other
    // order (with 6 digits, 0.9999996 s named 1 and the last step's 0.99999996 s after it named
    // 0.99999996, which sorts first, so that latestTime took the earlier state).
    double const faithful = control_.deltaT > 0.0 ? 0.5 * control_.deltaT : 1e-9 * std::max(1.0, std::abs(t));
    for (int precision = control_.timePrecision; precision <= 17; ++precision) {
        std::string const name = caseio::timeName(t, precision);
        if (std::abs(std::strtod(name.c_str(), nullptr) - t) >= faithful) continue;
        bool clash = false;
        for (auto const& f : times) {
            if (f.name == name && std::abs(f.value - t) > 1e-9 * std::max(1.0, std::abs(t))) clash = true;
        }
        if (!clash) return name;
    }
    return caseio::timeName(t, 17);
}

void TimeFolderWriter::operator()(solver::Frame const& frame) {
    std::string const name = uniqueName(frame.time);
    caseio::AtomicDirectory folder(run_.root() / name);
    vtkio::FrameInfo info;
    info.time = frame.time;
    info.step = frame.step;
    info.originTime = frame.originTime;
    info.originStep = frame.originStep;
    auto const format = control_.binary ? vtkio::WriteFormat::binary : vtkio::WriteFormat::ascii;
    // `force` holds the contact forces (gravity excluded): a restart adds gravity as a step does.
    ParticleArrays grains = frame.particles;
    grains.force = frame.contactForce;
    vtkio::writeParticles(folder.staging() / "particles.vtp", grains, info, format);
    if (control_.writeContacts) {
        vtkio::writeContacts(folder.staging() / "contacts.vtp", frame.contacts,
                             frame.pairEnds != nullptr ? *frame.pairEnds : frame.particles, frame.box, info, format);
    }
    folder.commit();
    lastWritten_ = name;
    updateCollections(run_);
}

void updateCollections(caseio::CaseDirectory const& run) {
    std::vector<std::pair<double, std::string>> listing;
    std::set<double> serial;
    for (auto const& f : run.times()) {
        listing.emplace_back(f.value, f.name);
        serial.insert(f.value);
    }
    // A parallel run's frames (parallel/<time>/*.pvtp) where no serial time folder has the time.
    std::error_code error;
    if (fs::path const parallel = run.root() / "parallel"; fs::is_directory(parallel, error)) {
        for (auto const& f : caseio::CaseDirectory(parallel).times()) {
            if (serial.count(f.value) == 0) listing.emplace_back(f.value, "parallel/" + f.name);
        }
    }
    vtkio::updateCollections(run.root(), listing);
}

}  // namespace dem::app
