#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace foid::client {

/// Turns `foid query --where` conditions into the body of the daemon's `query` method.
///
/// Each condition is `KEY OP VALUE` with OP one of = >= <= > <, several per --where
/// separated by commas:
///   alpha=0.9            alpha>=0.8,alpha<1.0      kind=experiment     status=done
///   objective=A          power_bound>10            created>=2026-12-01 created<=2026-12-14T12:00
/// > and < are strict (alpha>0.9 leaves out α = 0.9); numbers must be finite; created takes only
/// >= and <=.
/// Throws InvalidArgument naming "--where" and the condition for anything else.
nlohmann::json QueryBodyFromConditions(const std::vector<std::string>& conditions);

}  // namespace foid::client
