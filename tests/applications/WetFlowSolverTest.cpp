// wetFlowSolver on case directories, run as a user would run it (issue 3, "Done when"):
// a hand-made two-grain case gives the analytic restitution; a restart from any written time
// folder follows the uninterrupted run bit for bit; bad input and numerical failure stop cleanly.

#include "ApplicationTestSupport.hpp"

#include "dem/caseio/CaseDirectory.hpp"
#include "dem/contact/CollisionTime.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <cmath>
#include <cstring>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>

namespace {

namespace fs = std::filesystem;
using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeText;

fs::path const tutorial = fs::path(DEM_SOURCE_DIR) / "tutorials" / "binaryCollision";

void copyCase(fs::path const& from, fs::path const& to) {
    for (char const* part : {"system", "constant", "0"}) {
        fs::copy(from / part, to / part, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
}

std::string header(std::string const& location, std::string const& object) {
    return "FoamFile\n{\n    format ascii;\n    class dictionary;\n    location \"" + location + "\";\n    object " + object +
           ";\n}\n";
}

bool bitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Every time folder of the case but 0, so that the next run starts from 0 again.
void removeRunFolders(fs::path const& root) {
    for (auto const& t : dem::caseio::CaseDirectory(root).times()) {
        if (t.name != "0") fs::remove_all(t.path);
    }
}

/// The binaryCollision tutorial's two grains in `root`, with a controlDict of the test's own:
/// dt 1.2e-7 s, ASCII, and `lines` (endTime, writeControl, writeInterval, ...).
void writeTwoGrainCase(fs::path const& root, std::string const& lines) {
    copyCase(tutorial, root);
    writeText(root / "system" / "controlDict",
              header("system", "controlDict") + "startFrom latestTime;\ndeltaT 1.2e-7;\nwriteFormat ascii;\n" + lines);
}

template <class Matrix>
::testing::AssertionResult matricesBitEqual(Matrix const& a, Matrix const& b, char const* what) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) return ::testing::AssertionFailure() << what << ": sizes differ";
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
        for (Eigen::Index i = 0; i < a.rows(); ++i) {
            if (!bitEqual(a(i, j), b(i, j))) {
                return ::testing::AssertionFailure() << what << " differs at (" << i << ", " << j << "): " << a(i, j)
                                                     << " vs " << b(i, j);
            }
        }
    }
    return ::testing::AssertionSuccess();
}

TEST(WetFlowSolver, HandMadeTwoGrainCaseGivesTheAnalyticRestitution) {
    TemporaryCase run("twoGrains");
    copyCase(tutorial, run.path());
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Smallest collision time"), std::string::npos) << r.output;

    dem::caseio::CaseDirectory const c(run.path());
    auto const latest = c.latestTime();
    ASSERT_TRUE(latest.has_value());
    EXPECT_NEAR(latest->value, 9.6e-6, 1e-18);  // endTime of tutorials/binaryCollision/system/controlDict (80 steps)
    auto const frame = dem::vtkio::readParticles(latest->path / "particles.vtp");
    auto const& p = frame.particles;
    double const v0 = 0.1;  // 0.05 and -0.05 m/s in the hand-made 0/particles.vtp
    double const e = -(p.velocity(0, 0) - p.velocity(0, 1)) / v0;
    double const d = 0.8e-3, m = 2600.0 * std::numbers::pi / 6 * d * d * d;
    double const exact = dem::contact::LinearCollision::of(1e6, 0.5, m / 2).restitutionClamped;
    EXPECT_NEAR(exact, 0.3465, 5e-4);  // docs/physics.md 4.1 table, ss row, clamped
    EXPECT_NEAR(e, exact, 0.045);      // docs/physics.md 8 item 3: a single collision at dt
    // No lateral drift in a head-on collision, momentum conserved (equal masses).
    EXPECT_NEAR(p.velocity(0, 0) + p.velocity(0, 1), 0.0, 1e-15);

    // Every written time folder is listed in both collections.
    std::string const pvd = readText(run.path() / "particles.pvd");
    std::string const cpvd = readText(run.path() / "contacts.pvd");
    for (auto const& t : c.times()) {
        EXPECT_NE(pvd.find("\"" + t.name + "/particles.vtp\""), std::string::npos) << t.name;
        if (t.name != "0") {
            EXPECT_NE(cpvd.find("\"" + t.name + "/contacts.vtp\""), std::string::npos) << t.name;
        }
    }
    EXPECT_EQ(c.times().size(), 9u);  // 0 and every 10 steps of 80: 0, 1.2e-06, ..., 9.6e-06
    EXPECT_TRUE(fs::exists(run.path() / "postProcessing" / "energy" / "energy.dat"));
}

