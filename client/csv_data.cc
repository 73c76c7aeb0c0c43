#include "client/csv_data.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

std::vector<std::string> SplitRow(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return cells;
}

double ParseCell(const std::string& cell, const std::string& where) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  Require(error == std::errc() && end == cell.data() + cell.size() && std::isfinite(value),
          "data.csv", where + ": \"" + cell + "\" is not a finite number");
  return value;
}

}  // namespace

InputOutputData ReadInputOutputCsv(const std::string& path) {
  std::ifstream file(path);
  Require(file.good(), "data.csv", "cannot open \"" + path + "\"");
  return ReadInputOutputCsv(file, path);
}

InputOutputData ReadInputOutputCsv(std::istream& file, const std::string& path) {
  std::string line;
  int line_number = 0;
  int u_column = -1;
  int y_column = -1;
  InputOutputData data;
  while (std::getline(file, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = SplitRow(line);
    if (u_column < 0) {
      for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
        if (cells[i] == "u") u_column = i;
        if (cells[i] == "y") y_column = i;
      }
      Require(u_column >= 0 && y_column >= 0, "data.csv",
              path + ":" + std::to_string(line_number) +
                  ": the header must name the columns u and y");
      continue;
    }
    const std::string where = path + ":" + std::to_string(line_number);
    Require(static_cast<int>(cells.size()) > std::max(u_column, y_column), "data.csv",
            where + ": the row has " + std::to_string(cells.size()) + " columns");
    data.u.push_back(ParseCell(cells[u_column], where));
    data.y.push_back(ParseCell(cells[y_column], where));
    Require(data.u.size() <= 10'000'000, "data.csv", path + ": more than 10^7 samples");
  }
  Require(u_column >= 0, "data.csv", "\"" + path + "\" is empty");
  Require(!data.u.empty(), "data.csv", "\"" + path + "\" has a header but no samples");
  return data;
}

void WriteInputOutputCsv(const std::string& path, const std::vector<double>& t,
                         const std::vector<double>& u, const std::vector<double>& y) {
  std::ofstream file(path);
  Require(file.good(), "--data-out", "cannot write \"" + path + "\"");
  file.precision(17);
  file << "t,u,y\n";
  for (std::size_t i = 0; i < u.size(); ++i) file << t[i] << ',' << u[i] << ',' << y[i] << '\n';
  Require(file.good(), "--data-out", "writing \"" + path + "\" failed");
}

}  // namespace foid::client
