#pragma once
/// \file AtomicFile.hpp
/// Writing files and time folders so that a crash, a kill or a full disk never leaves a partial
/// one behind (docs/user/case-format.md: "a failed run never leaves a partial time folder behind").
///
/// Both work the same way: the content goes to a hidden temporary sibling, named
/// ".<name>.tmp.<pid>", which is flushed to disk and then renamed over the target in one step.
/// Leftovers of a killed process are hidden, never listed as time folders, and removed by
/// CaseDirectory::removeStaleTemporaries().

#include <filesystem>
#include <string_view>

namespace dem::caseio {

/// Replaces `file` by `content` atomically: readers see either the old file or the whole new
/// one. The folder must exist. Throws std::system_error (naming the file) on failure, leaving
/// the old file as it was.
void writeFileAtomically(std::filesystem::path const& file, std::string_view content);

/// A folder (a time folder, "0.01") built in a hidden staging folder beside it and made visible
/// whole by commit():
///
///     AtomicDirectory folder(caseDir / "0.01");
///     writeParticles(folder.staging() / "particles.vtp", ...);
///     folder.commit();
///
/// If it is destroyed without commit() (an exception, an early return), the staging folder is
/// removed and the final folder is untouched.
class AtomicDirectory {
public:
    /// Creates the staging folder ".<name>.tmp.<pid>" beside `finalDir` (and the parent folders
    /// if needed); a stale staging folder of the same name is emptied first.
    explicit AtomicDirectory(std::filesystem::path finalDir);

    /// Removes the staging folder unless committed.
    ~AtomicDirectory();

    AtomicDirectory(AtomicDirectory const&) = delete;
    AtomicDirectory& operator=(AtomicDirectory const&) = delete;
    AtomicDirectory(AtomicDirectory&& other) noexcept;
    AtomicDirectory& operator=(AtomicDirectory&& other) noexcept;

    /// The folder to write into.
    std::filesystem::path const& staging() const { return staging_; }

    /// The folder that commit() creates or replaces.
    std::filesystem::path const& finalPath() const { return final_; }

    /// True once commit() has succeeded.
    bool committed() const { return committed_; }

    /// Flushes the staged files to disk and renames the staging folder to the final one. An
    /// existing final folder is replaced whole: swapped atomically with the staging folder where
    /// the file system allows it (Linux renameat2 RENAME_EXCHANGE), else moved aside to a hidden
    /// name first; then the old content is removed. Throws std::system_error on failure (the
    /// final folder then keeps its old content) and std::logic_error if called twice.
    void commit();

private:
    void discard() noexcept;

    std::filesystem::path final_;
    std::filesystem::path staging_;
    bool active_ = false;  ///< owns a staging folder that is neither committed nor discarded
    bool committed_ = false;
};

}  // namespace dem::caseio
