/// Broken particles.vtp and contacts.vtp files: each gives one InputError that names the file and
/// what is wrong, and VTK prints nothing of its own.

#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include "dem/caseio/InputError.hpp"

#include "VtkioTestSupport.hpp"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <functional>
#include <limits>

namespace dem::vtkio {
namespace {

using test::ScratchFolder;
namespace fs = std::filesystem;

double const nan = std::numeric_limits<double>::quiet_NaN();
double const inf = std::numeric_limits<double>::infinity();

/// Six grains with ids 1..6, 1 mm radius, on a 3 x 2 grid 2 mm apart, grain 1 fixed.
ParticleArrays sixGrains() {
    ParticleArrays p;
    p.resize(6);
    for (Index i = 0; i < 6; ++i) {
        p.id[i] = i + 1;
        p.radius[i] = 0.001;
        p.position.col(i) = Eigen::Vector3d(0.002 * static_cast<double>(i % 3),
                                            0.002 * static_cast<double>(i / 3), 0.001);
    }
    p.fixed[0] = 1;
    return p;
}

/// Three pairs between the six grains: (1,2), (2,3), (4,5), the middle one with a bridge.
ContactArrays threePairs() {
    ContactArrays c;
    c.resize(3);
    c.ids = {{1, 2}, {2, 3}, {4, 5}};
    c.normalForce << 0.01, -0.002, 0.03;
    c.bridge = {0, 1, 0};
    return c;
}

fs::path goodParticles(fs::path const& folder, ParticleArrays const& p, WriteFormat format) {
    fs::path const file = folder / "particles.vtp";
    writeParticles(file, p, FrameInfo{0.5, 10}, format);
    return file;
}

fs::path goodContacts(fs::path const& folder, ContactArrays const& c) {
    fs::path const file = folder / "contacts.vtp";
    writeContacts(file, c, sixGrains(), Box{}, FrameInfo{0.5, 10}, WriteFormat::ascii);
    return file;
}

/// A good file read with VTK, changed by edit, written again with VTK's ascii writer: what a
/// user's script that edits a file might leave behind.
fs::path editedWithVtk(fs::path const& good, std::function<void(vtkPolyData*)> const& edit) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(good.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    edit(poly);
    fs::path const file = good.parent_path() / ("edited-" + good.filename().string());
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(poly);
    writer->SetDataModeToAscii();
    writer->SetFileName(file.c_str());
    writer->Write();
    return file;
}

/// The first fraction of a file's bytes.
fs::path truncated(fs::path const& good, double fraction) {
    std::string const text = test::fileText(good);
    fs::path const file = good.parent_path() / ("truncated-" + good.filename().string());
    test::writeText(
        file,
        text.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(text.size()))));
    return file;
}

enum class Reader { particles, contacts };

struct BrokenFile {
    char const* name;
    Reader reader;
    std::function<fs::path(fs::path const& folder)> make;
    std::string expected;  ///< the message after "<file>: " must contain this
};

