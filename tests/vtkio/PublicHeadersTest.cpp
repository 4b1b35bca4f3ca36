/// The public headers stand on their own without VTK: this test links dem::vtkio alone (no VTK
/// include folders, docs/developer/architecture.md, "The libraries": the only target that links VTK) and still writes and reads.

#include "dem/vtkio/Collection.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/FrameInfo.hpp"
#include "dem/vtkio/ParticleFile.hpp"
#include "dem/vtkio/WriteFormat.hpp"

#include "dem/caseio/InputError.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#if __has_include(<vtkVersion.h>)
#error "VTK headers are visible to a user of dem::vtkio: link VTK PRIVATE"
#endif

namespace dem::vtkio {
namespace {

TEST(PublicHeaders, WorkWithoutVtkInSight) {
    auto const folder = std::filesystem::temp_directory_path() / "dem-vtkio-PublicHeaders";
    std::filesystem::create_directories(folder);
    ParticleArrays p;
    p.resize(2);
    p.id = {1, 2};
    p.radius.setConstant(5e-4);
    p.position(0, 1) = 1e-3;
    writeParticles(folder / "particles.vtp", p, FrameInfo{0.01, 100}, WriteFormat::binary);
    ParticleFrame const frame = readParticles(folder / "particles.vtp");
    EXPECT_EQ(frame.particles.id, p.id);
    EXPECT_EQ(frame.info.step, 100);
    EXPECT_THROW(readParticles(folder / "absent.vtp"), caseio::InputError);
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace dem::vtkio
