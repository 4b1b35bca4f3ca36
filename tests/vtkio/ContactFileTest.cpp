/// contacts.vtp: exact round trips, the contract's cell arrays, and lines drawn to the nearest
/// periodic image.

#include "dem/vtkio/ContactFile.hpp"

#include "VtkioTestSupport.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <random>
#include <regex>
#include <stdexcept>

namespace dem::vtkio {
namespace {

using test::sameBits;
using test::ScratchFolder;

// 300 grains and 900 pairs (about 6 contacts per grain in a dense packing, 2 x 900 / 300).
constexpr Index grainCount = 300;
constexpr Index pairCount = 900;
FrameInfo const someFrame{0.25, 123456789012};

vtkSmartPointer<vtkPolyData> readWithVtk(std::filesystem::path const& file) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    return reader->GetOutput();
}

class ContactRoundTrip : public ::testing::TestWithParam<WriteFormat> {};

TEST_P(ContactRoundTrip, KeepsEveryValueBitForBit) {
    ScratchFolder folder;
    ParticleArrays const p = test::randomParticles(grainCount, 11);
    ContactArrays const c = test::randomContacts(p, pairCount, 12);
    writeContacts(folder / "contacts.vtp", c, p, Box{}, someFrame, GetParam());

    ContactFrame const frame = readContactsFrame(folder / "contacts.vtp");
    ContactArrays const& d = frame.contacts;
    ASSERT_EQ(d.size(), pairCount);
    EXPECT_EQ(d.ids, c.ids);
    EXPECT_EQ(d.bridge, c.bridge);
    for (Index k = 0; k < pairCount; ++k) {
        EXPECT_TRUE(sameBits(d.normalForce[k], c.normalForce[k])) << "pair " << k;
        for (int e = 0; e < 3; ++e) {
            EXPECT_TRUE(sameBits(d.tangentialForce(e, k), c.tangentialForce(e, k))) << k;
            EXPECT_TRUE(sameBits(d.tangentialSpring(e, k), c.tangentialSpring(e, k))) << k;
        }
    }
    EXPECT_TRUE(frame.hasTime);
    EXPECT_TRUE(frame.hasStep);
    EXPECT_EQ(frame.info.time, someFrame.time);
    EXPECT_EQ(frame.info.step, someFrame.step);
    EXPECT_EQ(readContacts(folder / "contacts.vtp").ids, c.ids);
}

TEST_P(ContactRoundTrip, KeepsTheRollingTorquesOfALawWithRollingResistance) {
    // rollingTorque is written where the law keeps one (ContactArrays::rolling) and read back bit
    // for bit; a file without it (every other law) reads as no rolling history.
    ScratchFolder folder;
    ParticleArrays const p = test::randomParticles(grainCount, 13);
    ContactArrays c = test::randomContacts(p, pairCount, 14);
    writeContacts(folder / "plain.vtp", c, p, Box{}, someFrame, GetParam());
    EXPECT_EQ(readWithVtk(folder / "plain.vtp")->GetCellData()->GetArray("rollingTorque"), nullptr);
    ContactArrays const plain = readContactsFrame(folder / "plain.vtp").contacts;
    EXPECT_FALSE(plain.rolling);
    EXPECT_EQ(plain.rollingTorque.cwiseAbs().maxCoeff(), 0.0);

    std::mt19937_64 rng(15);
    c.rolling = true;
    for (Index k = 0; k < pairCount; ++k) {
        for (int e = 0; e < 3; ++e) c.rollingTorque(e, k) = test::anyFiniteDouble(rng);
    }
    writeContacts(folder / "contacts.vtp", c, p, Box{}, someFrame, GetParam());
    ContactArrays const d = readContactsFrame(folder / "contacts.vtp").contacts;
    ASSERT_TRUE(d.rolling);
    for (Index k = 0; k < pairCount; ++k) {
        for (int e = 0; e < 3; ++e) EXPECT_TRUE(sameBits(d.rollingTorque(e, k), c.rollingTorque(e, k))) << k;
    }
}

TEST_P(ContactRoundTrip, KeepsAnEmptySet) {
    ScratchFolder folder;
    writeContacts(folder / "contacts.vtp", ContactArrays{}, ParticleArrays{}, Box{}, someFrame,
                  GetParam());
    ContactFrame const frame = readContactsFrame(folder / "contacts.vtp");
    EXPECT_EQ(frame.contacts.size(), 0);
    EXPECT_EQ(frame.info.step, someFrame.step);
}

TEST_P(ContactRoundTrip, ShowsTheContractArraysToVtk) {
    ScratchFolder folder;
    ParticleArrays const p = test::randomParticles(grainCount, 5);
    writeContacts(folder / "contacts.vtp", test::randomContacts(p, pairCount, 6), p, Box{},
                  someFrame, GetParam());
    vtkSmartPointer<vtkPolyData> poly = readWithVtk(folder / "contacts.vtp");
    ASSERT_EQ(poly->GetNumberOfLines(), pairCount);
    EXPECT_EQ(poly->GetNumberOfCells(), pairCount);
    EXPECT_EQ(poly->GetNumberOfPoints(), 2 * pairCount);  // each line its own two points
    EXPECT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);
    for (vtkIdType k = 0; k < pairCount; k += 97) EXPECT_EQ(poly->GetCellType(k), VTK_LINE);

