/// @file
/// CSV number tables.
#include "hydroflex/core/number_table.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/input_file.hpp"

namespace hydroflex::core {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? std::string() : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::size_t NumberTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  std::string known;
  for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
  throw InputError(source, 0, name, "expected a column named '" + name + "', found: " + known);
}

NumberTable read_number_table(const std::filesystem::path& path,
                              const std::vector<std::string>& text_columns) {
  NumberTable table;
  table.source = path.string();
  // Regular files only, size-limited, gunzipped when compressed (core/input_file.hpp).
  std::istringstream file(read_input_file(path, "table file"));
  std::string line;
  int line_number = 0;
  bool header = true;
  std::vector<InputProblem> problems;
  std::vector<std::size_t> text_index;  // header position of each text column (npos when absent)
  while (std::getline(file, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
      continue;
    if (header) {
      table.columns = split_csv_line(line);
      header = false;
      for (const auto& name : text_columns) {
        std::size_t index = std::string::npos;
        for (std::size_t i = 0; i < table.columns.size(); ++i)
          if (table.columns[i] == name) index = i;
        text_index.push_back(index);
      }
      continue;
    }
    std::vector<double> row;
    std::vector<std::string> text(text_columns.size());
    for (const auto& cell : split_csv_line(line)) {
      bool is_text = false;
      for (std::size_t t = 0; t < text_index.size(); ++t) {
        if (text_index[t] == row.size()) {
          text[t] = cell;
          is_text = true;
        }
      }
      if (is_text || cell.empty()) {
        row.push_back(std::nan(""));
      } else if (cell == "inf" || cell == "+inf") {
        row.push_back(std::numeric_limits<double>::infinity());
      } else if (cell == "-inf") {
        row.push_back(-std::numeric_limits<double>::infinity());
      } else {
        std::size_t used = 0;
        double value = 0.0;
        try {
          value = std::stod(cell, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != cell.size()) {
          problems.push_back(
              {table.source, line_number, 0, "",
               "expected a number in column " + std::to_string(row.size() + 1) + ", found '" + cell + "'"});
          value = std::nan("");
        }
        row.push_back(value);
      }
    }
    table.rows.push_back(std::move(row));
    table.text.push_back(std::move(text));
    table.line_numbers.push_back(line_number);
  }
  if (header) problems.push_back({table.source, line_number, 0, "", "expected a header line, found none"});
  if (!problems.empty()) throw InputError(std::move(problems));
  return table;
}

}  // namespace hydroflex::core
