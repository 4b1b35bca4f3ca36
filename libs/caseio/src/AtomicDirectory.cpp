#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/InputError.hpp"

#include "FileSync.hpp"
#include "TemporaryName.hpp"

#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>

namespace dem::caseio {

namespace fs = std::filesystem;

namespace {

/// Flushes every file and folder under `root`, and `root` itself.
void syncTree(fs::path const& root)
{
    for (fs::directory_entry const& entry : fs::recursive_directory_iterator(root)) {
        if (entry.is_regular_file()) {
            detail::syncPath(entry.path(), false);
        } else if (entry.is_directory()) {
            detail::syncPath(entry.path(), true);
        }
    }
    detail::syncPath(root, true);
}

std::system_error renameError(int error, fs::path const& from, fs::path const& to)
{
    return std::system_error(error, std::generic_category(),
                             "cannot rename '" + from.string() + "' to '" + to.string() + "'");
}

/// Swaps the names of `a` and `b` in one step. False where the file system or kernel cannot.
bool exchangeNames(fs::path const& a, fs::path const& b)
{
    if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) {
        return true;
    }
    if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP || errno == EOPNOTSUPP) {
        return false;
    }
    throw renameError(errno, a, b);
}

}  // namespace

AtomicDirectory::AtomicDirectory(fs::path finalDir)
    : final_(std::move(finalDir)), staging_(detail::stagingSibling(final_))
{
    if (final_.has_parent_path()) {
        fs::create_directories(final_.parent_path());
    }
    fs::remove_all(staging_);
    fs::create_directory(staging_);
    active_ = true;
}

AtomicDirectory::~AtomicDirectory()
{
    discard();
}

AtomicDirectory::AtomicDirectory(AtomicDirectory&& other) noexcept
    : final_(std::move(other.final_)),
      staging_(std::move(other.staging_)),
      active_(other.active_),
      committed_(other.committed_)
{
    other.active_ = false;
}

AtomicDirectory& AtomicDirectory::operator=(AtomicDirectory&& other) noexcept
{
    if (this != &other) {
        discard();
        final_ = std::move(other.final_);
        staging_ = std::move(other.staging_);
        active_ = other.active_;
        committed_ = other.committed_;
        other.active_ = false;
    }
    return *this;
}

void AtomicDirectory::discard() noexcept
{
    if (active_) {
        std::error_code ignored;
        fs::remove_all(staging_, ignored);
        active_ = false;
    }
}

void AtomicDirectory::commit()
{
    if (!active_) {
        throw std::logic_error("AtomicDirectory::commit: '" + final_.string() +
                               "' is already committed or was moved from");
    }
    syncTree(staging_);

    std::error_code ec;
    auto const existing = fs::symlink_status(final_, ec);
    bool const replacing = fs::exists(existing);
    // A folder is replaced whole; anything else of that name is the user's, and stays.
    if (replacing && !fs::is_directory(existing)) {
        throw InputError(final_.string() + ": a file of that name is in the way of the folder to be written; move it away");
    }
    if (!replacing) {
        if (::rename(staging_.c_str(), final_.c_str()) != 0) {
            throw renameError(errno, staging_, final_);
        }
    } else if (exchangeNames(staging_, final_)) {
        // The staging name now holds the old folder: the final name never went missing.
        fs::remove_all(staging_, ec);
    } else {
        // No atomic swap: move the old folder aside, put the new one in place, drop the old.
        // A crash in between leaves the old folder whole under the hidden aside name, which
        // CaseDirectory::removeStaleTemporaries() renames back.
        fs::path const aside = detail::asideSibling(final_);
        fs::remove_all(aside);
        if (::rename(final_.c_str(), aside.c_str()) != 0) {
            throw renameError(errno, final_, aside);
        }
        if (::rename(staging_.c_str(), final_.c_str()) != 0) {
            int const error = errno;
            ::rename(aside.c_str(), final_.c_str());
            throw renameError(error, staging_, final_);
        }
        fs::remove_all(aside, ec);
    }
    active_ = false;
    committed_ = true;
    detail::syncPath(final_.has_parent_path() ? final_.parent_path() : fs::path("."), true);
}

}  // namespace dem::caseio
