// ToString(SdpBackend) apart from the design's numerics (input_design.cc): the spec parser
// reads the solver by this name, and the fuzzers link the parser without the SDP solvers.

#include "core/design/input_design.h"

namespace foid {

const char* ToString(SdpBackend backend) {
  return backend == SdpBackend::kCsdp ? "csdp" : "dsdp";
}

}  // namespace foid
