#pragma once
/// \file InputFile.hpp
/// Reading a user's input file whole, refusing what is not a plain file before it is opened:
/// a folder, a FIFO (opening it would wait for a writer for ever), a character device such as
/// /dev/zero (endless), a socket; links are followed. Every dictionary, VTK file and table that
/// an application reads goes through here.

#include <cstdint>
#include <filesystem>
#include <string>

namespace dem::caseio {

/// The whole content of `file`. InputError "<displayName>: cannot read file (<why>)" when it is
/// missing, not a plain file, unreadable, or larger than `maxBytes` (checked before reading and
/// while reading, so a file that grows meanwhile is cut off too). `what` names the kind of file
/// expected ("a dictionary"), for the message on a file that is too large.
std::string readInputFile(std::filesystem::path const& file, std::string const& displayName,
                          std::uintmax_t maxBytes, std::string const& what);

/// InputError as readInputFile() unless `file` is a plain file (or a link to one) that exists.
void requirePlainFile(std::filesystem::path const& file, std::string const& displayName);

/// InputError, before anything is written, unless `file` can be written where it is: every
/// folder above it, from `root` down, a folder or not there yet, and the file itself a plain file
/// or not there yet. Messages name the path relative to `root`.
void requireWritablePlace(std::filesystem::path const& root, std::filesystem::path const& file);

/// The largest input file any application reads: 4 GiB.
inline constexpr std::uintmax_t largestInputFile = std::uintmax_t(4) << 30;

}  // namespace dem::caseio
