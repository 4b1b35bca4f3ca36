/// particles.vtp: exact round trips, the contract's arrays and types as VTK and ParaView see
/// them, the on-disk encodings, and a file written by hand as another tool would.

#include "dem/vtkio/ParticleFile.hpp"

#include "VtkioTestSupport.hpp"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <regex>
#include <stdexcept>

namespace dem::vtkio {
namespace {

using test::sameBits;
namespace fs = std::filesystem;
using test::ScratchFolder;

// 300 grains: "a few hundred" of the brief, enough to draw many exponents and both flags.
constexpr Index grainCount = 300;
// A time that is not a short decimal (0.1 + 0.2) and a step beyond 2^32.
FrameInfo const someFrame{0.1 + 0.2, (std::int64_t{1} << 33) + 7};

class ParticleRoundTrip : public ::testing::TestWithParam<WriteFormat> {};

TEST_P(ParticleRoundTrip, KeepsEveryValueBitForBit) {
    ScratchFolder folder;
    ParticleArrays const p = test::randomParticles(grainCount, 20240611);
    writeParticles(folder / "particles.vtp", p, someFrame, GetParam());

    ParticleFrame const frame = readParticles(folder / "particles.vtp");
    ParticleArrays const& q = frame.particles;
    ASSERT_EQ(q.size(), grainCount);
    EXPECT_EQ(q.id, p.id);
    EXPECT_EQ(q.fixed, p.fixed);
    for (Index i = 0; i < grainCount; ++i) {
        EXPECT_TRUE(sameBits(q.radius[i], p.radius[i])) << "grain " << i;
        for (int d = 0; d < 3; ++d) {
            EXPECT_TRUE(sameBits(q.position(d, i), p.position(d, i))) << "grain " << i;
            EXPECT_TRUE(sameBits(q.velocity(d, i), p.velocity(d, i))) << "grain " << i;
            EXPECT_TRUE(sameBits(q.angularVelocity(d, i), p.angularVelocity(d, i)))
                << "grain " << i;
        }
    }
    EXPECT_TRUE(frame.hasTime);
    EXPECT_TRUE(frame.hasStep);
    EXPECT_TRUE(sameBits(frame.info.time, someFrame.time));
    EXPECT_EQ(frame.info.step, someFrame.step);
    // Left for the solver to set from the density (ParticleFile.hpp).
    EXPECT_TRUE((q.mass.array() == 0).all());
    EXPECT_TRUE((q.invMass.array() == 0).all());
    EXPECT_TRUE((q.invInertia.array() == 0).all());
}

TEST_P(ParticleRoundTrip, KeepsAnEmptySet) {
    ScratchFolder folder;
    writeParticles(folder / "particles.vtp", ParticleArrays{}, FrameInfo{}, GetParam());
    ParticleFrame const frame = readParticles(folder / "particles.vtp");
    EXPECT_EQ(frame.particles.size(), 0);
    EXPECT_TRUE(frame.hasTime);
}

/// What a user's script sees through VTK's own reader: each contract array with its VTK type
/// and component count, one vertex cell per grain, and the field data.
TEST_P(ParticleRoundTrip, ShowsTheContractArraysToVtk) {
    ScratchFolder folder;
    ParticleArrays const p = test::randomParticles(grainCount, 7);
    writeParticles(folder / "particles.vtp", p, someFrame, GetParam());

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((folder / "particles.vtp").c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), grainCount);
    EXPECT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);  // Float64 points

    // XML "Int64" comes back as vtkTypeInt64Array, which is VTK_LONG_LONG where long long is the
    // 64-bit type (vtkType.h): not VTK_ID_TYPE, whatever array type was written.
    struct Expected {
        char const* name;
        int type;
        int components;
    };
    for (Expected const e :
         {Expected{"id", VTK_TYPE_INT64, 1}, Expected{"radius", VTK_DOUBLE, 1},
          Expected{"velocity", VTK_DOUBLE, 3}, Expected{"angularVelocity", VTK_DOUBLE, 3},
          Expected{"fixed", VTK_UNSIGNED_CHAR, 1}}) {
        vtkDataArray* array = poly->GetPointData()->GetArray(e.name);
        ASSERT_NE(array, nullptr) << e.name;
        EXPECT_EQ(array->GetDataType(), e.type) << e.name;
        EXPECT_EQ(array->GetNumberOfComponents(), e.components) << e.name;
        EXPECT_EQ(array->GetNumberOfTuples(), grainCount) << e.name;
    }
    EXPECT_EQ(VTK_TYPE_INT64, VTK_LONG_LONG);

