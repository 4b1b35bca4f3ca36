#include "dem/caseio/AtomicFile.hpp"

#include "FileSync.hpp"
#include "TemporaryName.hpp"

#include <cerrno>
#include <charconv>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace dem::caseio {

namespace detail {

namespace {

std::string pidText()
{
    return std::to_string(static_cast<long>(::getpid()));
}

/// ".<name><infix><pid>" beside `target`.
std::filesystem::path hiddenSibling(std::filesystem::path const& target, std::string_view infix)
{
    std::string name = ".";
    name += target.filename().string();
    name += infix;
    name += pidText();
    return target.parent_path() / name;
}

}  // namespace

std::filesystem::path stagingSibling(std::filesystem::path const& target)
{
    return hiddenSibling(target, ".tmp.");
}

std::filesystem::path asideSibling(std::filesystem::path const& target)
{
    return hiddenSibling(target, ".tmp.old.");
}

std::optional<TemporaryName> parseTemporaryName(std::string_view name)
{
    if (name.size() < 2 || name.front() != '.') {
        return std::nullopt;
    }
    std::size_t const lastDot = name.rfind('.');
    std::string_view const digits = name.substr(lastDot + 1);
    long pid = 0;
    auto const [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size()) {
        return std::nullopt;
    }
    std::string_view rest = name.substr(1, lastDot - 1);  // "<name>.tmp" or "<name>.tmp.old"
    TemporaryName parsed;
    parsed.pid = pid;
    constexpr std::string_view asideSuffix = ".tmp.old";
    constexpr std::string_view stagingSuffix = ".tmp";
    if (rest.size() > asideSuffix.size() && rest.ends_with(asideSuffix)) {
        parsed.isAside = true;
        rest.remove_suffix(asideSuffix.size());
    } else if (rest.size() > stagingSuffix.size() && rest.ends_with(stagingSuffix)) {
        rest.remove_suffix(stagingSuffix.size());
    } else {
        return std::nullopt;
    }
    parsed.target = std::string(rest);
    return parsed;
}

/// Flushes the file or folder at `path` to disk (best effort for folders, which some file
/// systems cannot fsync).
void syncPath(std::filesystem::path const& path, bool isDirectory)
{
    int const fd = ::open(path.c_str(), (isDirectory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
    if (fd < 0) {
        if (isDirectory) {
            return;
        }
        throw std::system_error(errno, std::generic_category(),
                                "cannot open '" + path.string() + "' to flush it");
    }
    int const status = ::fsync(fd);
    int const fsyncErrno = errno;
    ::close(fd);
    if (status != 0 && !isDirectory) {
        throw std::system_error(fsyncErrno, std::generic_category(),
                                "cannot flush '" + path.string() + "' to disk");
    }
}

}  // namespace detail

void writeFileAtomically(std::filesystem::path const& file, std::string_view content)
{
    std::filesystem::path const temporary = detail::stagingSibling(file);
    auto const failure = [&](int error, std::string const& what) {
        ::unlink(temporary.c_str());
        return std::system_error(error, std::generic_category(),
                                 "cannot write '" + file.string() + "' (" + what + ")");
    };

    int const fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        throw std::system_error(errno, std::generic_category(),
                                "cannot write '" + file.string() + "'");
    }
    std::size_t written = 0;
    while (written < content.size()) {
        ssize_t const n = ::write(fd, content.data() + written, content.size() - written);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            int const error = errno;
            ::close(fd);
            throw failure(error, "writing");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        int const error = errno;
        ::close(fd);
        throw failure(error, "flushing to disk");
    }
    if (::close(fd) != 0) {
        throw failure(errno, "closing");
    }
    if (::rename(temporary.c_str(), file.c_str()) != 0) {
        throw failure(errno, "renaming the temporary file");
    }
    std::filesystem::path const folder = file.parent_path().empty() ? "." : file.parent_path();
    detail::syncPath(folder, true);
}

}  // namespace dem::caseio
