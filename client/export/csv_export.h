#pragma once

#include <string>
#include <vector>

#include "client/export/export_data.h"

namespace foid::client {

/// `foid export --format csv --out DIR`: one file per table in DIR (created if missing), in
/// long form (one row per sample), each with a header and numbers at full precision
/// (17 significant digits), power_bound empty where the result has none:
///   input.csv      power_bound,t_s,u,y            (when the result has an input)
///   spectrum.csv   power_bound,omega_rad_s,phi_u  (designs: Φu on SpectrumGridRadS)
///   estimates.csv  power_bound,run,theta_0,…      (Monte-Carlo or identified θ̂)
/// Returns the paths written. Throws InvalidArgument on "--out" if DIR cannot be written.
std::vector<std::string> WriteExportCsv(const ExportData& data, const std::string& directory);

}  // namespace foid::client
