#pragma once
/// \file WriteFormat.hpp
/// How a .vtp file stores its arrays (system/controlDict `writeFormat`, docs/user/case-format.md).

namespace dem::vtkio {

/// binary: VTK XML "appended" data, raw (not base64-encoded) and zlib-compressed; the compact
///         default that ParaView reads fastest.
/// ascii:  every array inline as text; doubles are written with enough digits to read back
///         bit-exactly (shortest round-trip form), so an ascii restart is as exact as a binary one.
enum class WriteFormat { binary, ascii };

}  // namespace dem::vtkio
