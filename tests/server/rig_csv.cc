#include "tests/server/rig_csv.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace foid::testing {

std::vector<double> ReadSignalCsv(const std::string& path) {
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  if (line != "t_s,u")
    throw std::runtime_error(path + " is not a signal file (header \"" + line + "\")");
  std::vector<double> u;
  while (std::getline(file, line)) u.push_back(std::stod(line.substr(line.find(',') + 1)));
  return u;
}

void WriteRigDataCsv(const std::string& path, const std::vector<double>& u,
                     const std::vector<double>& y, double sampling_time, int significant_digits) {
  std::ofstream file(path);
  file << "t,u,y\n";
  char row[96];
  for (std::size_t k = 0; k < u.size(); ++k) {
    std::snprintf(row, sizeof row, "%.12g,%.*g,%.*g\n", sampling_time * static_cast<double>(k),
                  significant_digits, u[k], significant_digits, y[k]);
    file << row;
  }
}

}  // namespace foid::testing
