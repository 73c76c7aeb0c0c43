#pragma once

#include <string>

namespace foid::transport {

// A random (version 4) UUID in its 36-character text form, lower-case hex,
// e.g. "3f2b8c1e-9d4a-4f6b-8a2e-5c7d9e0f1a2b". Drawn from std::random_device; thread-safe.
std::string RandomUuid();

}  // namespace foid::transport
