#pragma once
/// \file PlainTable.hpp
/// Reading the plain-text tables of the post-processing outputs (docs/user/case-format.md): a first line
/// "# " followed by the column names, then rows of numbers (postProcessing/energy/energy.dat).

#include <filesystem>
#include <string>
#include <vector>

namespace dem::post {

struct PlainTable {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;

    std::vector<int> lines;  ///< the line of each row in the file, for messages

    /// The index of column `name`; InputError naming the table and its columns if absent.
    std::size_t column(std::string const& name) const;
    /// InputError "<table>:<line>: ..." at the first row whose value of column `name` is NaN or
    /// infinite (what the tables' writers never write for it).
    void requireFinite(std::string const& name) const;
    /// InputError "<table>:<line>: ..." at the first row whose value of column `name` is below
    /// the row before (a time column out of order: two runs' rows mixed, say).
    void requireNonDecreasing(std::string const& name) const;
    std::string name;  ///< for messages
};

/// Reads `file` (caseio::readInputFile); messages name it `displayName`. InputError for a missing file, a first line
/// that is not "# names...", or a row whose numbers do not match the columns (file:line). A last
/// row without its line end (a run killed while writing it) is dropped, as TableAppender does.
PlainTable readPlainTable(std::filesystem::path const& file, std::string const& displayName);

}  // namespace dem::post
