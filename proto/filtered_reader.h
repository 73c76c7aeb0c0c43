#pragma once

#include <dds/dds.h>

#include "proto/dds_entity.h"
#include "proto/wait_set.h"

// Internal to foid_transport: a reader that admits only the samples a filter accepts.
namespace foid::transport {

// The reader has a topic entity of its own, because a Cyclone topic filter belongs to the
// topic entity and must be set before the reader exists. WaitForSamples wakes when the reader
// holds any sample (data or a dispose/unregister notice).
class FilteredReader {
 public:
  // filter(sample, filter_arg) runs inside Cyclone, on its threads, for every arriving sample
  // with data; filter_arg must outlive the reader.
  FilteredReader(EntityHandle participant, const dds_topic_descriptor_t& descriptor,
                 const char* topic_name, const dds_qos_t* qos, dds_topic_filter_arg_fn filter,
                 void* filter_arg);

  EntityHandle reader() const { return reader_.get(); }
  // Blocks until the reader holds a sample or `deadline` passes.
  void WaitForSamples(Clock::time_point deadline) { waitset_.WaitUntil(deadline); }

 private:
  // Destroyed in reverse: the condition before its reader, the reader before its topic.
  DdsEntity topic_;
  DdsEntity reader_;
  WaitSet waitset_;
  DdsEntity condition_;
};

}  // namespace foid::transport
