#pragma once

// The tests that need a program foid calls out to (gnuplot, Chromium) or a reader foid does
// not share (Debian's python3 with scipy). Where one is missing, such a test skips and says
// which package brings it, so that a developer's machine without it still runs the rest; under
// CI (CI=true, as the CI runner sets it for .ci/run, whose .ci/install_dependencies.sh installs
// every such package) it fails instead, so that CI cannot pass without having run it.

#include <string>

namespace foid::test_support {

/// Whether `program` is on PATH.
bool HaveProgram(const std::string& program);

/// Whether the environment says this is a CI run (CI=true).
bool RunningInCi();

/// For a test that cannot run because `tool` is missing: records a skip with `reason` (which
/// should name the Debian package), or under CI a fatal failure with it. The caller returns at
/// once (`return SkipOrFailWithoutTool(…);`); in SetUp either one keeps the test body from running.
void SkipOrFailWithoutTool(const std::string& tool, const std::string& reason);

}  // namespace foid::test_support
