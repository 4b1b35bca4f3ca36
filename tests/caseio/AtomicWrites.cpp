// Atomic writes: a failed or killed writer never leaves a partial time folder or a half file
// (docs/user/case-format.md: "a failed run never leaves a partial time folder behind").
// Unless a comment says otherwise, each expected value is the one written in the test's own
// input (dictionary text, folder names, arguments) a few lines above it.

#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/CaseDirectory.hpp"

#include "ScratchDirectory.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <system_error>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace dem::caseio {
namespace {

namespace fs = std::filesystem;

/// Every name in `folder`, hidden ones included, sorted.
std::vector<std::string> entriesOf(fs::path const& folder)
{
    std::vector<std::string> out;
    for (fs::directory_entry const& entry : fs::directory_iterator(folder)) {
        out.push_back(entry.path().filename().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// Runs `child` in a forked process and waits for it; returns the wait status.
template <typename Function>
int inChildProcess(Function child)
{
    pid_t const pid = ::fork();
    if (pid == 0) {
        child();
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

TEST(AtomicDirectory, DestroyedWithoutCommitLeavesNothing)
{
    test::ScratchDirectory scratch;
    {
        AtomicDirectory folder(scratch.path() / "0.01");
        EXPECT_EQ(folder.staging().filename().string(), ".0.01.tmp." + std::to_string(::getpid()));
        EXPECT_EQ(folder.staging().parent_path(), scratch.path());
        test::writeText(folder.staging() / "particles.vtp", "half");
        EXPECT_FALSE(fs::exists(scratch.path() / "0.01"));
    }
    EXPECT_TRUE(entriesOf(scratch.path()).empty());
}

TEST(AtomicDirectory, CommitMakesTheWholeFolderAppear)
{
    test::ScratchDirectory scratch;
    AtomicDirectory folder(scratch.path() / "0.01");
    test::writeText(folder.staging() / "particles.vtp", "particles");
    test::writeText(folder.staging() / "contacts.vtp", "contacts");
    folder.commit();
    EXPECT_TRUE(folder.committed());
    EXPECT_EQ(entriesOf(scratch.path()), std::vector<std::string>{"0.01"});
    EXPECT_EQ(entriesOf(scratch.path() / "0.01"),
              (std::vector<std::string>{"contacts.vtp", "particles.vtp"}));
    EXPECT_EQ(test::readText(scratch.path() / "0.01" / "particles.vtp"), "particles");
    EXPECT_THROW(folder.commit(), std::logic_error);
}

TEST(AtomicDirectory, CommitOverAnExistingFolderReplacesItWhole)
{
    test::ScratchDirectory scratch;
    fs::path const final = scratch.path() / "0.5";
    test::writeText(final / "particles.vtp", "old particles");
    test::writeText(final / "stale.txt", "only in the old folder");
    AtomicDirectory folder(final);
    test::writeText(folder.staging() / "particles.vtp", "new particles");
    folder.commit();
    EXPECT_EQ(entriesOf(scratch.path()), std::vector<std::string>{"0.5"});
    EXPECT_EQ(entriesOf(final), std::vector<std::string>{"particles.vtp"});
    EXPECT_EQ(test::readText(final / "particles.vtp"), "new particles");
}

TEST(AtomicDirectory, MovingHandsOverTheStagingFolder)
{
    test::ScratchDirectory scratch;
    AtomicDirectory first(scratch.path() / "1");
    test::writeText(first.staging() / "a", "a");
    AtomicDirectory second(std::move(first));
    AtomicDirectory third(scratch.path() / "2");
    third = std::move(second);  // discards the staging folder of "2"
    third.commit();
    EXPECT_EQ(entriesOf(scratch.path()), std::vector<std::string>{"1"});
    EXPECT_EQ(test::readText(scratch.path() / "1" / "a"), "a");
}

TEST(AtomicDirectory, CreatesMissingParentFolders)
{
    test::ScratchDirectory scratch;
    AtomicDirectory folder(scratch.path() / "postProcessing" / "forcePdf" / "0.5");
    test::writeText(folder.staging() / "normalSolid.dat", "# f pdf\n");
    folder.commit();
    EXPECT_TRUE(fs::exists(scratch.path() / "postProcessing" / "forcePdf" / "0.5" / "normalSolid.dat"));
}

/// A child that writes half a time folder and dies before commit(), by `_exit` or by SIGKILL.
void expectNoPartialTimeFolder(bool killed)
{
    test::ScratchDirectory scratch;
    fs::create_directory(scratch.path() / "0");
    CaseDirectory const scene(scratch.path());
    int const status = inChildProcess([&] {
        AtomicDirectory folder = scene.beginTimeFolder(0.01);
        test::writeText(folder.staging() / "particles.vtp", "complete");
        test::writeText(folder.staging() / "contacts.vtp", "half of cont");
        if (killed) {
            std::raise(SIGKILL);
        }
        ::_exit(3);  // no destructor runs: the staging folder stays, like after a crash
    });
    if (killed) {
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    } else {
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3);
    }
    // The leftover is there, hidden, and not a time folder.
    EXPECT_EQ(entriesOf(scratch.path()).size(), 2u);
    ASSERT_EQ(scene.times().size(), 1u);
    EXPECT_EQ(scene.times().front().name, "0");
    scene.removeStaleTemporaries();
    EXPECT_EQ(entriesOf(scratch.path()), std::vector<std::string>{"0"});
}

TEST(AtomicDirectory, ChildThatExitsBeforeCommitLeavesNoTimeFolder)
{
    expectNoPartialTimeFolder(false);
}

TEST(AtomicDirectory, ChildKilledBeforeCommitLeavesNoTimeFolder)
{
    expectNoPartialTimeFolder(true);
}

TEST(AtomicDirectory, ChildThatCommitsLeavesTheWholeFolder)
{
    test::ScratchDirectory scratch;
    CaseDirectory const scene(scratch.path());
    int const status = inChildProcess([&] {
        AtomicDirectory folder = scene.beginTimeFolder(0.01);
        test::writeText(folder.staging() / "particles.vtp", "complete");
        folder.commit();
    });
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    ASSERT_EQ(scene.times().size(), 1u);
    EXPECT_EQ(test::readText(scene.timePath(0.01) / "particles.vtp"), "complete");
}

TEST(RemoveStaleTemporaries, KeepsThoseOfRunningProcessesAndRestoresMovedAsideFolders)
{
    test::ScratchDirectory scratch;
    CaseDirectory const scene(scratch.path());

    // A running process (a sleeping child) owns a staging folder: it must survive.
    pid_t const running = ::fork();
    if (running == 0) {
        ::pause();
        ::_exit(0);
    }
    fs::path const live = scratch.path() / (".0.3.tmp." + std::to_string(running));
    fs::create_directory(live);
    // An interrupted replacement left the old folder aside, the final name missing. The pid is
    // beyond Linux's largest pid_max (2^22), so no process has it.
    fs::path const aside = scratch.path() / ".0.4.tmp.old.999999999";
    test::writeText(aside / "particles.vtp", "old but whole");
    // Leftovers deeper in the case: a table being rewritten, a post-processing folder.
    test::writeText(scratch.path() / "postProcessing" / "energy" / ".energy.dat.tmp.999999999", "x");
    fs::create_directories(scratch.path() / "postProcessing" / "forcePdf" / ".0.5.tmp.999999998");
    // Not temporaries: left alone.
    fs::create_directory(scratch.path() / ".git");
    test::writeText(scratch.path() / "constant" / ".notes.tmp", "x");

    scene.removeStaleTemporaries();
    EXPECT_TRUE(fs::exists(live));
    EXPECT_EQ(test::readText(scratch.path() / "0.4" / "particles.vtp"), "old but whole");
    EXPECT_FALSE(fs::exists(aside));
    EXPECT_TRUE(entriesOf(scratch.path() / "postProcessing" / "energy").empty());
    EXPECT_TRUE(entriesOf(scratch.path() / "postProcessing" / "forcePdf").empty());
    EXPECT_TRUE(fs::exists(scratch.path() / ".git"));
    EXPECT_TRUE(fs::exists(scratch.path() / "constant" / ".notes.tmp"));

    ::kill(running, SIGKILL);
    ::waitpid(running, nullptr, 0);
    scene.removeStaleTemporaries();
    EXPECT_FALSE(fs::exists(live));
}

// ---- Files --------------------------------------------------------------------------------------

TEST(WriteFileAtomically, ReplacesTheContentAndLeavesNoTemporary)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "domain";
    writeFileAtomically(file, "period (0.0286 0.0286);\n");
    writeFileAtomically(file, "period (0.05 0);\n");
    EXPECT_EQ(test::readText(file), "period (0.05 0);\n");
    EXPECT_EQ(entriesOf(scratch.path()), std::vector<std::string>{"domain"});
}

TEST(WriteFileAtomically, MissingFolderIsAnErrorNamingTheFile)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "noSuchFolder" / "domain";
    try {
        writeFileAtomically(file, "x");
        FAIL() << "writing into a missing folder succeeded";
    } catch (std::system_error const& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(WriteFileAtomically, AKilledWriterNeverLeavesAHalfFile)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "particles.vtp";
    std::string const oldContent(1 << 20, 'o');
    std::string const newContent((1 << 20) + 1, 'n');
    for (int delayMs : {0, 1, 3, 7, 15}) {
        writeFileAtomically(file, oldContent);
        pid_t const writer = ::fork();
        if (writer == 0) {
            while (true) {
                writeFileAtomically(file, newContent);
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
        ::kill(writer, SIGKILL);
        ::waitpid(writer, nullptr, 0);
        std::string const content = test::readText(file);
        EXPECT_TRUE(content == oldContent || content == newContent)
            << "after " << delayMs << " ms: a file of " << content.size() << " bytes";
        CaseDirectory(scratch.path()).removeStaleTemporaries();
        EXPECT_EQ(entriesOf(scratch.path()), std::vector<std::string>{"particles.vtp"});
    }
}

}  // namespace
}  // namespace dem::caseio
