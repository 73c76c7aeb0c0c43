#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace foid {

/// Reads one JSON object strictly: every read names its field path, wrong types and
/// missing required fields throw InvalidArgument with that path, and Finish() rejects any
/// field that was never read (so a typo such as "sampling_tme" is an error, not a default).
class JsonObjectReader {
 public:
  /// `path` is the object's own path ("" for the document, "plant", "model_ora", …).
  JsonObjectReader(const nlohmann::json& object, std::string path);

  bool Has(const std::string& key) const;
  /// Marks a key as known without reading it (for fields handled elsewhere).
  void Accept(const std::string& key);

  double Number(const std::string& key);
  std::optional<double> OptionalNumber(const std::string& key);
  std::int64_t Integer(const std::string& key);
  std::optional<std::int64_t> OptionalInteger(const std::string& key);
  std::string String(const std::string& key);
  std::optional<std::string> OptionalString(const std::string& key);
  std::vector<double> NumberArray(const std::string& key);
  const nlohmann::json& Value(const std::string& key);  ///< required, any type
  JsonObjectReader Object(const std::string& key);

  /// Throws on the first field that no call above consumed, suggesting the nearest of the
  /// fields that were read or asked about with Has ("did you mean").
  void Finish() const;

  /// Throws on the first field that is not in `known`, with the nearest known one as a
  /// suggestion. Called before anything is read, so that a misspelled field is reported as
  /// itself, not as the field it was meant to be ("noise_varience" before "noise_variance is
  /// required"). Finish() still rejects a known field that this job leaves unread.
  void RejectUnknownFields(const std::vector<std::string>& known) const;

  std::string PathOf(const std::string& key) const;

 private:
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string> consumed_;
  mutable std::set<std::string> asked_;  ///< keys Has() was asked about: names it knows
};

/// Checks that `value` is a JSON object (field `path`), for the document root.
void RequireObject(const nlohmann::json& value, const std::string& path);

/// Reads a finite number at `path` (JSON has no NaN, but "1e999" parses to inf).
double ReadFiniteNumber(const nlohmann::json& value, const std::string& path);

/// ReadFiniteNumber of `array[index]`, the element's path ("<path>[index]") spelled out only
/// for an error: arrays hold up to 10^7 samples, and a string built per element was a
/// measurable share of reading one.
double ReadFiniteElement(const nlohmann::json& array, std::size_t index, const std::string& path);

/// Reads a whole number at `path` (an integer, or a float with no fraction below 9e15).
std::int64_t ReadWholeNumber(const nlohmann::json& value, const std::string& path);

}  // namespace foid
