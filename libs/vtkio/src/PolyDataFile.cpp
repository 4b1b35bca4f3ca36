#include "PolyDataFile.hpp"

#include "NumericArrays.hpp"

#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/InputFile.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkOutputWindow.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <new>
#include <regex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace dem::vtkio::detail {

namespace {

/// Counts the ErrorEvents (and WarningEvents) of the VTK objects it observes. Observing an
/// object's ErrorEvent also stops VTK from printing that error to vtkOutputWindow.
struct VtkDiagnostics {
    int errors = 0;
    int warnings = 0;
    std::string firstError;

    static void record(vtkObject*, unsigned long event, void* self, void* callData) {
        auto* diagnostics = static_cast<VtkDiagnostics*>(self);
        if (event == vtkCommand::ErrorEvent) {
            if (diagnostics->errors++ == 0 && callData)
                diagnostics->firstError = static_cast<char const*>(callData);
        } else {
            ++diagnostics->warnings;
        }
    }
};

vtkSmartPointer<vtkCallbackCommand> observerOf(VtkDiagnostics& diagnostics) {
    auto command = vtkSmartPointer<vtkCallbackCommand>::New();
    command->SetCallback(&VtkDiagnostics::record);
    command->SetClientData(&diagnostics);
    return command;
}

void observe(vtkObject* object, vtkCallbackCommand* command) {
    if (!object) return;
    object->AddObserver(vtkCommand::ErrorEvent, command);
    object->AddObserver(vtkCommand::WarningEvent, command);
}

/// VTK's own console output off, once per process: every VTK error this library meets becomes
/// one exception naming the file (the observers above), but objects that the reader creates
/// inside (vtkPoints given a 2-component array, say) report to the console through vtkLogger,
/// which would put a second, multi-line message on stderr.
void silenceVtkConsole() {
    static bool const done = [] {
        vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
        vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
        return true;
    }();
    (void)done;
}

/// The text of an ascii VTK file without its `<InformationKey name="L2_NORM_...">` elements.
/// They only cache the range of a vector array's magnitude, and VTK 9.1 writes an infinite one as
/// "inf", which its own reader then rejects: a vector whose norm overflows (any component beyond
/// about 1e154) would make the whole file unreadable. Each element fills whole lines.
std::string withoutNormRangeKeys(std::string const& text) {
    static constexpr std::string_view open = "<InformationKey name=\"L2_NORM";
    static constexpr std::string_view close = "</InformationKey>";
    std::string out;
    out.reserve(text.size());
    std::size_t copied = 0;
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, copied)) {
        std::size_t const lineStart = text.find_last_not_of(' ', at - 1) + 1;
        std::size_t end = text.find(close, at);
        if (end == std::string::npos) break;
        end += close.size();
        if (end < text.size() && text[end] == '\n') ++end;
        out.append(text, copied, lineStart - copied);
        copied = end;
    }
    out.append(text, copied, std::string::npos);
    return out;
}

