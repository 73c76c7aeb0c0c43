#include "client/query_filter.h"

#include <algorithm>
#include <cstdlib>

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

struct Condition {
  std::string key;
  std::string op;  // "=", ">=", "<="
  std::string value;
};

std::string Trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

Condition ParseCondition(const std::string& text) {
  const auto at = text.find_first_of("=<>");
  Require(at != std::string::npos && at > 0, "--where",
          "each condition is KEY=VALUE, KEY>=VALUE or KEY<=VALUE (got \"" + text + "\")");
  Condition condition;
  condition.key = Trim(text.substr(0, at));
  std::size_t value_at = at + 1;
  if (text[at] == '=') {
    condition.op = "=";
  } else {
    condition.op = text[at] == '>' ? ">=" : "<=";
    if (value_at < text.size() && text[value_at] == '=') ++value_at;
  }
  condition.value = Trim(text.substr(value_at));
  Require(!condition.value.empty(), "--where", "the condition \"" + text + "\" has no value");
  return condition;
}

double Number(const Condition& condition) {
  char* end = nullptr;
  const double value = std::strtod(condition.value.c_str(), &end);
  Require(end == condition.value.c_str() + condition.value.size(), "--where",
          condition.key + " takes a number (got \"" + condition.value + "\")");
  return value;
}

void RequireEquality(const Condition& condition) {
  Require(condition.op == "=", "--where", condition.key + " takes only = (got " + condition.op + ")");
}

}  // namespace

nlohmann::json QueryBodyFromConditions(const std::vector<std::string>& conditions) {
  nlohmann::json body = nlohmann::json::object();
  for (const std::string& argument : conditions) {
    std::size_t start = 0;
    while (start <= argument.size()) {
      const std::size_t comma = std::min(argument.find(',', start), argument.size());
      const std::string text = Trim(argument.substr(start, comma - start));
      start = comma + 1;
      if (text.empty()) continue;
      const Condition condition = ParseCondition(text);
      const std::string& key = condition.key;
      if (key == "kind" || key == "status" || key == "objective") {
        RequireEquality(condition);
        body[key] = condition.value;
      } else if (key == "alpha") {
        if (condition.op == "=") body["alpha"] = Number(condition);
        else body[condition.op == ">=" ? "alpha_min" : "alpha_max"] = Number(condition);
      } else if (key == "power_bound" || key == "delta") {
        if (condition.op == "=") {
          body["power_bound_min"] = Number(condition);
          body["power_bound_max"] = Number(condition);
        } else {
          body[condition.op == ">=" ? "power_bound_min" : "power_bound_max"] = Number(condition);
        }
      } else if (key == "created") {
        Require(condition.op != "=", "--where", "created takes >= or <= (a time range)");
        body[condition.op == ">=" ? "created_after" : "created_before"] = condition.value;
      } else {
        throw InvalidArgument("--where", "unknown key \"" + key +
                                             "\" (known: kind, status, alpha, objective, "
                                             "power_bound, created)");
      }
    }
  }
  return body;
}

}  // namespace foid::client