    vtkDataArray* time = poly->GetFieldData()->GetArray("time");
    vtkDataArray* step = poly->GetFieldData()->GetArray("step");
    ASSERT_NE(time, nullptr);
    ASSERT_NE(step, nullptr);
    EXPECT_EQ(time->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(time->GetNumberOfTuples(), 1);
    EXPECT_EQ(step->GetDataType(), VTK_TYPE_INT64);
    EXPECT_EQ(step->GetNumberOfTuples(), 1);

    // One vertex cell per grain, each on its own point, so ParaView draws every grain.
    EXPECT_EQ(poly->GetNumberOfVerts(), grainCount);
    EXPECT_EQ(poly->GetNumberOfCells(), grainCount);
    vtkCellArray* verts = poly->GetVerts();
    for (vtkIdType i = 0; i < grainCount; ++i) {
        ASSERT_EQ(verts->GetCellSize(i), 1);
    }
}

/// The XML itself names the contract's types (in either format the array headers are text).
TEST_P(ParticleRoundTrip, NamesTheContractTypesInTheXml) {
    ScratchFolder folder;
    writeParticles(folder / "particles.vtp", test::randomParticles(10, 1), someFrame, GetParam());
    std::string const text = test::fileText(folder / "particles.vtp");
    for (auto const& [name, type] : {std::pair{"id", "Int64"},
                                     {"radius", "Float64"},
                                     {"velocity", "Float64"},
                                     {"angularVelocity", "Float64"},
                                     {"fixed", "UInt8"},
                                     {"time", "Float64"},
                                     {"step", "Int64"}}) {
        std::regex const header("<DataArray type=\"" + std::string(type) + "\" Name=\"" + name +
                                "\"");
        EXPECT_TRUE(std::regex_search(text, header)) << name << " should be " << type;
    }
    EXPECT_TRUE(std::regex_search(text, std::regex("<DataArray type=\"Float64\" Name=\"velocity\" "
                                                   "NumberOfComponents=\"3\"")));
    EXPECT_TRUE(std::regex_search(text, std::regex("<Points>\\s*<DataArray type=\"Float64\"")));
}

INSTANTIATE_TEST_SUITE_P(BothFormats, ParticleRoundTrip,
                         ::testing::Values(WriteFormat::binary, WriteFormat::ascii),
                         [](auto const& instance) {
                             return instance.param == WriteFormat::binary ? "binary" : "ascii";
                         });

TEST(ParticleFile, BinaryIsAppendedRawAndZlibCompressed) {
    ScratchFolder folder;
    writeParticles(folder / "particles.vtp", test::randomParticles(grainCount, 3), someFrame,
                   WriteFormat::binary);
    std::string const text = test::fileText(folder / "particles.vtp");
    std::string const header = text.substr(0, text.find("<AppendedData"));
    EXPECT_NE(header.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(header.find("format=\"appended\""), std::string::npos);
    EXPECT_EQ(header.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(header.find("format=\"binary\""), std::string::npos);  // inline base64 blocks
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
}

TEST(ParticleFile, AsciiIsInlineText) {
    ScratchFolder folder;
    writeParticles(folder / "particles.vtp", test::randomParticles(20, 3), someFrame,
                   WriteFormat::ascii);
    std::string const text = test::fileText(folder / "particles.vtp");
    EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);
    EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
    // The magnitude-range caches that VTK would write as an unreadable "inf" are left out
    // (PolyDataFile.cpp, withoutNormRangeKeys).
    EXPECT_EQ(text.find("InformationKey"), std::string::npos);
}

/// VTK 9.1's ascii writer prints doubles in shortest round-trip form; these are the classic
/// failures of a fixed 6-, 11- or 15-digit format.
TEST(ParticleFile, AsciiKeepsDoublesThatShortFormatsLose) {
    ScratchFolder folder;
    std::vector<double> const hard = {0.1 + 0.2,
                                      1.0 / 3.0,
                                      5e-324 /* smallest subnormal */,
                                      2.2250738585072014e-308 /* smallest normal */,
                                      1.7976931348623157e308 /* largest */,
                                      123456789.12345679,
                                      1e-5,
                                      -2.5e-7};
    ParticleArrays p;
    p.resize(static_cast<Index>(hard.size()));
    for (std::size_t i = 0; i < hard.size(); ++i) {
        p.id[i] = static_cast<GrainId>(i);
        p.radius[i] = std::abs(hard[i]);
        p.position.col(i).setConstant(hard[i]);  // norm overflows for the largest: no "inf" key
        p.velocity.col(i).setConstant(hard[i]);
    }
    writeParticles(folder / "particles.vtp", p, FrameInfo{1e-5, 1}, WriteFormat::ascii);
    ParticleFrame const frame = readParticles(folder / "particles.vtp");
    for (std::size_t i = 0; i < hard.size(); ++i) {
        EXPECT_TRUE(sameBits(frame.particles.position(0, i), hard[i])) << hard[i];
        EXPECT_TRUE(sameBits(frame.particles.velocity(2, i), hard[i])) << hard[i];
        EXPECT_TRUE(sameBits(frame.particles.radius[i], p.radius[i])) << hard[i];
    }
    EXPECT_TRUE(sameBits(frame.info.time, 1e-5));
}

/// The one double that ascii does not keep bit for bit: VTK 9.1 prints -0.0 as "0". The value
/// still compares equal (-0.0 == 0.0); binary keeps the sign.
TEST(ParticleFile, NegativeZeroKeepsItsSignInBinaryOnly) {
    ScratchFolder folder;
    ParticleArrays p;
    p.resize(1);
    p.radius[0] = 1e-3;
    p.velocity(0, 0) = -0.0;
    writeParticles(folder / "binary.vtp", p, FrameInfo{}, WriteFormat::binary);
    writeParticles(folder / "ascii.vtp", p, FrameInfo{}, WriteFormat::ascii);
    double const binary = readParticles(folder / "binary.vtp").particles.velocity(0, 0);
    double const ascii = readParticles(folder / "ascii.vtp").particles.velocity(0, 0);
    EXPECT_TRUE(std::signbit(binary));
    EXPECT_EQ(ascii, 0.0);
    EXPECT_FALSE(std::signbit(ascii));  // documents VTK's behaviour; flip if VTK starts keeping it
}

TEST(ParticleFile, AWriteThatFailsNamesTheFileAndLeavesNothing) {
    ScratchFolder folder;
    fs::path const file = folder / "no-such-folder" / "particles.vtp";
    try {
        writeParticles(file, test::randomParticles(5, 2), someFrame, WriteFormat::binary);
        ADD_FAILURE() << "no error";
    } catch (std::runtime_error const& error) {
        EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
    }
    EXPECT_TRUE(fs::is_empty(folder.path()));
}

/// tests/vtkio/data/handmade_particles.vtp, written by hand as a text file: Int32 ids, Float32
/// radii and points, no vertex cells and no field data.
TEST(ParticleFile, ReadsAHandmadeFile) {
    ParticleFrame const frame =
        readParticles(std::filesystem::path(DEM_TEST_DATA_DIR) / "handmade_particles.vtp");
    ParticleArrays const& p = frame.particles;
    ASSERT_EQ(p.size(), 3);
    EXPECT_EQ(p.id, (std::vector<GrainId>{7, 8, 42}));
    EXPECT_EQ(p.fixed, (std::vector<std::uint8_t>{1, 1, 0}));
    // Float32 in the file: the reader gives the float's exact double value.
    EXPECT_EQ(p.radius[0], static_cast<double>(0.0005f));
    EXPECT_EQ(p.radius[2], static_cast<double>(0.00075f));
    EXPECT_EQ(p.position(0, 1), static_cast<double>(0.001f));
    EXPECT_EQ(p.position(2, 2), static_cast<double>(0.0012f));
    // Float64 in the file: exact.
    EXPECT_EQ(p.velocity(0, 2), 0.25);
    EXPECT_EQ(p.velocity(2, 2), -0.125);
    EXPECT_EQ(p.angularVelocity(1, 2), 3.5);
    EXPECT_EQ(p.velocity(0, 0), 0.0);
    EXPECT_FALSE(frame.hasTime);
    EXPECT_FALSE(frame.hasStep);
    EXPECT_EQ(frame.info.time, 0.0);
}

}  // namespace
}  // namespace dem::vtkio
