#pragma once

// The CSV files of a campaign on a rig (docs/service.md "Campaigns on a rig"), for the tests and
// benches that play the rig: the signal `foid campaign` writes and the data it reads back.

#include <string>
#include <vector>

namespace foid::testing {

/// The u column of a signal file `foid campaign start|add --out` wrote (header `t_s,u`);
/// throws std::runtime_error for another header.
std::vector<double> ReadSignalCsv(const std::string& path);

/// Writes what a rig measured in one round as `foid campaign add` reads it: `t,u,y`, t from 0 in
/// steps of `sampling_time`, u and y to `significant_digits` (17: every double exactly).
void WriteRigDataCsv(const std::string& path, const std::vector<double>& u,
                     const std::vector<double>& y, double sampling_time,
                     int significant_digits = 17);

}  // namespace foid::testing
