#include "proto/filtered_reader.h"

#include <string>

#include "proto/dds_error.h"
#include "proto/wire_codec.h"

namespace foid::transport {

FilteredReader::FilteredReader(EntityHandle participant, const dds_topic_descriptor_t& descriptor,
                               const char* topic_name, const dds_qos_t* qos,
                               dds_topic_filter_arg_fn filter, void* filter_arg)
    : topic_(CreateTopic(participant, descriptor, topic_name)), waitset_(participant) {
  const std::string name(topic_name);
  CheckDds(dds_set_topic_filter_and_arg(topic_.get(), filter, filter_arg),
           "dds_set_topic_filter_and_arg(" + name + ")");
  reader_ = DdsEntity(CheckDds(dds_create_reader(participant, topic_.get(), qos, nullptr),
                               "dds_create_reader(" + name + ")"));
  condition_ = DdsEntity(CheckDds(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                  "dds_create_readcondition(" + name + ")"));
  waitset_.Attach(condition_.get());
}

}  // namespace foid::transport
