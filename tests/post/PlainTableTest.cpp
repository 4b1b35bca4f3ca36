// Reading the plain-text tables (PlainTable.hpp) that energy.dat is written in.

#include "dem/caseio/InputError.hpp"
#include "dem/post/PlainTable.hpp"
#include "dem/post/TimeSeries.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using dem::post::readPlainTable;

fs::path write(std::string const& name, std::string const& text) {
    fs::path const file = fs::temp_directory_path() / ("dem-post-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(file) << text;
    return file;
}

TEST(PlainTable, ReadsColumnsAndRowsAndDropsAnUnfinishedLastRow) {
    auto const file = write("energy.dat",
                            "# time kineticEnergy normalizedKE contacts bridges rotationalEnergy\n"
                            "0 0 0 10 5 0\n0.1 2e-6 0.5 12 6 1e-7\n0.2 4e-6 1.0 13 6 2e-7\n0.3 8e-6");
    auto const t = readPlainTable(file, "energy.dat");
    fs::remove(file);
    ASSERT_EQ(t.columns.size(), 6u);
    ASSERT_EQ(t.rows.size(), 3u);  // the row cut by a kill is dropped
    EXPECT_EQ(t.column("normalizedKE"), 2u);
    EXPECT_DOUBLE_EQ(t.rows[2][1], 4e-6);
    EXPECT_THROW(t.column("nothing"), dem::caseio::InputError);
    // The rows within [0.1, 0.2], as -timeSeries takes them: time, normalizedKE, kineticEnergy.
    auto const rows = dem::post::kineticEnergyRows(t, 0.1, 0.2);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1], (std::vector<double>{0.2, 1.0, 4e-6}));
}

TEST(PlainTable, BadTablesAreInputErrorsWithTheirLine) {
    auto const noHeader = write("noHeader.dat", "0 1\n");
    EXPECT_THROW(readPlainTable(noHeader, "a"), dem::caseio::InputError);
    auto const badRow = write("badRow.dat", "# a b\n1 2\n3 x\n");
    try {
        readPlainTable(badRow, "b.dat");
        ADD_FAILURE() << "no error";
    } catch (dem::caseio::InputError const& e) {
        EXPECT_NE(std::string(e.what()).find("b.dat:3"), std::string::npos) << e.what();
    }
    auto const shortRow = write("shortRow.dat", "# a b\n1\n");
    EXPECT_THROW(readPlainTable(shortRow, "c"), dem::caseio::InputError);
    EXPECT_THROW(readPlainTable("/nonexistent/energy.dat", "d"), dem::caseio::InputError);
    for (auto const& f : {noHeader, badRow, shortRow}) fs::remove(f);
}

TEST(PlainTable, NonFiniteValuesAndRowsOutOfOrderAreFoundWithTheirLine) {
    fs::path const file = write("order.dat", "# time e\n0 1\n2 nan\n1 3\n");
    auto const table = readPlainTable(file, "e.dat");
    auto const messageOf = [](auto&& f) {
        try {
            f();
        } catch (dem::caseio::InputError const& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NO_THROW(table.requireFinite("time"));
    EXPECT_NE(messageOf([&] { table.requireFinite("e"); }).find("e.dat:3: e is nan"), std::string::npos);
    EXPECT_NE(messageOf([&] { table.requireNonDecreasing("time"); }).find("e.dat:4: time 1 is below the row before (2, line 3)"),
              std::string::npos)
        << messageOf([&] { table.requireNonDecreasing("time"); });
    fs::remove(file);
}

}  // namespace
