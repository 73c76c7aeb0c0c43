#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace foid::client {

/// Reads a job spec file. Data given as {"csv": "path"} is read here (relative paths are
/// relative to the spec file) and replaced by inline "u"/"y" arrays, so the job layer and
/// the daemon never open user paths. Throws InvalidArgument for unreadable files, invalid
/// JSON and malformed CSV, naming the file and line. A non-empty `data_csv` (from the
/// command line, relative to the working directory) replaces the spec's "data".
nlohmann::json LoadSpecFile(const std::string& path, const std::string& data_csv = "");

}  // namespace foid::client
