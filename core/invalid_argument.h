#pragma once

#include <stdexcept>
#include <string>

namespace foid {

/// Thrown when a caller passes a value that breaks a documented rule.
///
/// It names the offending field (a JSON-style path such as "plant.alpha") and the rule it
/// broke, so that the CLI and the daemon can report it without parsing the message.
class InvalidArgument : public std::invalid_argument {
 public:
  InvalidArgument(std::string field, std::string rule);

  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string field_;
  std::string rule_;
};

/// Throws InvalidArgument(field, rule) unless `condition` holds.
void Require(bool condition, const std::string& field, const std::string& rule);

/// Throws unless `value` is finite (neither NaN nor infinite).
void RequireFinite(double value, const std::string& field);

/// Formats a double for error messages with enough digits to be unambiguous.
std::string FormatValue(double value);

}  // namespace foid
