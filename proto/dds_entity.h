#pragma once

#include <cstdint>

namespace foid::transport {

// The Cyclone DDS entity handle (dds_entity_t), spelled without the vendor header.
using EntityHandle = std::int32_t;

// Move-only owner of one DDS entity: dds_delete in the destructor. Deleting an entity deletes
// its children too, so an owner whose parent went first finds its handle already gone; that
// is not an error.
class DdsEntity {
 public:
  DdsEntity() = default;
  // Takes ownership of `handle`, which must be a valid entity (see CheckDds).
  explicit DdsEntity(EntityHandle handle);
  ~DdsEntity();

  DdsEntity(DdsEntity&& other) noexcept;
  DdsEntity& operator=(DdsEntity&& other) noexcept;
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;

  EntityHandle get() const { return handle_; }

 private:
  void Reset() noexcept;

  EntityHandle handle_ = 0;  // 0 is never a valid entity
};

}  // namespace foid::transport
