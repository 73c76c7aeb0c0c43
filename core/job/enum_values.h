#pragma once

namespace foid {

/// Every value of an enum that is read and written as its ToString text:
/// `static constexpr std::array values`, specialized beside the enum's other names
/// (core/job/job_kind.h, core/job/result_enums.h, core/job/spec_enums.h). The spec's readers
/// (core/job/enum_names.h) and the result's archives (core/job/json_archive.h) both go
/// through it; declared here alone so that neither needs the other's header.
template <class Enum>
struct EnumValues;

}  // namespace foid
