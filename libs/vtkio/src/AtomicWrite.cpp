#include "AtomicWrite.hpp"

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

namespace dem::vtkio::detail {

void writeFileAtomically(std::filesystem::path const& file, std::string_view contents) {
    // A name unique to this process, in the same folder so that the rename stays on one device.
    std::filesystem::path temporary = file;
    temporary += ".tmp." + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.close();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw std::runtime_error(file.string() + ": cannot write file");
        }
    }
    std::error_code error;
    std::filesystem::rename(temporary, file, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error(file.string() + ": cannot write file (" + error.message() + ")");
    }
}

}  // namespace dem::vtkio::detail
