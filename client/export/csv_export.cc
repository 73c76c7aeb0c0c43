#include "client/export/csv_export.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string BoundCell(const std::optional<double>& bound) { return bound ? Number(*bound) : ""; }

class CsvTable {
 public:
  CsvTable(const std::filesystem::path& path, const std::string& header) : path_(path.string()), out_(path) {
    Require(out_.good(), "--out", "cannot write " + path_);
    out_ << header << "\n";
  }
  std::ofstream& out() { return out_; }
  std::string Close() {
    out_.close();
    Require(!out_.fail(), "--out", "writing " + path_ + " failed");
    return path_;
  }

 private:
  std::string path_;
  std::ofstream out_;
};

bool HasInput(const ExportData& data) {
  for (const ExportBound& bound : data.bounds)
    if (!bound.u.empty()) return true;
  return false;
}

bool HasSpectrum(const ExportData& data) {
  for (const ExportBound& bound : data.bounds)
    if (!bound.spectrum_c.empty()) return true;
  return false;
}

}  // namespace

std::vector<std::string> WriteExportCsv(const ExportData& data, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  Require(!error, "--out", "cannot create the directory " + directory + ": " + error.message());
  const std::filesystem::path folder(directory);
  std::vector<std::string> written;
  if (HasInput(data)) {
    CsvTable table(folder / "input.csv", "power_bound,t_s,u,y");
    for (const ExportBound& bound : data.bounds)
      for (std::size_t k = 0; k < bound.u.size(); ++k)
        table.out() << BoundCell(bound.power_bound) << "," << Number(k * data.sampling_period_s) << ","
                    << Number(bound.u[k]) << "," << Number(bound.y[k]) << "\n";
    written.push_back(table.Close());
  }
  if (HasSpectrum(data)) {
    CsvTable table(folder / "spectrum.csv", "power_bound,omega_rad_s,phi_u");
    const std::vector<double> grid = SpectrumGridRadS(data.sampling_period_s);
    for (const ExportBound& bound : data.bounds)
      if (!bound.spectrum_c.empty())
        for (double omega : grid)
          table.out() << BoundCell(bound.power_bound) << "," << Number(omega) << ","
                      << Number(SpectrumAtRadS(bound.spectrum_c, omega, data.sampling_period_s)) << "\n";
    written.push_back(table.Close());
  }
  if (!data.estimates.empty()) {
    std::string header = "power_bound,run";
    for (std::size_t i = 0; i < data.theta0.size(); ++i) header += ",theta_" + std::to_string(i);
    CsvTable table(folder / "estimates.csv", header);
    for (const ExportEstimate& estimate : data.estimates) {
      table.out() << BoundCell(estimate.power_bound) << "," << estimate.run;
      for (double value : estimate.theta) table.out() << "," << Number(value);
      table.out() << "\n";
    }
    written.push_back(table.Close());
  }
  return written;
}

}  // namespace foid::client
