#pragma once

// Typed structs to and from the JSON of the result contract (docs/results.md), in the manner
// of Drake's Serialize(Archive*) (drake/common/name_value.h, yaml_write_archive.h): a struct
// lists its fields once, in
//
//   template <class Archive> void Serialize(Archive& a) {
//     a.Field("power", power);                     // required; std::optional writes null
//     a.OmittableField("robust", robust);          // left out of the JSON when empty
//     a.Inline(check);                             // the struct's fields at this level
//   }
//
// and JsonWriteArchive, JsonReadArchive and FieldNameArchive walk that one list. Reading is
// strict (JsonObjectReader): a field of the wrong type or an unknown field throws
// InvalidArgument naming its path, so a producer and a reader cannot drift apart silently.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "core/invalid_argument.h"
#include "core/job/enum_values.h"
#include "core/job/json_matrix.h"
#include "core/job/json_reader.h"

namespace foid {

/// Collects the JSON names a struct's Serialize lists (Inline fields flattened): how the
/// reader tells whether an inlined optional part is present.
class FieldNameArchive {
 public:
  template <class T> void Field(const char* name, T&) { names.emplace_back(name); }
  template <class T> void OmittableField(const char* name, std::optional<T>&) { names.emplace_back(name); }
  template <class T> void Inline(T& value) { value.Serialize(*this); }
  template <class T> void Inline(std::optional<T>& value) {
    T probe;
    probe.Serialize(*this);
    (void)value;
  }

  std::vector<std::string> names;
};

template <class T>
concept Serializable = requires(T& value, FieldNameArchive& archive) { value.Serialize(archive); };

template <Serializable T>
std::vector<std::string> FieldNamesOf() {
  T probe;
  FieldNameArchive archive;
  probe.Serialize(archive);
  return archive.names;
}

namespace json_archive_detail {

template <class T> struct IsOptional : std::false_type {};
template <class T> struct IsOptional<std::optional<T>> : std::true_type {};
template <class T> struct IsVector : std::false_type {};
template <class T> struct IsVector<std::vector<T>> : std::true_type {};

bool ReadBoolean(const nlohmann::json& value, const std::string& path);
std::string ReadText(const nlohmann::json& value, const std::string& path);
void RequireArray(const nlohmann::json& value, const std::string& path);
Eigen::MatrixXd ReadMatrix(const nlohmann::json& value, const std::string& path);
[[noreturn]] void ThrowUnknownName(const std::string& path, const std::string& text,
                                   const std::vector<std::string>& names);

}  // namespace json_archive_detail

template <class T>
nlohmann::json WriteJsonValue(const T& value);

/// Writes a struct's fields into one JSON object (keys sorted, as nlohmann::json keeps them).
class JsonWriteArchive {
 public:
  template <class T> void Field(const char* name, const T& value) { object_[name] = WriteJsonValue(value); }
  template <class T> void OmittableField(const char* name, const std::optional<T>& value) {
    if (value) object_[name] = WriteJsonValue(*value);
  }
  template <class T> void Inline(const T& value) { const_cast<T&>(value).Serialize(*this); }
  template <class T> void Inline(const std::optional<T>& value) {
    if (value) Inline(*value);
  }

  nlohmann::json Take() { return std::move(object_); }

 private:
  nlohmann::json object_ = nlohmann::json::object();
};

template <class T>
nlohmann::json WriteJsonValue(const T& value) {
  using namespace json_archive_detail;
  if constexpr (std::is_same_v<T, bool> || std::is_arithmetic_v<T> || std::is_same_v<T, std::string> ||
                std::is_same_v<T, nlohmann::json>) {
    return nlohmann::json(value);
  } else if constexpr (std::is_enum_v<T>) {
    return nlohmann::json(ToString(value));
  } else if constexpr (std::is_same_v<T, Eigen::MatrixXd>) {
    return MatrixJson(value);
  } else if constexpr (IsOptional<T>::value) {
    return value ? WriteJsonValue(*value) : nlohmann::json(nullptr);
  } else if constexpr (IsVector<T>::value) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& element : value) list.push_back(WriteJsonValue(element));
    return list;
  } else {
    JsonWriteArchive archive;
    archive.Inline(value);
    return archive.Take();
  }
}

