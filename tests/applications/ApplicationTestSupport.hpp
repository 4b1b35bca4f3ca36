#pragma once
// Helpers for tests that run the executables on case directories, as a user's script would.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace dem::test {

namespace fs = std::filesystem;

struct CommandResult {
    int status;
    std::string output;  ///< stdout and stderr together
};

/// Run bin/<application> with arguments; capture its output and exit status.
/// `launcher`, where given, runs the application (e.g. "taskset -c 0").
inline CommandResult runApplication(std::string const& application, std::string const& arguments,
                                    std::string const& launcher = "") {
    fs::path const log = fs::temp_directory_path() / ("dem-test-" + std::to_string(::getpid()) + "-" + application + ".log");
    std::string const command = (launcher.empty() ? "" : launcher + " ") + std::string(DEM_BIN_DIR) + "/" + application + " " +
                                arguments + " > '" + log.string() + "' 2>&1";
    int const raw = std::system(command.c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    fs::remove(log);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw), text.str()};
}

/// A fresh, empty folder for one test, removed at the end.
class TemporaryCase {
public:
    explicit TemporaryCase(std::string const& name)
        : path_(fs::temp_directory_path() / ("dem-" + name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TemporaryCase() { fs::remove_all(path_); }
    TemporaryCase(TemporaryCase const&) = delete;
    TemporaryCase& operator=(TemporaryCase const&) = delete;
    fs::path const& path() const { return path_; }

private:
    fs::path path_;
};

inline void writeText(fs::path const& file, std::string const& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

inline std::string readText(fs::path const& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace dem::test
