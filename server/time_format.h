#pragma once

#include <string>

#include "server/store/unix_time.h"

namespace foid::server {

/// Unix seconds (UTC, with fraction) as ISO 8601 with milliseconds: "2026-12-14T14:03:07.125Z".
std::string FormatUtc(double unix_seconds);

/// The inverse for what users type: "2026-12-14", "2026-12-14T14:03", "2026-12-14T14:03:07",
/// each with an optional fraction and "Z"; or plain unix seconds ("1765721000.5"). Throws
/// InvalidArgument naming `field` for anything else.
double ParseUtc(const std::string& text, const std::string& field);

/// The wall clock, unix seconds: the store's, so that the daemon and the rows it writes read
/// one clock through one function.
using store::UnixNow;

}  // namespace foid::server
