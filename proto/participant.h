#pragma once

#include <cstdint>

#include "proto/dds_entity.h"

namespace foid::transport {

// The one owner of a DDS domain participant. Everything the servers, clients and listeners
// create hangs below it, so deleting it deletes them all; destroy those objects first.
// The Cyclone DDS configuration comes from CYCLONEDDS_URI, as for any Cyclone program.
class Participant {
 public:
  // The domain id of CYCLONEDDS_URI's configuration (DDS_DOMAIN_DEFAULT).
  Participant();
  explicit Participant(std::uint32_t domain_id);

  EntityHandle handle() const { return participant_.get(); }

 private:
  DdsEntity participant_;
};

}  // namespace foid::transport
