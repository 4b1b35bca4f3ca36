/// particles.pvd and contacts.pvd: well-formed ParaView collections with exact times.

#include "dem/vtkio/Collection.hpp"

#include "VtkioTestSupport.hpp"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <charconv>
#include <cstdlib>

namespace dem::vtkio {
namespace {

using test::ScratchFolder;
using Entries = std::vector<std::pair<double, std::string>>;

/// The (timestep, file) pairs of a .pvd as an XML parser sees them; fails the test if the file
/// is not well-formed XML or not a VTK Collection.
Entries parseCollection(std::filesystem::path const& pvd) {
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(pvd.c_str());
    EXPECT_EQ(parser->Parse(), 1) << pvd << " is not well-formed XML";
    vtkXMLDataElement* root = parser->GetRootElement();
    Entries entries;
    if (!root) {
        ADD_FAILURE() << pvd << " has no root element";
        return entries;
    }
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!collection) {
        ADD_FAILURE() << pvd << " has no <Collection>";
        return entries;
    }
    for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
        vtkXMLDataElement* dataSet = collection->GetNestedElement(k);
        EXPECT_STREQ(dataSet->GetName(), "DataSet");
        // Parsed as text with from_chars (exact), not through VTK's own number reading.
        std::string const timestep = dataSet->GetAttribute("timestep");
        double time = 0;
        auto const result =
            std::from_chars(timestep.data(), timestep.data() + timestep.size(), time);
        EXPECT_EQ(result.ptr, timestep.data() + timestep.size()) << timestep;
        entries.emplace_back(time, dataSet->GetAttribute("file"));
    }
    return entries;
}

TEST(Collection, ListsEveryEntryWithItsExactTime) {
    ScratchFolder folder;
    // Time folder names as OpenFOAM writes them (docs/user/case-format.md) and times that are not short
    // decimals (3 x 0.1 accumulated is 0.30000000000000004), a name that needs XML escaping.
    Entries const entries = {{0.0, "0/particles.vtp"},
                             {1e-05, "1e-05/particles.vtp"},
                             {0.1 + 0.1 + 0.1, "0.3/particles.vtp"},
                             {1.0 / 3.0, "0.333333/particles.vtp"},
                             {2.5, "a&b \"odd\" <name>/particles.vtp"}};
    writeCollection(folder / "particles.pvd", entries);
    Entries const back = parseCollection(folder / "particles.pvd");
    ASSERT_EQ(back.size(), entries.size());
    for (std::size_t k = 0; k < entries.size(); ++k) {
        EXPECT_TRUE(test::sameBits(back[k].first, entries[k].first)) << k;
        EXPECT_EQ(back[k].second, entries[k].second);
    }
}

TEST(Collection, AnEmptyListIsStillAValidCollection) {
    ScratchFolder folder;
    writeCollection(folder / "particles.pvd", {});
    EXPECT_TRUE(parseCollection(folder / "particles.pvd").empty());
}

/// A case with time folders 0, 0.01, 0.02 and 1e-05 (given out of order): particles.vtp in
/// each, contacts.vtp in two of them, and a listed folder without any file.
TEST(Collection, UpdateListsTheTimeFoldersThatHoldEachFile) {
    ScratchFolder root;
    for (std::string const name : {"0", "1e-05", "0.01", "0.02", "0.03"})
        std::filesystem::create_directory(root / name);
    for (std::string const name : {"0", "1e-05", "0.01", "0.02"})
        test::writeText(root / name / "particles.vtp", "stand-in");
    for (std::string const name : {"0.01", "0.02"})
        test::writeText(root / name / "contacts.vtp", "stand-in");

    updateCollections(
        root.path(),
        {{0.0, "0"}, {0.01, "0.01"}, {1e-05, "1e-05"}, {0.02, "0.02"}, {0.03, "0.03"}});

    Entries const particles = parseCollection(root / "particles.pvd");
    Entries const expectedParticles = {{0.0, "0/particles.vtp"},
                                       {1e-05, "1e-05/particles.vtp"},
                                       {0.01, "0.01/particles.vtp"},
                                       {0.02, "0.02/particles.vtp"}};
    EXPECT_EQ(particles, expectedParticles);
    Entries const contacts = parseCollection(root / "contacts.pvd");
    Entries const expectedContacts = {{0.01, "0.01/contacts.vtp"}, {0.02, "0.02/contacts.vtp"}};
    EXPECT_EQ(contacts, expectedContacts);
}

TEST(Collection, UpdateRemovesACollectionThatWouldListNothing) {
    ScratchFolder root;
    std::filesystem::create_directory(root / "0");
    test::writeText(root / "0" / "particles.vtp", "stand-in");
    test::writeText(root / "contacts.pvd", "stale");  // e.g. from a run with writeContacts yes
    updateCollections(root.path(), {{0.0, "0"}});
    EXPECT_EQ(parseCollection(root / "particles.pvd").size(), 1u);
    EXPECT_FALSE(std::filesystem::exists(root / "contacts.pvd"));
}

TEST(Collection, ReplacesAnOlderCollection) {
    ScratchFolder folder;
    writeCollection(folder / "particles.pvd", {{0.0, "0/particles.vtp"}});
    writeCollection(folder / "particles.pvd",
                    {{0.0, "0/particles.vtp"}, {0.5, "0.5/particles.vtp"}});
    EXPECT_EQ(parseCollection(folder / "particles.pvd").size(), 2u);
    // Only the .pvd is left: no temporary beside it.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()),
                            std::filesystem::directory_iterator()),
              1);
}

}  // namespace
}  // namespace dem::vtkio
