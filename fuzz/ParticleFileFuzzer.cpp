// libFuzzer target: any bytes as a time folder's particles.vtp (and, the same bytes, its
// contacts.vtp). The reader must reject bad files with caseio::InputError; any other exception,
// a crash, a hang or a sanitizer report is a finding. VTK reads from a file, so the input is
// written to a private temporary file first.

#include "dem/caseio/InputError.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(std::uint8_t const* data, std::size_t size) {
    static std::filesystem::path const file =
        std::filesystem::temp_directory_path() / ("dem-fuzz-" + std::to_string(::getpid()) + ".vtp");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<char const*>(data), static_cast<std::streamsize>(size));
    }
    try {
        (void)dem::vtkio::readParticles(file);
    } catch (dem::caseio::InputError const&) {
    }
    try {
        (void)dem::vtkio::readContacts(file);
    } catch (dem::caseio::InputError const&) {
    }
    return 0;
}