    struct Expected {
        char const* name;
        int type;
        int components;
    };
    for (Expected const e :
         {Expected{"ids", VTK_TYPE_INT64, 2}, Expected{"normalForce", VTK_DOUBLE, 1},
          Expected{"tangentialForce", VTK_DOUBLE, 3}, Expected{"tangentialSpring", VTK_DOUBLE, 3},
          Expected{"bridge", VTK_UNSIGNED_CHAR, 1}}) {
        vtkDataArray* array = poly->GetCellData()->GetArray(e.name);
        ASSERT_NE(array, nullptr) << e.name;
        EXPECT_EQ(array->GetDataType(), e.type) << e.name;
        EXPECT_EQ(array->GetNumberOfComponents(), e.components) << e.name;
        EXPECT_EQ(array->GetNumberOfTuples(), pairCount) << e.name;
    }
    ASSERT_NE(poly->GetFieldData()->GetArray("time"), nullptr);
    EXPECT_EQ(poly->GetFieldData()->GetArray("time")->GetDataType(), VTK_DOUBLE);
    ASSERT_NE(poly->GetFieldData()->GetArray("step"), nullptr);
    EXPECT_EQ(poly->GetFieldData()->GetArray("step")->GetDataType(), VTK_TYPE_INT64);

    std::string const text = test::fileText(folder / "contacts.vtp");
    for (auto const& [name, type] : {std::pair{"ids", "Int64"},
                                     {"normalForce", "Float64"},
                                     {"tangentialForce", "Float64"},
                                     {"tangentialSpring", "Float64"},
                                     {"bridge", "UInt8"}}) {
        std::regex const header("<DataArray type=\"" + std::string(type) + "\" Name=\"" + name +
                                "\"");
        EXPECT_TRUE(std::regex_search(text, header)) << name << " should be " << type;
    }
}

INSTANTIATE_TEST_SUITE_P(BothFormats, ContactRoundTrip,
                         ::testing::Values(WriteFormat::binary, WriteFormat::ascii),
                         [](auto const& instance) {
                             return instance.param == WriteFormat::binary ? "binary" : "ascii";
                         });

TEST(ContactFile, BinaryIsAppendedRawAndZlibCompressed) {
    ScratchFolder folder;
    ParticleArrays const p = test::randomParticles(grainCount, 5);
    writeContacts(folder / "contacts.vtp", test::randomContacts(p, pairCount, 6), p, Box{},
                  someFrame, WriteFormat::binary);
    std::string const text = test::fileText(folder / "contacts.vtp");
    std::string const header = text.substr(0, text.find("<AppendedData"));
    EXPECT_NE(header.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(header.find("format=\"appended\""), std::string::npos);
    EXPECT_EQ(header.find("format=\"ascii\""), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
}

/// Two grains 0.1 mm and 0.5 mm either side of the x seam of a 28.6 mm periodic box
/// (constant/domain of docs/user/case-format.md), and a pair across the y seam: each line runs from grain i
/// to the image of j nearest to i, a 0.6 mm line over the seam, not a 28 mm one across the box.
TEST(ContactFile, DrawsPairsAcrossASeamToTheNearestImage) {
    ScratchFolder folder;
    Box const box{0.0286, 0.0286};
    ParticleArrays p;
    p.resize(4);
    p.id = {10, 11, 12, 13};
    p.position.col(0) = Eigen::Vector3d(0.0285, 0.010, 0.002);   // 0.1 mm left of x = 0.0286
    p.position.col(1) = Eigen::Vector3d(0.0005, 0.010, 0.002);   // 0.5 mm right of x = 0
    p.position.col(2) = Eigen::Vector3d(0.015, 0.0002, 0.004);   // just above y = 0
    p.position.col(3) = Eigen::Vector3d(0.015, 0.0280, 0.0045);  // just below y = 0.0286
    ContactArrays c;
    c.resize(3);
    c.ids = {{10, 11}, {13, 12}, {10, 12}};  // the third does not cross: drawn as is

    writeContacts(folder / "contacts.vtp", c, p, box, someFrame, WriteFormat::ascii);
    vtkSmartPointer<vtkPolyData> poly = readWithVtk(folder / "contacts.vtp");
    ASSERT_EQ(poly->GetNumberOfCells(), 3);

    auto end = [&](vtkIdType line, vtkIdType which) {
        vtkNew<vtkIdList> points;
        poly->GetCellPoints(line, points);
        double x[3];
        poly->GetPoint(points->GetId(which), x);
        return Eigen::Vector3d(x[0], x[1], x[2]);
    };
    // Pair (10, 11): from grain 10 to grain 11 shifted by +0.0286 in x.
    EXPECT_EQ(end(0, 0), p.position.col(0));
    EXPECT_NEAR(end(0, 1).x(), 0.0005 + 0.0286, 1e-15);
    EXPECT_EQ(end(0, 1).y(), 0.010);
    EXPECT_NEAR((end(0, 1) - end(0, 0)).norm(), 0.0006, 1e-15);
    // Pair (13, 12): from grain 13 to grain 12 shifted by +0.0286 in y.
    EXPECT_EQ(end(1, 0), p.position.col(3));
    EXPECT_NEAR(end(1, 1).y(), 0.0002 + 0.0286, 1e-15);
    EXPECT_EQ(end(1, 1).z(), 0.004);
    // Pair (10, 12): nearest image is the grain itself, exactly.
    EXPECT_EQ(end(2, 0), p.position.col(0));
    EXPECT_EQ(end(2, 1), p.position.col(2));
}

TEST(ContactFile, RefusesAPairWithAGrainThatIsNotThere) {
    ScratchFolder folder;
    ParticleArrays p;
    p.resize(2);
    p.id = {1, 2};
    ContactArrays c;
    c.resize(1);
    c.ids = {{1, 99}};
    EXPECT_THROW(
        writeContacts(folder / "contacts.vtp", c, p, Box{}, someFrame, WriteFormat::binary),
        std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(folder / "contacts.vtp"));
}

}  // namespace
}  // namespace dem::vtkio