TEST(WetFlowSolver, TimeFolderNamesSortAsTheStepsTheyHold) {
    // 83 steps and a folder every 80, named with one digit: step 80 (9.6e-06 s) rounds to 1e-05,
    // and the last step (9.96e-06 s), whose name 1e-05 is then taken, would get 9.96e-06, which
    // sorts before it, so that latestTime would be step 80. A name stays within half a step of
    // its time instead: 9.6e-06 and 1e-05.
    TemporaryCase run("timeNames");
    writeTwoGrainCase(run.path(), "endTime 9.96e-6;\nwriteControl timeStep;\nwriteInterval 80;\ntimePrecision 1;\n");
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    dem::caseio::CaseDirectory const c(run.path());
    auto const times = c.times();
    ASSERT_EQ(times.size(), 3u);
    std::int64_t lastStep = -1;
    for (auto const& t : times) {  // in the order of their names' values
        auto const frame = dem::vtkio::readParticles(t.path / "particles.vtp");
        // The hand-made 0/particles.vtp has no time or step (read as 0); the run's folders have both.
        if (t.name != "0") {
            ASSERT_TRUE(frame.hasTime && frame.hasStep) << t.name;
        }
        EXPECT_LT(std::abs(frame.info.time - t.value), 0.6e-7) << t.name;
        EXPECT_GT(frame.info.step, lastStep) << t.name;
        lastStep = frame.info.step;
    }
    EXPECT_EQ(times[1].name, "9.6e-06");
    EXPECT_EQ(times[2].name, "1e-05");
    auto const latest = c.latestTime();
    ASSERT_TRUE(latest.has_value());
    EXPECT_EQ(dem::vtkio::readParticles(latest->path / "particles.vtp").info.step, 83);
}

TEST(WetFlowSolver, RunTimeWritesKeepToTheMultiplesOfWriteIntervalThroughARestart) {
    // writeInterval 1e-6 s is 8.33 steps of 1.2e-7 s: a folder at the step nearest each multiple
    // (8, 17, 25, 33, 42, 50, 58, 67, 75), not every 8 steps (whose times drift: the 9th at
    // 8.64e-6 s instead of 9e-6 s), and the last step (80).
    TemporaryCase run("runTimeWrites");
    writeTwoGrainCase(run.path(), "endTime 9.6e-6;\nwriteControl runTime;\nwriteInterval 1e-6;\n");
    auto const steps = [&] {
        std::vector<std::int64_t> out;
        for (auto const& t : dem::caseio::CaseDirectory(run.path()).times()) {
            if (t.name != "0") out.push_back(dem::vtkio::readParticles(t.path / "particles.vtp").info.step);
        }
        return out;
    };
    auto const names = [&] {
        std::vector<std::string> out;
        for (auto const& t : dem::caseio::CaseDirectory(run.path()).times()) out.push_back(t.name);
        return out;
    };
    auto r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    std::vector<std::int64_t> const expected{8, 17, 25, 33, 42, 50, 58, 67, 75, 80};
    EXPECT_EQ(steps(), expected);
    auto const uninterrupted = names();
    // From the folder of step 42 again: the same folders, at the same steps.
    for (auto const& t : dem::caseio::CaseDirectory(run.path()).times()) {
        if (t.name != "0" && dem::vtkio::readParticles(t.path / "particles.vtp").info.step > 42) fs::remove_all(t.path);
    }
    r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(steps(), expected);
    EXPECT_EQ(names(), uninterrupted);
}