/// The gist of a VTK error message, on one line: "ERROR: In <source>, line <n>\n<Class>
/// (0x...): <text>\n\n" becomes "<text>" with runs of white space made single spaces.
std::string vtkReason(std::string const& message) {
    static std::regex const sourceObject(R"(^\s*[A-Za-z_][A-Za-z0-9_]* \(0x[0-9a-fA-F]+\): )");
    std::size_t const firstLineEnd = message.find('\n');
    bool const hasSourceLine =
        message.rfind("ERROR: In ", 0) == 0 && firstLineEnd != std::string::npos;
    std::string const text = std::regex_replace(
        hasSourceLine ? message.substr(firstLineEnd + 1) : message, sourceObject, "");
    std::string out;
    // VTK 9.1 names the PointData element for a bad cell data array too.
    static std::regex const wrongBlock(R"re((cell data array "[^"]*") from PointData)re");
    for (char ch : std::regex_replace(text, wrongBlock, "$1")) {
        bool const space = std::isspace(static_cast<unsigned char>(ch)) != 0;
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : ch;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

}  // namespace

void writePolyData(std::filesystem::path const& file, vtkPolyData* poly, FrameInfo info,
                   WriteFormat format) {
    vtkNew<vtkDoubleArray> time;
    time->SetName("time");
    time->InsertNextValue(info.time);
    vtkNew<vtkTypeInt64Array> step;
    step->SetName("step");
    step->InsertNextValue(info.step);
    vtkNew<vtkDoubleArray> originTime;
    originTime->SetName("originTime");
    originTime->InsertNextValue(info.originTime);
    vtkNew<vtkTypeInt64Array> originStep;
    originStep->SetName("originStep");
    originStep->InsertNextValue(info.originStep);
    vtkNew<vtkFieldData> fieldData;
    fieldData->AddArray(time);
    fieldData->AddArray(step);
    fieldData->AddArray(originTime);
    fieldData->AddArray(originStep);
    poly->SetFieldData(fieldData);

    silenceVtkConsole();
    VtkDiagnostics diagnostics;
    auto command = observerOf(diagnostics);
    vtkNew<vtkXMLPolyDataWriter> writer;
    observe(writer, command.Get());
    observe(writer->GetExecutive(), command.Get());
    writer->SetInputData(poly);
    writer->SetWriteToOutputString(true);
    // UInt64 block headers: arrays over 4 GiB stay writable; ParaView reads both.
    writer->SetHeaderTypeToUInt64();
    if (format == WriteFormat::binary) {
        writer->SetDataModeToAppended();
        writer->SetEncodeAppendedData(false);  // raw bytes, not base64
        writer->SetCompressorTypeToZLib();
    } else {
        writer->SetDataModeToAscii();
        writer->SetCompressorTypeToNone();
    }
    if (writer->Write() != 1 || diagnostics.errors > 0) {
        std::string const reason = vtkReason(diagnostics.firstError);
        throw std::runtime_error(file.string() + ": cannot write VTK file" +
                                 (reason.empty() ? std::string() : "; VTK reports: " + reason));
    }
    if (format == WriteFormat::ascii) {
        caseio::writeFileAtomically(file, withoutNormRangeKeys(writer->GetOutputString()));
    } else {
        // VTK 9.1 writes no such keys in appended mode.
        caseio::writeFileAtomically(file, writer->GetOutputString());
    }
}

namespace {

/// The dataset type named by the `<VTKFile type="...">` near the start of a file's text, or "" if
/// its first few kilobytes have no such tag (not VTK XML).
std::string vtkFileType(std::string_view text) {
    std::string const head(text.substr(0, 4096));
    static std::regex const tag(R"(<VTKFile[^>]*\stype\s*=\s*["']([A-Za-z]+)["'])");
    std::smatch match;
    return std::regex_search(head, match, tag) ? match[1].str() : std::string();
}

/// The text with an empty `<PointData></PointData>` and `<CellData></CellData>` in every
/// `<Piece>` that has none. Both are optional in VTK XML, but VTK 9.1 dereferences a missing
/// PointData element while it composes the message for a bad value in another block (a SIGSEGV
/// on a hand-written contacts.vtp with only CellData). Appended data is untouched: its offsets
/// count from its own start.
std::string withAttributeBlocks(std::string text) {
    std::size_t const appended = std::min(text.find("<AppendedData"), text.size());
    for (std::size_t at = text.find("<Piece"); at < appended; at = text.find("<Piece", at + 1)) {
        std::size_t const tagEnd = text.find('>', at);
        if (tagEnd == std::string::npos || tagEnd >= appended) break;
        if (text[tagEnd - 1] == '/') continue;  // an empty <Piece/>: nothing to read in it
        std::size_t const pieceEnd = std::min(text.find("</Piece>", tagEnd), appended);
        std::string_view const piece = std::string_view(text).substr(tagEnd, pieceEnd - tagEnd);
        std::string missing;
        for (char const* block : {"PointData", "CellData"}) {
            if (piece.find(std::string("<") + block) == std::string_view::npos) {
                missing += std::string("<") + block + "></" + block + ">";
            }
        }
        text.insert(tagEnd + 1, missing);
    }
    return text;
}

/// Checks the size headers of raw appended data against the file, before VTK allocates what they
/// declare: a damaged block header would otherwise ask for terabytes (found by fuzz/). Each
/// array's header must lie inside the appended section, its compressed blocks must fit in what
/// follows, and no block may inflate beyond zlib's largest ratio (about 1032:1).
/// Every DataArray must name one of the types VTK's XML reader knows: with another ("Int28",
/// found by fuzz/) or none, VTK 9.1 creates no array and dereferences it (a SIGSEGV).
void checkArrayTypes(std::filesystem::path const& file, std::string_view head) {
    static std::regex const dataArray(R"re(<DataArray\b[^>]*>)re");
    static std::regex const typeAttribute(R"re(\stype\s*=\s*"([^"]*)")re");
    static std::array<std::string_view, 11> const known = {"Int8",   "UInt8",  "Int16",   "UInt16",  "Int32", "UInt32",
                                                            "Int64",  "UInt64", "Float32", "Float64", "String"};
    for (std::cregex_iterator m(head.data(), head.data() + head.size(), dataArray), last; m != last; ++m) {
        std::cmatch type;
        std::string const tag = m->str();
        std::string const name = [&] {
            static std::regex const nameAttribute(R"re(\sName\s*=\s*"([^"]*)")re");
            std::smatch n;
            if (!std::regex_search(tag, n, nameAttribute)) return std::string("without a Name");
            // Appended, not "'" + ... + "'": GCC 12 warns of an overlap there that cannot be (-Wrestrict).
            std::string quoted(1, '\'');
            quoted.append(n[1].first, n[1].second).push_back('\'');
            return quoted;
        }();
        if (!std::regex_search(tag.c_str(), type, typeAttribute)) {
            fail(file, "cannot read file (not a VTK XML PolyData file or truncated); DataArray " + name + " has no type");
        }
        if (std::find(known.begin(), known.end(), std::string_view(type[1].first, static_cast<std::size_t>(type[1].length()))) ==
            known.end()) {
            fail(file, "cannot read file (not a VTK XML PolyData file or truncated); DataArray " + name + " has unknown type '" +
                           type[1].str() + "'");
        }
    }
}

/// The counts a Piece declares (NumberOfPoints, NumberOfLines, ...) against what the file can hold:
/// VTK allocates them before it reads a value, so a damaged count (4e12 points in a 1 kB file)
/// would ask for terabytes. Each point or cell needs at least a 4-byte value, compressed at most
/// at zlib's largest ratio (about 1032:1).
void checkDeclaredCounts(std::filesystem::path const& file, std::string_view head, std::size_t fileSize) {
    static std::regex const count(R"re(NumberOf(Points|Verts|Lines|Strips|Polys)\s*=\s*"\s*([0-9]{1,30})\s*")re");
    double const room = 1032.0 * static_cast<double>(fileSize) / 4.0 + 1024.0;
    for (std::cregex_iterator m(head.data(), head.data() + head.size(), count), last; m != last; ++m) {
        if (std::stod((*m)[2].str()) > room) {
            fail(file, "cannot read file (not a VTK XML PolyData file or truncated); it declares " + (*m)[2].str() + " " +
                           std::string((*m)[1].str() == "Points" ? "points" : "cells") + ", more than a file of " +
                           std::to_string(fileSize) + " bytes can hold");
        }
    }
}

void checkAppendedSizes(std::filesystem::path const& file, std::string const& text) {
    std::size_t const appended = text.find("<AppendedData");
    if (appended == std::string::npos) return;
    std::size_t const underscore = text.find('_', appended);
    if (underscore == std::string::npos) return;  // VTK reports this itself
    std::string_view const head(text.data(), appended);
    std::size_t const tagEnd = text.find('>', appended);
    if (tagEnd == std::string::npos || tagEnd > underscore) return;
    if (std::string_view(text).substr(appended, tagEnd - appended).find("encoding=\"raw\"") == std::string_view::npos) {
        return;  // base64: VTK decodes and checks it
    }
    bool const wide = head.find("header_type=\"UInt64\"") != std::string_view::npos;
    bool const compressed = head.find("compressor=\"vtkZLibDataCompressor\"") != std::string_view::npos;
    std::size_t const base = underscore + 1, end = text.size();
    std::size_t const word = wide ? 8 : 4;
    auto number = [&](std::size_t at) -> std::uint64_t {
        std::uint64_t v = 0;
        for (std::size_t k = 0; k < word; ++k) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(text[at + k])) << (8 * k);
        return v;
    };
    static std::regex const offsetAttribute(R"re(offset\s*=\s*"(\d{1,18})")re");
    auto damaged = [&] { fail(file, "cannot read file (not a VTK XML PolyData file or truncated); a data block declares an impossible size (the file is damaged or cut short)"); };
    for (std::cregex_iterator m(head.data(), head.data() + head.size(), offsetAttribute), last; m != last; ++m) {
        std::uint64_t const offset = std::stoull((*m)[1].str());
        if (offset > end - base) damaged();
        std::size_t at = base + static_cast<std::size_t>(offset);
        if (!compressed) {
            if (end - at < word || number(at) > end - at - word) damaged();
            continue;
        }
        if (end - at < 3 * word) damaged();
        std::uint64_t const blocks = number(at), blockSize = number(at + word), lastSize = number(at + 2 * word);
        at += 3 * word;
        if (blocks > (end - at) / word || lastSize > blockSize) damaged();
        std::uint64_t room = end - at - blocks * word;
        for (std::uint64_t b = 0; b < blocks; ++b, at += word) {
            std::uint64_t const size = number(at);
            // Every block inflates to blockSize but the last, which inflates to lastSize (0: full).
            std::uint64_t const inflated = b + 1 == blocks && lastSize != 0 ? lastSize : blockSize;
            if (size > room || inflated > 1032 * size + 1024) damaged();
            room -= size;
        }
    }
}

}  // namespace

vtkSmartPointer<vtkPolyData> readPolyData(std::filesystem::path const& file) {
    // Read once, checked and parsed from memory: what VTK parses is what was checked.
    std::string text = caseio::readInputFile(file, file.string(), caseio::largestInputFile, "a VTK file");
    if (text.empty()) fail(file, "cannot read file (it is empty)");
    std::string const type = vtkFileType(text);
    if (!type.empty() && type != "PolyData") {
        fail(file, "cannot read file (it is VTK XML " + type + ", expected PolyData)");
    }
    checkArrayTypes(file, std::string_view(text).substr(0, text.find("<AppendedData")));
    checkDeclaredCounts(file, std::string_view(text).substr(0, text.find("<AppendedData")), text.size());
    checkAppendedSizes(file, text);
    text = withAttributeBlocks(std::move(text));
    silenceVtkConsole();
    VtkDiagnostics diagnostics;
    auto command = observerOf(diagnostics);
    vtkNew<vtkXMLPolyDataReader> reader;
    observe(reader, command.Get());
    observe(reader->GetExecutive(), command.Get());
    reader->SetParserErrorObserver(command);
    reader->SetReaderErrorObserver(command);
    reader->ReadFromInputStringOn();
    reader->SetInputString(text);
    try {
        reader->Update();
    } catch (std::bad_alloc const&) {
        // A damaged binary file: a block header (or an array's size) promises more data than
        // memory holds, and VTK allocates it before it finds the data missing (found by fuzz/).
        fail(file, "cannot read file (not a VTK XML PolyData file or truncated); a data block declares an impossible size (the file is damaged or cut short)");
    } catch (std::length_error const&) {
        fail(file, "cannot read file (not a VTK XML PolyData file or truncated); a data block declares an impossible size (the file is damaged or cut short)");
    }
    vtkPolyData* output = reader->GetOutput();
    if (diagnostics.errors > 0 || reader->GetErrorCode() != 0 || !output) {
        std::string const reason = vtkReason(diagnostics.firstError);
        fail(file, "cannot read file (not a VTK XML PolyData file or truncated)" +
                       (reason.empty() ? std::string() : "; VTK reports: " + reason));
    }
    return output;
}

}  // namespace dem::vtkio::detail
