// CSV number tables: comments, header, empty cells, infinities, and errors naming file and line.
#include "hydroflex/core/number_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hydroflex/core/error.hpp"

namespace hydroflex::core {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(NumberTable, ReadsCommentsHeaderEmptyCellsAndInfinities) {
  const auto path = write("hf_number_table_good.csv",
                          "# source note\n\nka,mu,lambda\n0.1,0.5,\ninf,0.27,0\n-1e-3, 2 ,-inf\n");
  const auto table = read_number_table(path);
  ASSERT_EQ(table.columns.size(), 3U);
  EXPECT_EQ(table.column("lambda"), 2U);
  ASSERT_EQ(table.rows.size(), 3U);
  EXPECT_DOUBLE_EQ(table.rows[0][1], 0.5);
  EXPECT_TRUE(std::isnan(table.rows[0][2]));
  EXPECT_TRUE(std::isinf(table.rows[1][0]));
  EXPECT_DOUBLE_EQ(table.rows[2][0], -1e-3);
  EXPECT_DOUBLE_EQ(table.rows[2][1], 2.0);
  EXPECT_LT(table.rows[2][2], 0.0);
  EXPECT_TRUE(std::isinf(table.rows[2][2]));
  EXPECT_THROW((void)table.column("omega"), InputError);
}

TEST(NumberTable, TextColumnsHoldLabelsAndRowsKnowTheirLines) {
  const auto path = write("hf_number_table_text.csv", "# note\nname,mass\nS1,2.5\n\nS2,3\n");
  const auto table = read_number_table(path, {"name"});
  ASSERT_EQ(table.rows.size(), 2U);
  EXPECT_EQ(table.text[0][0], "S1");
  EXPECT_EQ(table.text[1][0], "S2");
  EXPECT_TRUE(std::isnan(table.rows[1][0]));
  EXPECT_DOUBLE_EQ(table.rows[1][1], 3.0);
  EXPECT_EQ(table.line_numbers[0], 3);
  EXPECT_EQ(table.line_numbers[1], 5);
  // Without naming the column, the label is a bad number.
  EXPECT_THROW((void)read_number_table(path), InputError);
}

TEST(NumberTable, BadCellsAreReportedWithFileAndLine) {
  const auto path = write("hf_number_table_bad.csv", "a,b\n1,2\n3,x4\n5,6e\n");
  try {
    (void)read_number_table(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2U);
    EXPECT_EQ(e.problems()[0].line, 3);
    EXPECT_EQ(e.problems()[1].line, 4);
    const std::string message = e.what();
    EXPECT_NE(message.find("hf_number_table_bad.csv"), std::string::npos) << message;
    EXPECT_NE(message.find("'x4'"), std::string::npos) << message;
  }
  EXPECT_THROW((void)read_number_table(std::filesystem::temp_directory_path() / "hf_no_such_table.csv"),
               InputError);
  EXPECT_THROW((void)read_number_table(write("hf_number_table_empty.csv", "# only a comment\n")), InputError);
}

}  // namespace
}  // namespace hydroflex::core
