#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "proto/participant.h"

namespace foid::client {

/// The Cyclone DDS configuration a client participant is created with: CYCLONEDDS_URI's value
/// (`user_uri`, null or empty when unset), then kClientConfigFragment. Cyclone reads the
/// variable as a comma-separated list of files and XML fragments, later ones overriding
/// earlier ones, so the fragment adds its setting to whatever the user configured.
std::string ClientDdsConfig(const char* user_uri);

/// What the client adds: Internal/WriterLingerDuration 0 s. Cyclone keeps a deleted reliable
/// writer whose samples are not yet acknowledged alive for up to that long (1 s by default),
/// and foidd's reader acknowledges a request only at the client writer's next heartbeat, so a
/// command whose last request had not been acknowledged spent 100-200 ms of its exit in that
/// wait (`foid wait` of a finished job: 0.25-0.27 s wall, 0.06-0.09 s without it). Nothing is
/// lost by not waiting: every request the client sends has been answered, or has failed and is
/// reported, before the client exits (a submit can be resent with its request id).
inline constexpr const char* kClientConfigFragment =
    "<CycloneDDS><Domain id=\"any\"><Internal><WriterLingerDuration>0 s</WriterLingerDuration>"
    "</Internal></Domain></CycloneDDS>";

/// The client's participant, created under ClientDdsConfig. Cyclone takes its configuration
/// from CYCLONEDDS_URI when the participant creates its domain, and from nowhere else for the
/// default domain (whose id the user's configuration decides), so the variable is set for that
/// call and restored right after: the rest of the process (error messages, child processes)
/// sees the user's value. Call it before this process starts any other thread that reads the
/// environment; `foid` does, as its first DDS call. An identity folder that cannot be used
/// (transport::SecurityConfigError) is a CommandError on "--security" with exit code 2.
transport::Participant CreateClientParticipant(std::optional<std::uint32_t> domain_id,
                                               const std::string& security_folder);

}  // namespace foid::client
