#include "proto/dds_entity.h"

#include <type_traits>
#include <utility>

#include <dds/dds.h>

namespace foid::transport {

static_assert(std::is_same_v<EntityHandle, dds_entity_t>);

DdsEntity::DdsEntity(EntityHandle handle) : handle_(handle) {}

DdsEntity::~DdsEntity() { Reset(); }

DdsEntity::DdsEntity(DdsEntity&& other) noexcept
    : handle_(std::exchange(other.handle_, 0)) {}

DdsEntity& DdsEntity::operator=(DdsEntity&& other) noexcept {
  if (this != &other) {
    Reset();
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

void DdsEntity::Reset() noexcept {
  if (handle_ > 0) {
    // DDS_RETCODE_BAD_PARAMETER / ALREADY_DELETED here only mean that a parent (usually the
    // participant) was deleted first and took this entity with it.
    (void)dds_delete(handle_);
  }
  handle_ = 0;
}

}  // namespace foid::transport
