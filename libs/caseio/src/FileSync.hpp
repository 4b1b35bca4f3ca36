#pragma once
/// \file FileSync.hpp
/// Flushing to disk before a rename makes the renamed file or folder durable. Internal to
/// dem_caseio; defined in AtomicFile.cpp.

#include <filesystem>

namespace dem::caseio::detail {

/// fsync()s the file or folder at `path`. Throws std::system_error for a file that cannot be
/// flushed; for a folder it is best effort (some file systems cannot fsync folders).
void syncPath(std::filesystem::path const& path, bool isDirectory);

}  // namespace dem::caseio::detail
