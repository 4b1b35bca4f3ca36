#pragma once
/// \file Table.hpp
/// The plain-text tables of the post-processing outputs (docs/user/case-format.md): a first line "# "
/// followed by the column names, then one row of numbers per line, written with %.10g.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace dem::caseio {

/// Writes a whole table to `file` atomically (writeFileAtomically). Every row must have one
/// number per column (std::invalid_argument otherwise).
void writeTable(std::filesystem::path const& file, std::vector<std::string> const& columns,
                std::vector<std::vector<double>> const& rows);

/// A table that grows row by row as a run goes (postProcessing/energy/energy.dat), each row
/// flushed as it is appended, so that a killed run leaves every finished row readable.
class TableAppender {
public:
    /// Opens `file` for appending, creating it (and its folder) if needed. The header is written
    /// when the file is new or empty; an existing file with another header is an InputError. A
    /// last row without its line end (a run killed while writing it) is dropped.
    TableAppender(std::filesystem::path file, std::vector<std::string> columns);

    /// Drops the rows whose first column (time) is beyond `firstColumnValue` (to a relative
    /// 1e-9), rewriting the file atomically: a run restarted from an earlier time folder then
    /// continues the table without repeating times.
    void discardRowsAfter(double firstColumnValue);

    /// Appends one row (one number per column, else std::invalid_argument) and flushes it.
    void append(std::vector<double> const& row);

    std::filesystem::path const& file() const { return file_; }

private:
    void open();
    void dropUnfinishedLastRow();

    std::filesystem::path file_;
    std::vector<std::string> columns_;
    std::ofstream out_;
};

}  // namespace dem::caseio
