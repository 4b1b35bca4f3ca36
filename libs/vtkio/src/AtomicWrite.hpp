#pragma once
/// \file AtomicWrite.hpp
/// Stand-in for dem::caseio::writeFileAtomically until libs/caseio provides it: write next to
/// the target, then rename over it, so a reader sees the old file or the new one, never a part.

#include <filesystem>
#include <string_view>

namespace dem::vtkio::detail {

/// Replace file by contents atomically. Throws std::runtime_error naming the file on failure
/// (and leaves no temporary behind).
void writeFileAtomically(std::filesystem::path const& file, std::string_view contents);

}  // namespace dem::vtkio::detail
