#include "core/job/json_archive.h"

#include "core/job/nearest_name.h"

namespace foid::json_archive_detail {

bool ReadBoolean(const nlohmann::json& value, const std::string& path) {
  if (!value.is_boolean()) throw InvalidArgument(path, "must be true or false (got " + std::string(value.type_name()) + ")");
  return value.get<bool>();
}

std::string ReadText(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) throw InvalidArgument(path, "must be a string (got " + std::string(value.type_name()) + ")");
  return value.get<std::string>();
}

void RequireArray(const nlohmann::json& value, const std::string& path) {
  if (!value.is_array()) throw InvalidArgument(path, "must be an array (got " + std::string(value.type_name()) + ")");
}

Eigen::MatrixXd ReadMatrix(const nlohmann::json& value, const std::string& path) {
  RequireArray(value, path);
  const Eigen::Index rows = static_cast<Eigen::Index>(value.size());
  const Eigen::Index columns = rows == 0 ? 0 : static_cast<Eigen::Index>(value[0].is_array() ? value[0].size() : 0);
  Eigen::MatrixXd matrix(rows, columns);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const std::string row_path = path + "[" + std::to_string(i) + "]";
    const nlohmann::json& row = value[static_cast<std::size_t>(i)];
    RequireArray(row, row_path);
    Require(static_cast<Eigen::Index>(row.size()) == columns, row_path,
            "must have " + std::to_string(columns) + " entries, as the first row has");
    for (Eigen::Index j = 0; j < columns; ++j)
      matrix(i, j) = ReadFiniteElement(row, static_cast<std::size_t>(j), row_path);
  }
  return matrix;
}

void ThrowUnknownName(const std::string& path, const std::string& text,
                      const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  throw InvalidArgument(path, "must be one of " + list + ", not '" + text + "'" + DidYouMean(text, names));
}

}  // namespace foid::json_archive_detail
