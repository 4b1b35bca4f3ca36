#include "dem/caseio/CaseDirectory.hpp"

#include "dem/caseio/InputError.hpp"
#include "dem/caseio/TimeName.hpp"

#include "TemporaryName.hpp"

#include <algorithm>
#include <cerrno>

#include <signal.h>
#include <unistd.h>

namespace dem::caseio {

namespace fs = std::filesystem;

namespace {

/// True if process `pid` exists (and is not this process).
bool isOtherLiveProcess(long pid)
{
    if (pid <= 0 || pid == static_cast<long>(::getpid())) {
        return false;
    }
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

CaseDirectory::CaseDirectory(fs::path root) : root_(std::move(root))
{
    std::error_code ec;
    if (!fs::is_directory(root_, ec)) {
        throw InputError("case '" + root_.string() + "' is not a directory" +
                         (fs::exists(root_, ec) ? "" : " (it does not exist)") +
                         "; give the case folder with -case DIR");
    }
}

Dictionary CaseDirectory::systemDict(std::string const& name) const
{
    return Dictionary::read(systemDir() / name, "system/" + name);
}

Dictionary CaseDirectory::constantDict(std::string const& name) const
{
    return Dictionary::read(constantDir() / name, "constant/" + name);
}

bool CaseDirectory::hasSystemDict(std::string const& name) const
{
    std::error_code ec;
    return fs::is_regular_file(systemDir() / name, ec);
}

bool CaseDirectory::hasConstantDict(std::string const& name) const
{
    std::error_code ec;
    return fs::is_regular_file(constantDir() / name, ec);
}

std::vector<TimeFolder> CaseDirectory::times() const
{
    std::vector<TimeFolder> folders;
    for (fs::directory_entry const& entry : fs::directory_iterator(root_)) {
        std::string name = entry.path().filename().string();
        if (name.empty() || name.front() == '.') {
            continue;
        }
        std::error_code ec;
        if (!entry.is_directory(ec)) {
            continue;
        }
        if (std::optional<double> const t = parseTimeName(name)) {
            folders.push_back({*t, std::move(name), entry.path()});
        }
    }
    std::sort(folders.begin(), folders.end(), [](TimeFolder const& a, TimeFolder const& b) {
        return a.value != b.value ? a.value < b.value : a.name < b.name;
    });
    for (std::size_t k = 1; k < folders.size(); ++k) {
        if (folders[k].value == folders[k - 1].value) {
            throw InputError(root_.string() + ": the time folders '" + folders[k - 1].name + "' and '" + folders[k].name +
                             "' name the same time; remove or rename one of them");
        }
    }
    return folders;
}

std::vector<std::string> CaseDirectory::filesNamedLikeTimes(double from, double to) const
{
    std::vector<std::string> names;
    for (fs::directory_entry const& entry : fs::directory_iterator(root_)) {
        std::string const name = entry.path().filename().string();
        if (name.empty() || name.front() == '.') continue;
        std::error_code ec;
        if (entry.is_directory(ec)) continue;
        if (std::optional<double> const t = parseTimeName(name); t && *t >= from && *t <= to) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::optional<TimeFolder> CaseDirectory::latestTime() const
{
    std::vector<TimeFolder> folders = times();
    if (folders.empty()) {
        return std::nullopt;
    }
    return std::move(folders.back());
}

std::vector<TimeFolder> CaseDirectory::select(TimeSelection const& selection) const
{
    return selection.apply(times());
}

fs::path CaseDirectory::timePath(double t, int precision) const
{
    return root_ / timeName(t, precision);
}

AtomicDirectory CaseDirectory::beginTimeFolder(double t, int precision) const
{
    return AtomicDirectory(timePath(t, precision));
}

void CaseDirectory::removeStaleTemporaries() const
{
    // root/postProcessing/<app>/<time>/<file> is the deepest place atomic writes go.
    constexpr int deepestLevel = 3;
    struct Stale {
        fs::path path;
        detail::TemporaryName name;
    };
    std::vector<Stale> stale;
    // Another process may be writing the case meanwhile: folders can vanish under the scan, and
    // a leftover may be gone by the time it is removed. Neither is an error here.
    std::error_code ec;
    fs::recursive_directory_iterator it(root_, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        std::optional<detail::TemporaryName> name =
            detail::parseTemporaryName(it->path().filename().string());
        if (name) {
            it.disable_recursion_pending();
            if (!isOtherLiveProcess(name->pid)) {
                stale.push_back({it->path(), std::move(*name)});
            }
        } else if (it.depth() >= deepestLevel) {
            it.disable_recursion_pending();
        }
    }
    for (Stale const& leftover : stale) {
        fs::path const target = leftover.path.parent_path() / leftover.name.target;
        if (leftover.name.isAside && !fs::exists(fs::symlink_status(target, ec))) {
            fs::rename(leftover.path, target, ec);  // the old folder is whole: put it back
        } else {
            fs::remove_all(leftover.path, ec);
        }
    }
}

fs::path CaseDirectory::postProcessingDir(std::string const& application,
                                          std::string const& timeName) const
{
    fs::path folder = root_ / "postProcessing" / application;
    if (!timeName.empty()) {
        folder /= timeName;
    }
    fs::create_directories(folder);
    return folder;
}

}  // namespace dem::caseio