/// A small wet scene: a fixed base of 1.6 mm grains and three loose layers of polydisperse grains
/// with random velocities, periodic in x and y, on a 25 degree incline.
void writeWetScene(fs::path const& root, std::uint32_t seed, std::string const& granularLines = "") {
    writeText(root / "system" / "controlDict",
              header("system", "controlDict") +
                  "startFrom latestTime;\nendTime 7.2e-4;\ndeltaT 1.2e-7;\nwriteControl timeStep;\nwriteInterval 1500;\n"
                  "writeFormat binary;\nwriteContacts yes;\nenergyInterval 6e-5;\n");
    writeText(root / "constant" / "granularProperties",
              header("constant", "granularProperties") + "rho 2600;\nkn 1e6;\nkt 8e5;\ngammaN 0.5;\ngammaT 0.5;\nmu 0.4;\n" + granularLines);
    writeText(root / "constant" / "capillaryProperties",
              header("constant", "capillaryProperties") +
                  "model richefeu;\ncohesionStress 117.52;\nviscosity 0.2;\n");
    writeText(root / "constant" / "gravity", header("constant", "gravity") + "g 9.81;\ninclination 25;\n");
    int const n = 4;
    double const spacing = 1.62e-3, period = n * spacing;
    writeText(root / "constant" / "domain", header("constant", "domain") + "period (" + std::to_string(period) + " " +
                                                std::to_string(period) + ");\n");
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> radius(0.6e-3, 0.8e-3), speed(-0.3, 0.3), jitter(-2e-5, 2e-5);
    dem::ParticleArrays p;
    p.resize(n * n * 4);
    dem::Index k = 0;
    for (int layer = 0; layer < 4; ++layer) {
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j, ++k) {
                p.id[static_cast<std::size_t>(k)] = 100 + k;
                bool const base = layer == 0;
                p.fixed[static_cast<std::size_t>(k)] = base ? 1 : 0;
                p.radius[k] = base ? 0.8e-3 : radius(rng);
                p.position.col(k) << (i + 0.5) * spacing + (base ? 0 : jitter(rng)), (j + 0.5) * spacing + (base ? 0 : jitter(rng)),
                    0.8e-3 + layer * spacing;
                if (!base) p.velocity.col(k) << speed(rng), speed(rng), speed(rng) - 0.2;
            }
        }
    }
    fs::create_directories(root / "0");
    dem::vtkio::writeParticles(root / "0" / "particles.vtp", p, {}, dem::vtkio::WriteFormat::binary);
}

TEST(WetFlowSolver, ADryModelNamesTheWetKeywordsItIgnores) {
    // model none with the wet keywords of a wet case beside it: the run is dry (the restitution
    // above is the dry one) and the log says which keywords do nothing.
    TemporaryCase run("dryWithWetKeywords");
    copyCase(tutorial, run.path());
    writeText(run.path() / "constant" / "capillaryProperties",
              header("constant", "capillaryProperties") + "model none;\ncohesionStress 117.52;\nviscosity 0.2;\n");
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("model none (dry, no liquid bridges): ignoring cohesionStress, viscosity"), std::string::npos)
        << r.output;
    // Without them, no such line.
    writeText(run.path() / "constant" / "capillaryProperties", header("constant", "capillaryProperties") + "model none;\n");
    removeRunFolders(run.path());
    auto const plain = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    ASSERT_EQ(plain.status, 0) << plain.output;
    EXPECT_EQ(plain.output.find("ignoring"), std::string::npos) << plain.output;
}

TEST(WetFlowSolver, MoreThreadsThanCoresIsWarnedOf) {
    // On one core (taskset), `threads 2` waits at every barrier for the thread off the core.
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP: one thread whatever `threads` says";
#endif
    if (std::system("taskset -c 0 true > /dev/null 2>&1") != 0) GTEST_SKIP() << "no taskset";
    TemporaryCase run("threadsOverCores");
    copyCase(tutorial, run.path());
    auto const control = run.path() / "system" / "controlDict";
    std::string const plain = readText(control);
    for (int threads : {2, 1}) {
        writeText(control, plain + "threads " + std::to_string(threads) + ";\n");
        removeRunFolders(run.path());
        auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet", "taskset -c 0");
        ASSERT_EQ(r.status, 0) << r.output;
        bool const warned = r.output.find("Warning: system/controlDict: threads " + std::to_string(threads) +
                                          " is more than the 1 core(s)") != std::string::npos;
        EXPECT_EQ(warned, threads == 2) << r.output;
    }
}

