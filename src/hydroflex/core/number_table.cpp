/// @file
/// CSV number tables.
#include "hydroflex/core/number_table.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/input_file.hpp"

namespace hydroflex::core {

namespace {

std::vector<std::string> split(const std::string& line) {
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

}  // namespace

std::size_t NumberTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  std::string known;
  for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
  throw InputError(source, 0, name, "expected a column named '" + name + "', found: " + known);
}

NumberTable read_number_table(const std::filesystem::path& path) {
  NumberTable table;
  table.source = path.string();
  // Regular files only, size-limited, gunzipped when compressed (core/input_file.hpp).
  std::istringstream file(read_input_file(path, "table file"));
  std::string line;
  int line_number = 0;
  bool header = true;
  std::vector<InputProblem> problems;
  while (std::getline(file, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
      continue;
    if (header) {
      table.columns = split(line);
      header = false;
      continue;
    }
    std::vector<double> row;
    for (const auto& cell : split(line)) {
      if (cell.empty()) {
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
  }
  if (header) problems.push_back({table.source, line_number, 0, "", "expected a header line, found none"});
  if (!problems.empty()) throw InputError(std::move(problems));
  return table;
}

}  // namespace hydroflex::core
