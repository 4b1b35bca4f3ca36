#include "dem/post/Gnuplot.hpp"

#include <cerrno>
#include <cstdlib>
#include <ostream>
#include <spawn.h>
#include <sstream>
#include <string_view>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>

extern char** environ;

namespace dem::post {

namespace fs = std::filesystem;

std::optional<fs::path> plotScriptDir() {
    std::error_code ec;
    if (char const* project = std::getenv("DEM_PROJECT_DIR"); project && *project) {
        fs::path const dir = fs::path(project) / "etc" / "plot";
        if (fs::is_directory(dir, ec)) return dir;
    }
    fs::path const self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        fs::path const dir = self.parent_path().parent_path() / "etc" / "plot";
        if (fs::is_directory(dir, ec)) return dir;
    }
    return std::nullopt;
}

std::optional<fs::path> findGnuplot() {
    char const* path = std::getenv("PATH");
    if (!path) return std::nullopt;
    std::string_view rest(path);
    while (true) {
        auto const colon = rest.find(':');
        std::string_view const dir = rest.substr(0, colon);
        fs::path const candidate = fs::path(dir.empty() ? "." : std::string(dir)) / "gnuplot";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
        if (colon == std::string_view::npos) break;
        rest.remove_prefix(colon + 1);
    }
    return std::nullopt;
}

bool runPlotScript(std::string const& application, std::string const& script, std::vector<std::string> const& args,
                   std::ostream& log) {
    auto const gnuplot = findGnuplot();
    if (!gnuplot) {
        log << application << ": -plot: gnuplot is not on PATH (install gnuplot-nox); the tables are written, no PNG\n";
        return false;
    }
    auto const dir = plotScriptDir();
    fs::path const file = dir ? *dir / script : fs::path("etc/plot") / script;
    std::error_code ec;
    if (!dir || !fs::is_regular_file(file, ec)) {
        log << application << ": -plot: no plot script '" << file.string()
            << "' (set DEM_PROJECT_DIR to the project folder); the tables are written, no PNG\n";
        return false;
    }
    std::vector<std::string> words{gnuplot->string(), "-c", file.string()};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_t child = 0;
    if (int const error = ::posix_spawn(&child, argv[0], nullptr, nullptr, argv.data(), environ); error != 0) {
        log << application << ": -plot: cannot start gnuplot: " << std::generic_category().message(error) << "\n";
        return false;
    }
    int status = 0;
    while (::waitpid(child, &status, 0) < 0) {
        if (errno != EINTR) {
            log << application << ": -plot: lost the gnuplot process\n";
            return false;
        }
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        log << application << ": -plot: gnuplot failed on " << script << " (exit status "
            << (WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) << ")\n";
        return false;
    }
    return true;
}

}  // namespace dem::post
