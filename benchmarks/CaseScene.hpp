#pragma once
/// \file CaseScene.hpp
/// A benchmark's scene from a case (etc/benchmark/makeFlowStates): its latest time folder with
/// the pair history, the case's domain and inclination, the benchmarks' density.

#include "ChuteScene.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/app/SceneIO.hpp"
#include "dem/caseio/CaseDirectory.hpp"

#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dem::bench {

/// The latest time folder of a case as the benchmark's scene: the case's domain and inclination,
/// the benchmark's density, its pair history from contacts.vtp.
inline solver::Scene caseScene(std::string const& dir) {
    std::ostringstream log;
    caseio::CaseDirectory const run(dir);
    Box const box = app::readDomain(run, log);
    auto const gravity = app::readGravity(run, log);
    auto const latest = run.latestTime();
    if (!latest) throw std::runtime_error(dir + ": no time folder");
    solver::Scene scene = app::readScene(*latest, box, log);
    scene.particles.setDensity(rho);
    scene.gravity = boundary::Gravity::inclined(gravity.magnitude, gravity.inclination);
    scene.step = 0;
    scene.originStep = 0;
    std::cout << "scene from " << dir << "/" << latest->name << ": " << scene.particles.size() << " grains, "
              << scene.history.size() << " pairs of history, inclination " << gravity.inclination << " degrees\n";
    return scene;
}

}  // namespace dem::bench
