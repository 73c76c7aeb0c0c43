#pragma once

// Enums read from the spec by their documented names: one list of values per enum
// (EnumValues), the names themselves only in its ToString.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/invalid_argument.h"
#include "core/job/enum_values.h"
#include "core/job/nearest_name.h"

namespace foid {

/// The names of Enum's values, in EnumValues' order.
template <class Enum>
std::vector<std::string> EnumNames() {
  std::vector<std::string> names;
  for (const Enum value : EnumValues<Enum>::values) names.emplace_back(ToString(value));
  return names;
}

/// "a", "a or b", "a, b or c": the forms a field may take, for an error message.
inline std::string JoinedAlternatives(const std::vector<std::string>& forms) {
  std::string listed;
  for (std::size_t i = 0; i < forms.size(); ++i) {
    listed += (i == 0 ? "" : i + 1 == forms.size() ? " or " : ", ") + forms[i];
  }
  return listed;
}

/// Enum's names quoted and joined for an error message: "\"a\", \"b\" or \"c\"".
template <class Enum>
std::string QuotedEnumNames() {
  std::vector<std::string> quoted;
  for (const std::string& name : EnumNames<Enum>()) quoted.push_back("\"" + name + "\"");
  return JoinedAlternatives(quoted);
}

/// The value of Enum whose ToString is `name`, or nullopt.
template <class Enum>
std::optional<Enum> EnumFromName(std::string_view name) {
  for (const Enum value : EnumValues<Enum>::values) {
    if (name == ToString(value)) return value;
  }
  return std::nullopt;
}

/// The value named `name`; otherwise throws InvalidArgument on `field`:
/// `must be "a", "b" or "c" (got "x"); did you mean "a"?` (the suggestion when one is near).
/// `other_form`, if given, is the field's form that is not a name, listed last ("a list of θ
/// indices").
template <class Enum>
Enum RequireEnumName(std::string_view name, const std::string& field,
                     const std::string& other_form = "") {
  if (const std::optional<Enum> value = EnumFromName<Enum>(name)) return *value;
  const std::vector<std::string> names = EnumNames<Enum>();
  std::vector<std::string> forms;
  for (const std::string& candidate : names) forms.push_back("\"" + candidate + "\"");
  if (!other_form.empty()) forms.push_back(other_form);
  const std::string listed = JoinedAlternatives(forms);
  throw InvalidArgument(field, "must be " + listed + " (got \"" + std::string(name) + "\")" +
                                   DidYouMean(name, names));
}

}  // namespace foid