TEST(WetFlowSolver, RestartFromAnyTimeFolderIsBitIdentical) {
    TemporaryCase whole("restartWhole");
    writeWetScene(whole.path(), 7);
    auto const r = runApplication("wetFlowSolver", "-case " + whole.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    dem::caseio::CaseDirectory const reference(whole.path());
    auto const times = reference.times();
    ASSERT_EQ(times.size(), 5u);  // 0 and steps 1500, 3000, 4500, 6000 (endTime 7.2e-4 s / 1.2e-7 s)
    auto const endFolder = times.back();
    auto const endParticles = dem::vtkio::readParticles(endFolder.path / "particles.vtp");
    auto const endContacts = dem::vtkio::readContacts(endFolder.path / "contacts.vtp");
    // The test means something only if the end state has contacts, bridges and moving grains.
    ASSERT_GT(endContacts.size(), 20);
    int bridgesWithoutContact = 0, bridges = 0;
    for (dem::Index c = 0; c < endContacts.size(); ++c) {
        bridges += endContacts.bridge[static_cast<std::size_t>(c)];
        bridgesWithoutContact += endContacts.bridge[static_cast<std::size_t>(c)] && endContacts.normalForce[c] < 0.0;
    }
    ASSERT_GT(bridges, 10);
    EXPECT_GT(bridgesWithoutContact, 0);  // some bridges hold grains apart (tensile pairs)

    for (std::size_t from = 1; from + 1 < times.size(); ++from) {
        TemporaryCase restarted("restart" + std::to_string(from));
        for (char const* part : {"system", "constant"}) fs::copy(whole.path() / part, restarted.path() / part, fs::copy_options::recursive);
        fs::copy(times[from].path, restarted.path() / times[from].name, fs::copy_options::recursive);
        auto const rr = runApplication("wetFlowSolver", "-case " + restarted.path().string() + " -quiet");
        ASSERT_EQ(rr.status, 0) << rr.output;
        fs::path const end = restarted.path() / endFolder.name;
        ASSERT_TRUE(fs::exists(end / "particles.vtp")) << "restart from " << times[from].name;
        auto const p = dem::vtkio::readParticles(end / "particles.vtp");
        auto const c = dem::vtkio::readContacts(end / "contacts.vtp");
        SCOPED_TRACE("restart from time folder " + times[from].name);
        EXPECT_EQ(p.particles.id, endParticles.particles.id);
        EXPECT_TRUE(matricesBitEqual(p.particles.position, endParticles.particles.position, "position"));
        EXPECT_TRUE(matricesBitEqual(p.particles.velocity, endParticles.particles.velocity, "velocity"));
        EXPECT_TRUE(matricesBitEqual(p.particles.angularVelocity, endParticles.particles.angularVelocity, "angularVelocity"));
        EXPECT_TRUE(matricesBitEqual(p.particles.force, endParticles.particles.force, "force"));
        ASSERT_EQ(c.ids, endContacts.ids);
        EXPECT_EQ(c.bridge, endContacts.bridge);
        EXPECT_TRUE(matricesBitEqual(c.tangentialSpring, endContacts.tangentialSpring, "tangentialSpring"));
        EXPECT_TRUE(matricesBitEqual(c.tangentialForce, endContacts.tangentialForce, "tangentialForce"));
        EXPECT_TRUE(matricesBitEqual(c.normalForce, endContacts.normalForce, "normalForce"));
        EXPECT_TRUE(bitEqual(p.info.time, endParticles.info.time));
        EXPECT_EQ(p.info.step, endParticles.info.step);
    }
}

TEST(WetFlowSolver, RestartWithRollingResistanceIsBitIdentical) {
    // rollingModel epsd2: each pair's rolling torque is restart state (contacts.vtp's rollingTorque),
    // so a run restarted from a time folder continues bit for bit; and the torque changes the run.
    TemporaryCase whole("rollingWhole");
    writeWetScene(whole.path(), 7, "rollingModel epsd2;\nrollingFriction 0.1;\n");
    auto const r = runApplication("wetFlowSolver", "-case " + whole.path().string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("rollingModel epsd2 (mu_r = 0.1)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Rolling resistance epsd2 (mu_r = 0.1"), std::string::npos) << r.output;
    auto const times = dem::caseio::CaseDirectory(whole.path()).times();
    ASSERT_EQ(times.size(), 5u);
    auto const endFolder = times.back();
    auto const endParticles = dem::vtkio::readParticles(endFolder.path / "particles.vtp");
    auto const endContacts = dem::vtkio::readContacts(endFolder.path / "contacts.vtp");
    ASSERT_TRUE(endContacts.rolling);
    ASSERT_GT(endContacts.size(), 20);
    int torques = 0, touching = 0;  // over the written time folders
    for (std::size_t t = 1; t < times.size(); ++t) {
        auto const contacts = dem::vtkio::readContacts(times[t].path / "contacts.vtp");
        ASSERT_TRUE(contacts.rolling);
        for (dem::Index k = 0; k < contacts.size(); ++k) {
            torques += contacts.rollingTorque.col(k).norm() > 0.0 ? 1 : 0;
            touching += contacts.tangentialSpring.col(k).norm() > 0.0 ? 1 : 0;
        }
    }
    // A falling, bouncing scene: few grains touch at a write (5 seen over the 4 folders, the rest of
    // the pairs are bridges held apart), each with its torque.
    std::printf("[ measured ] in the 4 time folders: %d pairs touching, %d with a rolling torque\n", touching, torques);
    EXPECT_EQ(torques, touching);
    EXPECT_GE(torques, 3);

    TemporaryCase restarted("rollingRestart");
    for (char const* part : {"system", "constant"}) fs::copy(whole.path() / part, restarted.path() / part, fs::copy_options::recursive);
    fs::copy(times[2].path, restarted.path() / times[2].name, fs::copy_options::recursive);
    auto const rr = runApplication("wetFlowSolver", "-case " + restarted.path().string() + " -quiet");
    ASSERT_EQ(rr.status, 0) << rr.output;
    auto const p = dem::vtkio::readParticles(restarted.path() / endFolder.name / "particles.vtp");
    auto const c = dem::vtkio::readContacts(restarted.path() / endFolder.name / "contacts.vtp");
    EXPECT_TRUE(matricesBitEqual(p.particles.position, endParticles.particles.position, "position"));
    EXPECT_TRUE(matricesBitEqual(p.particles.angularVelocity, endParticles.particles.angularVelocity, "angularVelocity"));
    EXPECT_TRUE(matricesBitEqual(p.particles.torque, endParticles.particles.torque, "torque"));
    ASSERT_EQ(c.ids, endContacts.ids);
    EXPECT_TRUE(matricesBitEqual(c.tangentialSpring, endContacts.tangentialSpring, "tangentialSpring"));
    EXPECT_TRUE(matricesBitEqual(c.rollingTorque, endContacts.rollingTorque, "rollingTorque"));

    // The same scene without rolling resistance ends elsewhere.
    TemporaryCase free("rollingFree");
    writeWetScene(free.path(), 7);
    ASSERT_EQ(runApplication("wetFlowSolver", "-case " + free.path().string() + " -quiet").status, 0);
    auto const q = dem::vtkio::readParticles(free.path() / endFolder.name / "particles.vtp");
    EXPECT_GT((q.particles.angularVelocity - endParticles.particles.angularVelocity).cwiseAbs().maxCoeff(), 1.0);
}

TEST(WetFlowSolver, PerturbStartsAnotherRealizationOfTheSameFlow) {
    // -perturb K: the same K gives the same run bit for bit, another K (or none) another run, all
    // the same flow to far below a grain's size; the log names the realization.
    auto const endOf = [](std::string const& name, std::string const& option) {
        TemporaryCase run(name);
        writeWetScene(run.path(), 7);
        auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet " + option);
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_EQ(r.output.find("Realization ") != std::string::npos, !option.empty()) << r.output;
        auto const latest = dem::caseio::CaseDirectory(run.path()).latestTime();
        return latest ? dem::vtkio::readParticles(latest->path / "particles.vtp").particles : dem::ParticleArrays{};
    };
    auto const plain = endOf("perturbNone", "");
    auto const one = endOf("perturbOne", "-perturb 1");
    auto const oneAgain = endOf("perturbOneAgain", "-perturb 1");
    auto const two = endOf("perturbTwo", "-perturb 2");
    ASSERT_EQ(plain.size(), 64);
    ASSERT_EQ(one.size(), 64);
    ASSERT_EQ(two.size(), 64);
    EXPECT_TRUE(matricesBitEqual(one.position, oneAgain.position, "position, -perturb 1 twice"));
    EXPECT_TRUE(matricesBitEqual(one.velocity, oneAgain.velocity, "velocity, -perturb 1 twice"));
    EXPECT_FALSE(matricesBitEqual(one.position, plain.position, "position"));
    EXPECT_FALSE(matricesBitEqual(one.position, two.position, "position"));
    EXPECT_LT((one.position - plain.position).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((one.position - two.position).cwiseAbs().maxCoeff(), 1e-9);
    // Fixed grains are not moved.
    for (dem::Index i = 0; i < plain.size(); ++i) {
        if (plain.fixed[static_cast<std::size_t>(i)] != 0) {
            EXPECT_TRUE(matricesBitEqual(Eigen::Vector3d(one.position.col(i)), Eigen::Vector3d(plain.position.col(i)), "fixed"));
        }
    }
    auto const bad = runApplication("wetFlowSolver", "-perturb 0");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.output.find("-perturb 0: expected a whole number K >= 1"), std::string::npos) << bad.output;
}

TEST(WetFlowSolver, RestartWithTwoThreadsFollowsTheThreadedRun) {
    // issue 7: a restart reproduces the uninterrupted run with threads too (two threads forced,
    // so the threaded pair loop runs even on this small scene).
    TemporaryCase whole("restartThreads");
    writeWetScene(whole.path(), 7);
    std::string control = readText(whole.path() / "system" / "controlDict");
    writeText(whole.path() / "system" / "controlDict", control + "threads 2;\n");
    ASSERT_EQ(runApplication("wetFlowSolver", "-case " + whole.path().string() + " -quiet").status, 0);
    auto const times = dem::caseio::CaseDirectory(whole.path()).times();
    ASSERT_EQ(times.size(), 5u);
    auto const end = dem::vtkio::readParticles(times.back().path / "particles.vtp");
    auto const endContacts = dem::vtkio::readContacts(times.back().path / "contacts.vtp");
    TemporaryCase restarted("restartThreadsFrom2");
    for (char const* part : {"system", "constant"}) fs::copy(whole.path() / part, restarted.path() / part, fs::copy_options::recursive);
    fs::copy(times[2].path, restarted.path() / times[2].name, fs::copy_options::recursive);
    ASSERT_EQ(runApplication("wetFlowSolver", "-case " + restarted.path().string() + " -quiet").status, 0);
    auto const p = dem::vtkio::readParticles(restarted.path() / times.back().name / "particles.vtp");
    auto const c = dem::vtkio::readContacts(restarted.path() / times.back().name / "contacts.vtp");
    EXPECT_EQ(p.particles.id, end.particles.id);
    EXPECT_TRUE(matricesBitEqual(p.particles.position, end.particles.position, "position"));
    EXPECT_TRUE(matricesBitEqual(p.particles.velocity, end.particles.velocity, "velocity"));
    EXPECT_TRUE(matricesBitEqual(p.particles.force, end.particles.force, "force"));
    ASSERT_EQ(c.ids, endContacts.ids);
    EXPECT_TRUE(matricesBitEqual(c.tangentialSpring, endContacts.tangentialSpring, "tangentialSpring"));
    // One thread against two: the threaded sums may run in another order, so the runs need only
    // agree to round-off, amplified over 6000 steps of a chaotic flow (issue 7).
    TemporaryCase single("restartThreadsSingle");
    writeWetScene(single.path(), 7);
    ASSERT_EQ(runApplication("wetFlowSolver", "-case " + single.path().string() + " -quiet").status, 0);
    auto const one = dem::vtkio::readParticles(single.path() / times.back().name / "particles.vtp");
    double const difference = (one.particles.position - end.particles.position).cwiseAbs().maxCoeff();
    std::cout << "largest position difference, 1 against 2 threads after 6000 steps: " << difference << " m\n";
    EXPECT_LT(difference, 1e-9);  // round-off (1e-16 relative) grown over the run; grains are ~1e-3 m
}

TEST(WetFlowSolver, RestartDropsEnergyRowsAfterTheStartTime) {
    TemporaryCase run("energyRows");
    writeWetScene(run.path(), 11);
    ASSERT_EQ(runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet").status, 0);
    std::string const uninterrupted = readText(run.path() / "postProcessing" / "energy" / "energy.dat");
    // Go back to the second time folder and run again: the table must come out the same.
    auto const times = dem::caseio::CaseDirectory(run.path()).times();
    for (std::size_t k = 2; k < times.size(); ++k) fs::remove_all(times[k].path);
    ASSERT_EQ(runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet").status, 0);
    EXPECT_EQ(readText(run.path() / "postProcessing" / "energy" / "energy.dat"), uninterrupted);
}

/// The tutorial's controlDict with another deltaT (and an energy row every step) and a time folder
/// every `writeInterval` steps.
void setTutorialSteps(fs::path const& root, std::string const& deltaT, std::string const& writeInterval) {
    std::string control = readText(root / "system" / "controlDict");
    for (auto const& [from, to] : {std::pair<std::string, std::string>{"deltaT          1.2e-07;", "deltaT " + deltaT + ";"},
                                   {"energyInterval  1.2e-07;", "energyInterval " + deltaT + ";"},
                                   {"writeInterval   10;", "writeInterval " + writeInterval + ";"}}) {
        control.replace(control.find(from), from.size(), to);
    }
    writeText(root / "system" / "controlDict", control);
}

TEST(WetFlowSolver, NumericalFailureStopsWithAReasonAndLeavesNoPartialFolder) {
    TemporaryCase run("failure");
    copyCase(tutorial, run.path());
    // 5e-6 s is three times the small-small contact time (docs/physics.md 4.1): the grains go through
    // each other in one or two steps.
    setTutorialSteps(run.path(), "5e-7", "2");
    // Faster grains, so that one step overlaps them deeply.
    std::string grains = readText(run.path() / "0" / "particles.vtp");
    grains.replace(grains.find("0.05 0 0  -0.05 0 0"), std::strlen("0.05 0 0  -0.05 0 0"), "40 0 0  -40 0 0");
    writeText(run.path() / "0" / "particles.vtp", grains);
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("numerical failure"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("deltaT"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("grains 1 and 2"), std::string::npos) << r.output;
    for (auto const& entry : fs::directory_iterator(run.path())) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    }
    // Every listed time folder is whole.
    for (auto const& t : dem::caseio::CaseDirectory(run.path()).times()) {
        EXPECT_NO_THROW(dem::vtkio::readParticles(t.path / "particles.vtp")) << t.name;
    }
}

TEST(WetFlowSolver, AnEnergyRunawayBetweenScheduledChecksStopsBeforeItIsWritten) {
    TemporaryCase run("runaway");
    copyCase(tutorial, run.path());
    // 1.6e-6 s is beyond the stability limit: over its 6 steps the normalised kinetic energy grows
    // from 0.32 to 11, all before the 100-step check; a time folder every step.
    setTutorialSteps(run.path(), "1.6e-06", "1");
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("runaway energy"), std::string::npos) << r.output;
    // Stopped before the end: the last step's time folder is not there.
    EXPECT_FALSE(fs::exists(run.path() / "9.6e-06")) << r.output;
}

struct BadInput {
    char const* name;
    char const* file;
    char const* find;
    char const* replace;
    char const* message;
};

class WetFlowSolverBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(WetFlowSolverBadInput, OneClearMessageAndTheCaseUntouched) {
    auto const& bad = GetParam();
    TemporaryCase run("badInput");
    copyCase(tutorial, run.path());
    fs::path const file = run.path() / bad.file;
    std::string text = readText(file);
    auto const at = text.find(bad.find);
    ASSERT_NE(at, std::string::npos) << bad.find;
    text.replace(at, std::strlen(bad.find), bad.replace);
    writeText(file, text);
    auto listing = [&] {
        std::vector<std::string> names;
        for (auto const& e : fs::recursive_directory_iterator(run.path())) names.push_back(e.path().string());
        std::sort(names.begin(), names.end());
        return names;
    };
    auto const before = listing();
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(bad.message), std::string::npos) << r.output;
    EXPECT_EQ(listing(), before);
}

INSTANTIATE_TEST_SUITE_P(
    Dictionaries, WetFlowSolverBadInput,
    ::testing::Values(BadInput{"NegativeStiffnessNamesTheFile", "constant/granularProperties", "kn      1e6;", "kn -1e6;", "constant/granularProperties:"},
                      BadInput{"NegativeStiffnessSaysTheBound", "constant/granularProperties", "kn      1e6;", "kn -1e6;", "'kn' must be > 0"},
                      BadInput{"UnknownModel", "constant/capillaryProperties", "model   none;", "model richfeu;", "valid: none, richefeu"},
                      BadInput{"InclinationBeyond90", "constant/gravity", "inclination  0;", "inclination 95;", "inclination"},
                      BadInput{"ZeroTimeStep", "system/controlDict", "deltaT          1.2e-07;", "deltaT 0;", "deltaT"},
                      BadInput{"EndTimeNotANumber", "system/controlDict", "endTime         9.6e-06;", "endTime abc;", "system/controlDict:"},
                      BadInput{"PeriodShorterThanTwoGrains", "constant/domain", "period  (0 0);", "period (0.001 0);", "must exceed twice"},
                      BadInput{"NegativeRadius", "0/particles.vtp", "0.0004 0.0004", "0.0004 -0.0004", "radius"}),
    [](::testing::TestParamInfo<BadInput> const& param) { return std::string(param.param.name); });

TEST(WetFlowSolver, AnUnknownInstructionSetIsOneClearMessageBeforeAnythingIsRead) {
    TemporaryCase run("unknownInstructionSet");
    copyCase(tutorial, run.path());
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet", "env DEM_INSTRUCTION_SET=avx9");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("wetFlowSolver: error: DEM_INSTRUCTION_SET=avx9: expected "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("best"), std::string::npos) << r.output;  // the valid choices
    EXPECT_EQ(dem::caseio::CaseDirectory(run.path()).times().size(), 1u);  // 0 alone: nothing run
}

TEST(WetFlowSolver, EveryInstructionSetOfAPortableBuildGivesTheSameFlowToRoundOff) {
    // A portable build's baseline and its variants for x86-64-v3 and -v4 (those this processor
    // runs; DEM_INSTRUCTION_SET picks one) on the small wet scene for 6000 steps: each names its
    // instruction set, all agree to round-off (they differ in the fused multiply-adds and the
    // lanes' 1/sqrt), with the same contacts and bridges; `best` runs the best of them, bit for bit.
    struct Run {
        std::string set;
        dem::vtkio::ParticleFrame particles;
        dem::ContactArrays contacts;
    };
    std::vector<Run> runs;
    auto const runWith = [&](std::string const& set) -> std::optional<Run> {
        TemporaryCase run("instructionSet-" + set);
        writeWetScene(run.path(), 7);
        auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet", "env DEM_INSTRUCTION_SET=" + set);
        if (r.status == 1 && (r.output.find("does not run") != std::string::npos || r.output.find("expected best or") != std::string::npos)) {
            return std::nullopt;  // not this processor's, or not a portable build
        }
        EXPECT_EQ(r.status, 0) << r.output;
        if (r.status != 0) return std::nullopt;
        auto const latest = dem::caseio::CaseDirectory(run.path()).latestTime();
        std::string const label = "Instruction set: ";
        auto const at = r.output.find(label) + label.size();  // "Instruction set: <name> (<lanes>)"
        return Run{r.output.substr(at, r.output.find(" (", at) - at), dem::vtkio::readParticles(latest->path / "particles.vtp"),
                   dem::vtkio::readContacts(latest->path / "contacts.vtp")};
    };
    for (std::string const set : {"baseline", "x86-64-v3", "x86-64-v4"}) {
        if (auto r = runWith(set)) {
            EXPECT_EQ(r->set, set);
            runs.push_back(std::move(*r));
        }
    }
    if (runs.size() < 2) GTEST_SKIP() << "one instruction set here (a native build, or a processor below x86-64-v3)";
    auto const& base = runs.front();
    ASSERT_GT(base.contacts.size(), 20);
    for (std::size_t k = 1; k < runs.size(); ++k) {
        auto const& other = runs[k];
        SCOPED_TRACE(other.set + " against " + base.set);
        ASSERT_EQ(other.contacts.ids, base.contacts.ids);
        EXPECT_EQ(other.contacts.bridge, base.contacts.bridge);
        double const dx = (other.particles.particles.position - base.particles.particles.position).cwiseAbs().maxCoeff();
        double const dv = (other.particles.particles.velocity - base.particles.particles.velocity).cwiseAbs().maxCoeff();
        double const vmax = base.particles.particles.velocity.cwiseAbs().maxCoeff();
        double const fmax = base.contacts.normalForce.cwiseAbs().maxCoeff();
        double const df = (other.contacts.normalForce - base.contacts.normalForce).cwiseAbs().maxCoeff();
        std::cout << other.set << " against " << base.set << ": positions " << dx << " m, velocities " << dv / vmax
                  << " of the largest, normal forces " << df / fmax << " of the largest\n";
        EXPECT_LT(dx, 1e-12);  // grains of 1.2-1.6 mm
        EXPECT_LT(dv, 1e-9 * vmax);
        EXPECT_LT(df, 1e-9 * fmax);
    }
    auto const best = runWith("best");
    ASSERT_TRUE(best.has_value());
    EXPECT_EQ(best->set, runs.back().set);
    EXPECT_TRUE(matricesBitEqual(best->particles.particles.position, runs.back().particles.particles.position, "position"));
}

TEST(WetFlowSolver, NoTimeFolderIsOneClearMessage) {
    TemporaryCase run("noTime");
    copyCase(tutorial, run.path());
    fs::remove_all(run.path() / "0");
    auto const r = runApplication("wetFlowSolver", "-case " + run.path().string() + " -quiet");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("no time folder"), std::string::npos) << r.output;
}

}  // namespace
