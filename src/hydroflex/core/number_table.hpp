/// @file
/// Reading numeric tables in CSV form (the reference tables of ../shared/validation/, user
/// motion records): lines starting with '#' and blank lines are comments, the first other line is
/// the header (column names), every further line a row of numbers. An empty cell is NaN, "inf" and
/// "-inf" are infinities. Bad input throws core::InputError naming the file, the line and the cell.
/// Columns named in `text_columns` hold labels (e.g. a segment name) instead of numbers: their
/// cells go to NumberTable::text and read as NaN in the rows.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hydroflex::core {

struct NumberTable {
  std::vector<std::string> columns;       ///< header names
  std::vector<std::vector<double>> rows;  ///< one vector per data line (as many cells as the line has)
  /// Index of a named column; throws InputError listing the columns when absent.
  [[nodiscard]] std::size_t column(const std::string& name) const;
  std::string source;             ///< file name, for messages
  std::vector<int> line_numbers;  ///< 1-based line of each row in the file, for messages
  /// Per row, the cells of the text columns in the order they were asked for ("" when missing).
  std::vector<std::vector<std::string>> text;
};

[[nodiscard]] NumberTable read_number_table(const std::filesystem::path& path,
                                            const std::vector<std::string>& text_columns = {});

/// The comma-separated cells of one CSV line, blanks around each cell removed (a trailing comma
/// gives a last empty cell).
[[nodiscard]] std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace hydroflex::core
