#pragma once

// Headless Chromium for the tests of foid's pages (the HTML report, foidd's dashboard).

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace foid::test_support {

/// Runs headless Chromium on `target` (a file:// or http:// URL) with `mode` (--screenshot=…
/// or --dump-dom, and any further flags) in a profile of its own under `scratch`, and returns
/// its standard output. A generous deadline guards against a hang; it is no speed check.
std::string RunChromium(const std::string& target, const std::string& mode,
                        const std::filesystem::path& scratch);

/// What a probe saw when Chromium opened `html` from a file in `scratch`:
/// {"errors": [...], "svg": [[width, height], ...]}, or null if the probe wrote nothing.
/// Chromium 156 (bookworm) does not copy page console messages to --enable-logging, so the
/// probe goes first into the page's <head>: it records console.error calls, uncaught errors
/// and failed loads (the capturing 'error' listener sees <img>, <link> …), and after load
/// writes them, with every <svg>'s rendered size, into <pre id="probe">, which --dump-dom
/// returns.
nlohmann::json ProbePage(const std::string& html, const std::filesystem::path& scratch);

}  // namespace foid::test_support
