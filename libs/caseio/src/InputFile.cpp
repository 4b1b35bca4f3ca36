#include "dem/caseio/InputFile.hpp"

#include "dem/caseio/InputError.hpp"

#include <cerrno>
#include <iterator>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace dem::caseio {

namespace {

/// "a FIFO", "a character device"... for a file type that is not a plain file or a folder.
std::string kindOf(mode_t mode) {
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a plain file";
}

[[noreturn]] void refuse(std::string const& displayName, std::string const& why) {
    throw InputError(displayName + ": cannot read file (" + why + ")");
}

struct stat statusOf(std::filesystem::path const& file, std::string const& displayName) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) {
        int const error = errno;
        if (error == ENOENT) {
            struct stat link {};
            if (::lstat(file.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) refuse(displayName, "a link to a file that does not exist");
            refuse(displayName, "no such file");
        }
        refuse(displayName, std::strerror(error));
    }
    if (S_ISDIR(st.st_mode)) refuse(displayName, "it is a folder");
    if (!S_ISREG(st.st_mode)) refuse(displayName, "it is " + kindOf(st.st_mode) + ", expected a plain file");
    return st;
}

}  // namespace

void requirePlainFile(std::filesystem::path const& file, std::string const& displayName) {
    (void)statusOf(file, displayName);
}

void requireWritablePlace(std::filesystem::path const& root, std::filesystem::path const& file) {
    namespace fs = std::filesystem;
    fs::path const relative = file.lexically_relative(root);
    fs::path at = root;
    std::size_t const parts = static_cast<std::size_t>(std::distance(relative.begin(), relative.end()));
    std::size_t k = 0;
    for (fs::path const& part : relative) {
        at /= part;
        ++k;
        std::error_code ec;
        auto const status = fs::status(at, ec);
        if (!fs::exists(status)) return;  // created when written
        bool const leaf = k == parts;
        if (!leaf && !fs::is_directory(status)) {
            throw InputError(at.lexically_relative(root).string() + ": a file where a folder is needed (for " +
                             relative.string() + "); move it away");
        }
        if (leaf && !fs::is_regular_file(status)) {
            throw InputError(relative.string() + ": " + (fs::is_directory(status) ? "a folder" : "not a plain file") +
                             " where a file is to be written; move it away");
        }
    }
}

std::string readInputFile(std::filesystem::path const& file, std::string const& displayName,
                          std::uintmax_t maxBytes, std::string const& what) {
    struct stat const st = statusOf(file, displayName);
    auto const tooLarge = [&](std::uintmax_t bytes) {
        refuse(displayName, "it has " + std::to_string(bytes) + " bytes, too large to be " + what);
    };
    if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) tooLarge(static_cast<std::uintmax_t>(st.st_size));
    // O_NONBLOCK: should the file have become a FIFO since the check, open() does not wait.
    int const fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) refuse(displayName, std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } const closer{fd};
    struct stat opened {};
    if (::fstat(fd, &opened) != 0) refuse(displayName, std::strerror(errno));
    if (!S_ISREG(opened.st_mode)) refuse(displayName, "it is " + kindOf(opened.st_mode) + ", expected a plain file");
    std::string text;
    text.reserve(static_cast<std::size_t>(opened.st_size));
    char buffer[1 << 16];
    for (;;) {
        ssize_t const got = ::read(fd, buffer, sizeof buffer);
        if (got < 0) {
            if (errno == EINTR) continue;
            refuse(displayName, std::strerror(errno));
        }
        if (got == 0) break;
        if (text.size() + static_cast<std::size_t>(got) > maxBytes) tooLarge(text.size() + static_cast<std::size_t>(got));
        text.append(buffer, static_cast<std::size_t>(got));
    }
    return text;
}

}  // namespace dem::caseio
