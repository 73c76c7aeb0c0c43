#pragma once

#include <istream>
#include <string>
#include <vector>

namespace foid::client {

/// Input-output data as measured: one sample per row.
struct InputOutputData {
  std::vector<double> u;
  std::vector<double> y;
};

/// Reads a CSV file with a header naming the columns `u` and `y` (any order, other
/// columns ignored; comma separated; blank lines skipped). Throws InvalidArgument with
/// field "data.csv" and the file, line and column of the first problem.
InputOutputData ReadInputOutputCsv(const std::string& path);
/// The same for text already open; `path` names it in errors.
InputOutputData ReadInputOutputCsv(std::istream& text, const std::string& path);

/// Writes u and y with the header `t,u,y` (t in seconds).
void WriteInputOutputCsv(const std::string& path, const std::vector<double>& t,
                         const std::vector<double>& u, const std::vector<double>& y);

}  // namespace foid::client
