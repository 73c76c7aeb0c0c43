#include "core/job/json_reader.h"

#include <algorithm>
#include <cmath>

#include "core/invalid_argument.h"
#include "core/job/nearest_name.h"

namespace foid {
namespace {

std::string TypeName(const nlohmann::json& value) { return value.type_name(); }

}  // namespace

// The checks below build their message only when they fail: a spec or result holds
// thousands of values, and a message per value (a dump, an edit distance against every known
// field) was most of the time foidd's scheduler spent on a small job's result (callgrind,
// bench/results.md "Workers").
void RequireObject(const nlohmann::json& value, const std::string& path) {
  if (!value.is_object())
    throw InvalidArgument(path.empty() ? "(document)" : path,
                          "must be a JSON object (got " + TypeName(value) + ")");
}

double ReadFiniteNumber(const nlohmann::json& value, const std::string& path) {
  if (!value.is_number())
    throw InvalidArgument(path, "must be a number (got " + TypeName(value) + ")");
  const double number = value.get<double>();
  RequireFinite(number, path);
  return number;
}

double ReadFiniteElement(const nlohmann::json& array, std::size_t index, const std::string& path) {
  const nlohmann::json& element = array[index];
  if (element.is_number()) {
    const double number = element.get<double>();
    if (std::isfinite(number)) return number;
  }
  return ReadFiniteNumber(element, path + "[" + std::to_string(index) + "]");  // throws
}

std::int64_t ReadWholeNumber(const nlohmann::json& value, const std::string& path) {
  const bool whole = value.is_number_integer() ||
                     (value.is_number_float() && std::isfinite(value.get<double>()) &&
                      std::floor(value.get<double>()) == value.get<double>() &&
                      std::abs(value.get<double>()) < 9.0e15);
  if (!whole) throw InvalidArgument(path, "must be a whole number (got " + value.dump() + ")");
  if (value.is_number_unsigned() &&
      value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    throw InvalidArgument(path, "is too large");
  return value.is_number_integer() ? value.get<std::int64_t>()
                                   : static_cast<std::int64_t>(value.get<double>());
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& object, std::string path)
    : object_(object), path_(std::move(path)) {
  RequireObject(object_, path_);
}

std::string JsonObjectReader::PathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool JsonObjectReader::Has(const std::string& key) const {
  asked_.insert(key);
  return object_.contains(key) && !object_.at(key).is_null();
}

void JsonObjectReader::Accept(const std::string& key) { consumed_.insert(key); }

const nlohmann::json& JsonObjectReader::Value(const std::string& key) {
  consumed_.insert(key);
  if (!Has(key)) throw InvalidArgument(PathOf(key), "is required");
  return object_.at(key);
}

double JsonObjectReader::Number(const std::string& key) {
  return ReadFiniteNumber(Value(key), PathOf(key));
}

std::optional<double> JsonObjectReader::OptionalNumber(const std::string& key) {
  consumed_.insert(key);
  if (!Has(key)) return std::nullopt;
  return Number(key);
}

std::int64_t JsonObjectReader::Integer(const std::string& key) {
  return ReadWholeNumber(Value(key), PathOf(key));
}

std::optional<std::int64_t> JsonObjectReader::OptionalInteger(const std::string& key) {
  consumed_.insert(key);
  if (!Has(key)) return std::nullopt;
  return Integer(key);
}

std::string JsonObjectReader::String(const std::string& key) {
  const nlohmann::json& value = Value(key);
  Require(value.is_string(), PathOf(key), "must be a string (got " + TypeName(value) + ")");
  return value.get<std::string>();
}

std::optional<std::string> JsonObjectReader::OptionalString(const std::string& key) {
  consumed_.insert(key);
  if (!Has(key)) return std::nullopt;
  return String(key);
}

std::vector<double> JsonObjectReader::NumberArray(const std::string& key) {
  const nlohmann::json& value = Value(key);
  const std::string path = PathOf(key);
  Require(value.is_array(), path, "must be an array of numbers (got " + TypeName(value) + ")");
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) numbers.push_back(ReadFiniteElement(value, i, path));
  return numbers;
}

JsonObjectReader JsonObjectReader::Object(const std::string& key) {
  return JsonObjectReader(Value(key), PathOf(key));
}

void JsonObjectReader::Finish() const {
  for (const auto& [key, value] : object_.items()) {
    if (consumed_.count(key) > 0) continue;
    std::vector<std::string> read(consumed_.begin(), consumed_.end());
    read.insert(read.end(), asked_.begin(), asked_.end());
    throw InvalidArgument(PathOf(key), "is not a known field here" + DidYouMean(key, read));
  }
}

void JsonObjectReader::RejectUnknownFields(const std::vector<std::string>& known) const {
  for (const auto& [key, value] : object_.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw InvalidArgument(PathOf(key), "is not a known field here" + DidYouMean(key, known));
  }
}

}  // namespace foid
