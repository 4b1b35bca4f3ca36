#pragma once
// What the robustness tests share: a case's state to compare before and after a run, and a run
// of an application as a user makes it, with stderr apart and a time limit (a hang fails).

#include "../applications/ApplicationTestSupport.hpp"

#include <map>
#include <string>
#include <sys/wait.h>

namespace dem::test {

/// Every path under the case with a hash of its contents ("dir" for folders). Links and other
/// files that are not plain (FIFOs, devices) are recorded by kind and target, never opened.
inline std::map<std::string, std::string> snapshot(fs::path const& root) {
    std::map<std::string, std::string> state;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
        fs::path const& path = it->path();
        std::string const rel = fs::relative(path, root).string();
        auto const status = fs::symlink_status(path);
        if (fs::is_symlink(status)) {
            state[rel] = "link:" + fs::read_symlink(path).string();
        } else if (fs::is_directory(status)) {
            state[rel] = "dir";
        } else if (!fs::is_regular_file(status)) {
            state[rel] = "special";
        } else {
            std::string const text = readText(path);
            state[rel] = std::to_string(text.size()) + ":" + std::to_string(std::hash<std::string>()(text));
        }
    }
    return state;
}

struct Outcome {
    int status;  ///< the exit status; 128 + signal for a crash; 124 for a run past the time limit
    std::string out, err;
};

/// bin/<application> -case <root> [arguments], one thread, stopped after `seconds`.
inline Outcome runOnCase(std::string const& application, fs::path const& root, std::string const& arguments = "",
                         int seconds = 60) {
    fs::path const out = root.string() + ".out", err = root.string() + ".err";
    std::string const command = "OMP_NUM_THREADS=1 timeout -s KILL " + std::to_string(seconds) + " " +
                                std::string(DEM_BIN_DIR) + "/" + application + " -case '" + root.string() + "' " +
                                arguments + " > '" + out.string() + "' 2> '" + err.string() + "'";
    int const raw = std::system(command.c_str());
    int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    if (status == 128 + 9 || status == 137) status = 124;
    Outcome o{status, readText(out), readText(err)};
    fs::remove(out);
    fs::remove(err);
    return o;
}

}  // namespace dem::test