template <class T>
void ReadJsonValue(const nlohmann::json& json, const std::string& path, T& value);

/// Reads a struct's fields from one JSON object strictly: Finish() rejects any field the
/// struct does not list.
class JsonReadArchive {
 public:
  JsonReadArchive(const nlohmann::json& object, std::string path) : reader_(object, path) {}

  template <class T> void Field(const char* name, T& value) {
    if constexpr (json_archive_detail::IsOptional<T>::value) {
      reader_.Accept(name);
      if (!reader_.Has(name)) {
        value.reset();
        return;
      }
      value.emplace();
      ReadJsonValue(reader_.Value(name), reader_.PathOf(name), *value);
    } else {
      ReadJsonValue(reader_.Value(name), reader_.PathOf(name), value);
    }
  }
  template <class T> void OmittableField(const char* name, std::optional<T>& value) { Field(name, value); }
  template <class T> void Inline(T& value) { value.Serialize(*this); }
  template <class T> void Inline(std::optional<T>& value) {
    value.reset();
    for (const std::string& name : FieldNamesOf<T>()) {
      if (reader_.Has(name)) {
        value.emplace();
        value->Serialize(*this);
        return;
      }
    }
  }

  void Finish() const { reader_.Finish(); }

 private:
  JsonObjectReader reader_;
};

template <class T>
void ReadJsonValue(const nlohmann::json& json, const std::string& path, T& value) {
  using namespace json_archive_detail;
  if constexpr (std::is_same_v<T, nlohmann::json>) {
    value = json;  // read by the caller, e.g. a result whose type follows its kind
  } else if constexpr (std::is_same_v<T, bool>) {
    value = ReadBoolean(json, path);
  } else if constexpr (std::is_integral_v<T>) {
    const std::int64_t whole = ReadWholeNumber(json, path);
    const bool fits = whole < 0 ? std::is_signed_v<T> &&
                                      whole >= static_cast<std::int64_t>(std::numeric_limits<T>::min())
                                : static_cast<std::uint64_t>(whole) <=
                                      static_cast<std::uint64_t>(std::numeric_limits<T>::max());
    Require(fits, path, "is out of range");
    value = static_cast<T>(whole);
  } else if constexpr (std::is_floating_point_v<T>) {
    value = ReadFiniteNumber(json, path);
  } else if constexpr (std::is_same_v<T, std::string>) {
    value = ReadText(json, path);
  } else if constexpr (std::is_enum_v<T>) {
    const std::string text = ReadText(json, path);
    std::vector<std::string> names;
    for (T candidate : EnumValues<T>::values) {
      if (text == ToString(candidate)) {
        value = candidate;
        return;
      }
      names.emplace_back(ToString(candidate));
    }
    ThrowUnknownName(path, text, names);
  } else if constexpr (std::is_same_v<T, Eigen::MatrixXd>) {
    value = ReadMatrix(json, path);
  } else if constexpr (IsOptional<T>::value) {
    if (json.is_null()) {
      value.reset();
    } else {
      value.emplace();
      ReadJsonValue(json, path, *value);
    }
  } else if constexpr (IsVector<T>::value) {
    RequireArray(json, path);
    value.clear();
    value.resize(json.size());
    for (std::size_t i = 0; i < json.size(); ++i) {
      if constexpr (std::is_same_v<typename T::value_type, double>) {
        value[i] = ReadFiniteElement(json, i, path);
      } else {
        ReadJsonValue(json[i], path + "[" + std::to_string(i) + "]", value[i]);
      }
    }
  } else {
    JsonReadArchive archive(json, path);
    value.Serialize(archive);
    archive.Finish();
  }
}

/// A struct with Serialize as its JSON object.
template <Serializable T>
nlohmann::json ToJson(const T& value) {
  return WriteJsonValue(value);
}

/// The struct a JSON object holds, read strictly; `path` names the object in errors.
template <Serializable T>
T FromJson(const nlohmann::json& json, const std::string& path = "") {
  T value;
  ReadJsonValue(json, path, value);
  return value;
}

}  // namespace foid
