#include "client/query_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

struct Condition {
  std::string key;
  std::string op;  // "=", ">=", "<=", ">", "<"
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
  condition.op = text.substr(at, 1);
  if (text[at] != '=' && value_at < text.size() && text[value_at] == '=') {
    condition.op += '=';
    ++value_at;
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
  // strtod also reads "nan" and "inf"; JSON carries neither (they would go as null, no bound).
  Require(std::isfinite(value), "--where",
          condition.key + " takes a finite number (got \"" + condition.value + "\")");
  return value;
}

// The bound a range condition puts in the query body, whose bounds are inclusive. x > v is
// x >= the next double above v, exactly, as x < v is x <= the next one below.
double InclusiveBound(const Condition& condition) {
  const double value = Number(condition);
  if (condition.op == ">") return std::nextafter(value, HUGE_VAL);
  if (condition.op == "<") return std::nextafter(value, -HUGE_VAL);
  return value;
}

bool IsLowerBound(const Condition& condition) { return condition.op[0] == '>'; }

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
        else body[IsLowerBound(condition) ? "alpha_min" : "alpha_max"] = InclusiveBound(condition);
      } else if (key == "power_bound" || key == "delta") {
        if (condition.op == "=") {
          body["power_bound_min"] = Number(condition);
          body["power_bound_max"] = Number(condition);
        } else {
          body[IsLowerBound(condition) ? "power_bound_min" : "power_bound_max"] =
              InclusiveBound(condition);
        }
      } else if (key == "created") {
        // The daemon reads the time and compares inclusively; a strict bound on a time given
        // to the second or less has no exact inclusive twin here, so it is refused, not bent.
        Require(condition.op == ">=" || condition.op == "<=", "--where",
                "created takes >= or <= (an inclusive time range; got " + condition.op + ")");
        body[IsLowerBound(condition) ? "created_after" : "created_before"] = condition.value;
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