std::vector<BrokenFile> const brokenFiles = {
    {"MissingFile", Reader::particles, [](fs::path const& f) { return f / "particles.vtp"; },
     "cannot read file (no such file)"},
    {"EmptyFile", Reader::particles,
     [](fs::path const& f) {
         test::writeText(f / "particles.vtp", "");
         return f / "particles.vtp";
     },
     "cannot read file (it is empty)"},
    {"Folder", Reader::particles,
     [](fs::path const& f) {
         fs::create_directory(f / "particles.vtp");
         return f / "particles.vtp";
     },
     "cannot read file (it is a folder)"},
    {"TruncatedBinaryHalf", Reader::particles,
     [](fs::path const& f) {
         return truncated(goodParticles(f, sixGrains(), WriteFormat::binary), 0.5);
     },
     "cannot read file (not a VTK XML PolyData file or truncated)"},
    {"TruncatedBinaryTail", Reader::particles,  // the appended data cut short by a few bytes
     [](fs::path const& f) {
         fs::path const good = goodParticles(f, test::randomParticles(200, 1), WriteFormat::binary);
         std::string const text = test::fileText(good);
         test::writeText(f / "cut.vtp", text.substr(0, text.size() - 200));
         return f / "cut.vtp";
     },
     "cannot read file (not a VTK XML PolyData file or truncated)"},
    {"TruncatedAscii", Reader::particles,
     [](fs::path const& f) {
         return truncated(goodParticles(f, sixGrains(), WriteFormat::ascii), 0.6);
     },
     "cannot read file (not a VTK XML PolyData file or truncated)"},
    {"ArrayShorterThanThePoints", Reader::particles,  // 3 points, 2 radii, VTK's reason kept
     [](fs::path const& f) {
         std::string text = test::fileText(fs::path(DEM_TEST_DATA_DIR) / "handmade_particles.vtp");
         std::string const radii = "0.0005 0.0005 0.00075";
         text.replace(text.find(radii), radii.size(), "0.0005 0.0005");
         test::writeText(f / "particles.vtp", text);
         return f / "particles.vtp";
     },
     "not a VTK XML PolyData file or truncated); VTK reports: Cannot read point data array "
     "\"radius\""},
    {"GarbageBytes", Reader::particles,
     [](fs::path const& f) {
         std::mt19937_64 rng(99);
         std::string bytes(4096, '\0');
         for (char& b : bytes) b = static_cast<char>(rng() & 0xff);
         test::writeText(f / "particles.vtp", bytes);
         return f / "particles.vtp";
     },
     "cannot read file (not a VTK XML PolyData file or truncated)"},
    {"XmlButNotVtk", Reader::particles,
     [](fs::path const& f) {
         test::writeText(f / "particles.vtp", "<?xml version=\"1.0\"?>\n<html><body/></html>\n");
         return f / "particles.vtp";
     },
     "cannot read file (not a VTK XML PolyData file or truncated)"},
    {"UnstructuredGrid", Reader::particles,
     [](fs::path const& f) {
         vtkNew<vtkUnstructuredGrid> grid;
         vtkNew<vtkPoints> points;
         points->InsertNextPoint(0, 0, 0);
         grid->SetPoints(points);
         vtkNew<vtkXMLUnstructuredGridWriter> writer;
         writer->SetInputData(grid);
         writer->SetFileName((f / "particles.vtu").c_str());
         writer->Write();
         return f / "particles.vtu";
     },
     "cannot read file (it is VTK XML UnstructuredGrid, expected PolyData)"},
    {"MissingRadius", Reader::particles,
     [](fs::path const& f) {
         return editedWithVtk(
             goodParticles(f, sixGrains(), WriteFormat::ascii),
             [](vtkPolyData* poly) { poly->GetPointData()->RemoveArray("radius"); });
     },
     "missing point array 'radius' (expected Float64, 1 component)"},
    {"TwoComponentVelocity", Reader::particles,
     [](fs::path const& f) {
         return editedWithVtk(goodParticles(f, sixGrains(), WriteFormat::ascii),
                              [](vtkPolyData* poly) {
                                  vtkNew<vtkDoubleArray> velocity;
                                  velocity->SetName("velocity");
                                  velocity->SetNumberOfComponents(2);
                                  velocity->SetNumberOfTuples(poly->GetNumberOfPoints());
                                  velocity->Fill(0.0);
                                  poly->GetPointData()->RemoveArray("velocity");
                                  poly->GetPointData()->AddArray(velocity);
                              });
     },
     "point array 'velocity' has 2 components, expected 3"},
    {"DuplicateId", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.id[1] = 17;
         p.id[4] = 17;
         return goodParticles(f, p, WriteFormat::binary);
     },
     "duplicate grain id 17"},
    {"NonIntegerId", Reader::particles,
     [](fs::path const& f) {
         return editedWithVtk(goodParticles(f, sixGrains(), WriteFormat::ascii),
                              [](vtkPolyData* poly) {
                                  vtkNew<vtkDoubleArray> id;
                                  id->SetName("id");
                                  for (double v : {1.0, 1.5, 3.0, 4.0, 5.0, 6.0})
                                      id->InsertNextValue(v);
                                  poly->GetPointData()->RemoveArray("id");
                                  poly->GetPointData()->AddArray(id);
                              });
     },
     "id of point 1 is 1.5 (must be an integer)"},
    {"ZeroRadius", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.radius[2] = 0.0;  // grain id 3
         return goodParticles(f, p, WriteFormat::ascii);
     },
     "radius of grain 3 is 0 (must be > 0"},
    {"NegativeRadius", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.radius[2] = -0.001;
         return goodParticles(f, p, WriteFormat::binary);
     },
     "radius of grain 3 is -0.001 (must be > 0"},
    {"NanRadius", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.radius[2] = nan;
         return goodParticles(f, p, WriteFormat::binary);
     },
     "radius of grain 3 is nan (must be > 0 and finite)"},
    {"NanPositionBinary", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.position(1, 4) = nan;  // grain id 5
         return goodParticles(f, p, WriteFormat::binary);
     },
     "position of grain 5 is not finite"},
    {"NanPositionAscii", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.position(1, 4) = nan;
         return goodParticles(f, p, WriteFormat::ascii);
     },
     "position of grain 5 is not finite"},
    {"InfiniteVelocityBinary", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.velocity(0, 3) = inf;  // grain id 4
         return goodParticles(f, p, WriteFormat::binary);
     },
     "velocity of grain 4 is not finite"},
    // VTK 9.1 writes an infinity as "Infinity" in ascii and then cannot read it back.
    {"InfiniteVelocityAscii", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.velocity(0, 3) = inf;
         return goodParticles(f, p, WriteFormat::ascii);
     },
     "cannot read file (not a VTK XML PolyData file or truncated)"},
    {"FixedNotAFlag", Reader::particles,
     [](fs::path const& f) {
         ParticleArrays p = sixGrains();
         p.fixed[1] = 2;  // grain id 2
         return goodParticles(f, p, WriteFormat::ascii);
     },
     "fixed of grain 2 is 2 (must be 0 or 1)"},
    {"TimeWithTwoValues", Reader::particles,
     [](fs::path const& f) {
         return editedWithVtk(goodParticles(f, sixGrains(), WriteFormat::ascii),
                              [](vtkPolyData* poly) {
                                  vtkNew<vtkDoubleArray> time;
                                  time->SetName("time");
                                  time->InsertNextValue(0.1);
                                  time->InsertNextValue(0.2);
                                  poly->GetFieldData()->RemoveArray("time");
                                  poly->GetFieldData()->AddArray(time);
                              });
     },
     "field data 'time' must hold one number"},
    {"ContactsReadAsParticles", Reader::particles,
     [](fs::path const& f) { return goodContacts(f, threePairs()); },
     "missing point array 'id' (expected Int64, 1 component)"},
    {"ParticlesReadAsContacts", Reader::contacts,
     [](fs::path const& f) { return goodParticles(f, sixGrains(), WriteFormat::binary); },
     "missing cell array 'ids' (expected Int64, 2 components)"},
    {"MissingBridge", Reader::contacts,
     [](fs::path const& f) {
         return editedWithVtk(goodContacts(f, threePairs()), [](vtkPolyData* poly) {
             poly->GetCellData()->RemoveArray("bridge");
         });
     },
     "missing cell array 'bridge' (expected UInt8, 1 component)"},
    {"OneComponentIds", Reader::contacts,
     [](fs::path const& f) {
         return editedWithVtk(goodContacts(f, threePairs()), [](vtkPolyData* poly) {
             vtkNew<vtkTypeInt64Array> ids;
             ids->SetName("ids");
             for (long long v : {1, 2, 4}) ids->InsertNextValue(v);
             poly->GetCellData()->RemoveArray("ids");
             poly->GetCellData()->AddArray(ids);
         });
     },
     "cell array 'ids' has 1 component, expected 2"},
    {"SelfContact", Reader::contacts,
     [](fs::path const& f) {
         ContactArrays c = threePairs();
         c.ids[1] = {3, 3};
         return goodContacts(f, c);
     },
     "contact 1 joins grain 3 to itself"},
    {"PairListedTwice", Reader::contacts,
     [](fs::path const& f) {
         ContactArrays c = threePairs();
         c.ids[2] = {2, 1};
         return goodContacts(f, c);
     },
     "contact between grains 2 and 1 is listed twice"},
    {"BridgeNotAFlag", Reader::contacts,
     [](fs::path const& f) {
         ContactArrays c = threePairs();
         c.bridge[0] = 3;
         return goodContacts(f, c);
     },
     "bridge of contact between grains 1 and 2 is 3 (must be 0 or 1)"},
    {"NanNormalForce", Reader::contacts,
     [](fs::path const& f) {
         ContactArrays c = threePairs();
         c.normalForce[2] = nan;
         return goodContacts(f, c);
     },
     "normalForce of contact between grains 4 and 5 is not finite"},
    {"TruncatedContacts", Reader::contacts,
     [](fs::path const& f) { return truncated(goodContacts(f, threePairs()), 0.7); },
     "cannot read file (not a VTK XML PolyData file or truncated)"},
};

void PrintTo(BrokenFile const& broken, std::ostream* out) {
    *out << broken.name;
}

class BrokenFileTest : public ::testing::TestWithParam<BrokenFile> {};

TEST_P(BrokenFileTest, GivesOneMessageNamingTheFileAndTheProblem) {
    ScratchFolder folder;
    BrokenFile const& broken = GetParam();
    fs::path const file = broken.make(folder.path());

    std::string message;
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    try {
        if (broken.reader == Reader::particles) {
            readParticles(file);
        } else {
            readContactsFrame(file);
        }
        ADD_FAILURE() << "no error for " << broken.name;
    } catch (caseio::InputError const& error) {
        message = error.what();
    }
    std::string const printed =
        ::testing::internal::GetCapturedStdout() + ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(broken.expected), std::string::npos)
        << "message: " << message << "\nexpected to contain: " << broken.expected;
    EXPECT_EQ(printed, "") << "VTK printed its own diagnostics";
}

INSTANTIATE_TEST_SUITE_P(Each, BrokenFileTest, ::testing::ValuesIn(brokenFiles),
                         [](auto const& instance) { return std::string(instance.param.name); });

}  // namespace
}  // namespace dem::vtkio
