#pragma once

#include <filesystem>
#include <string>

#include "proto/participant.h"
#include "proto/qos.h"

// Internal to foid_transport: the participant QoS that turns on Cyclone DDS's own security
// plugins (authentication, access control, cryptography) for one identity folder.
namespace foid::transport {

// The folder that holds Cyclone's libdds_security_{auth,ac,crypto}.so, found from where
// libddsc itself was loaded (Debian: its multiarch directory's libddsc0debian/; an upstream
// build: beside libddsc). Throws SecurityConfigError if neither holds the plugins.
std::filesystem::path SecurityPluginDirectory();

// A participant QoS carrying the dds.sec.* properties for `identity_folder` (the file names of
// proto/security_files.h). Throws SecurityConfigError (participant.h) naming the folder and
// the missing file if the folder is incomplete; the client reports it as field --security,
// exit 2, foidd as "cannot start", exit 3.
Qos SecureParticipantQos(const std::filesystem::path& identity_folder);

}  // namespace foid::transport
