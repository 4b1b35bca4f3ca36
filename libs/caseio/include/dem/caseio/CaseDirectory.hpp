#pragma once
/// \file CaseDirectory.hpp
/// A case directory (docs/user/case-format.md, "Layout"): system/ and constant/ dictionaries, time
/// folders, postProcessing/, and the hidden temporaries of atomic writes.

#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/Dictionary.hpp"
#include "dem/caseio/TimeFolder.hpp"
#include "dem/caseio/TimeSelection.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dem::caseio {

class CaseDirectory {
public:
    /// The case at `root`; InputError "case '<root>' is not a directory" if it is not an existing
    /// folder.
    explicit CaseDirectory(std::filesystem::path root);

    std::filesystem::path const& root() const { return root_; }
    std::filesystem::path systemDir() const { return root_ / "system"; }
    std::filesystem::path constantDir() const { return root_ / "constant"; }

    /// system/<name>, with messages naming it "system/<name>".
    Dictionary systemDict(std::string const& name) const;
    /// constant/<name>, with messages naming it "constant/<name>".
    Dictionary constantDict(std::string const& name) const;

    bool hasSystemDict(std::string const& name) const;
    bool hasConstantDict(std::string const& name) const;

    /// Every folder whose whole name is a time ("0", "0.01", "1e-05"), sorted by value (0, 0.5,
    /// 1, 10; not as text). Hidden folders (temporaries of atomic writes) and other names
    /// ("constant", "0.orig") are ignored. InputError if two folders name the same time
    /// ("1e-06" and "0.000001").
    std::vector<TimeFolder> times() const;

    /// The names of the entries in the case folder that are not folders (files, links to files)
    /// but are named like a time between `from` and `to`: a run writing those times would find
    /// them in its way.
    std::vector<std::string> filesNamedLikeTimes(double from, double to) const;

    /// The last of times(), or nullopt if there are none.
    std::optional<TimeFolder> latestTime() const;

    /// selection.apply(times()).
    std::vector<TimeFolder> select(TimeSelection const& selection) const;

    /// root / timeName(t, precision).
    std::filesystem::path timePath(double t, int precision = 6) const;

    /// An AtomicDirectory for timePath(t, precision): write into its staging() and commit().
    AtomicDirectory beginTimeFolder(double t, int precision = 6) const;

    /// Removes the hidden ".<name>.tmp.<pid>" leftovers of killed writers anywhere in the case
    /// (a few levels deep), except those of processes that are still running (another
    /// application writing the same case). An old folder moved aside by an interrupted
    /// AtomicDirectory::commit() is renamed back if its folder is missing. Call it before
    /// writing, when an application starts.
    void removeStaleTemporaries() const;

    /// postProcessing/<application>/<timeName> (or postProcessing/<application> when
    /// `timeName` is empty), created if needed.
    std::filesystem::path postProcessingDir(std::string const& application,
                                            std::string const& timeName) const;

private:
    std::filesystem::path root_;
};

}  // namespace dem::caseio
