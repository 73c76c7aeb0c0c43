#include "proto/participant.h"

#include <dds/dds.h>

#include "proto/dds_error.h"

namespace foid::transport {

Participant::Participant() : Participant(DDS_DOMAIN_DEFAULT) {}

Participant::Participant(std::uint32_t domain_id)
    : participant_(CheckDds(dds_create_participant(domain_id, nullptr, nullptr),
                            "dds_create_participant(domain " + std::to_string(domain_id) + ")")) {}

}  // namespace foid::transport
