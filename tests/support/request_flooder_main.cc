// foid_request_flooder — a hostile participant on foid's DDS domain, for the flood tests and
// bench/flood_bench.cc: it writes a burst of requests as fast as DDS takes them (taking the
// replies that arrive meanwhile, see Flood), then reads its replies slowly or never, as a
// program that is not `foid` may.
//
// Its reply reader is KEEP_ALL with a small max_samples, so that once it holds that many
// unread replies it refuses more and acknowledges nothing further: the reliable writer of a
// daemon that waits for every reader then holds those replies until its flow control blocks.
//
//   foid_request_flooder --domain D --requests N [--read-per-second R] [--reply-queue M]
//                        [--stay S] [--distinct-clients] [--method M] [--security DIR]
//
// Prints one JSON object: requests written, writes that failed, replies read, burst time.
// Run as a process of its own: Cyclone 0.10 mixes up the permissions of participants of one
// process that have different DDS Security identities.

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstdint>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "foid.h"  // generated from proto/foid.idl: the raw wire types
#include "proto/participant.h"
#include "proto/wire_messages.h"
#include "tests/support/wait_until.h"

namespace {

using Clock = std::chrono::steady_clock;

struct FloodOptions {
  std::uint32_t domain = 0;
  std::string security_folder;
  int requests = 10'000;
  double reads_per_second = 0;  // 0: never reads a reply
  int reply_queue = 16;         // the reply reader's max_samples
  double stay_seconds = 10;     // how long it stays on the domain after the burst
  bool distinct_clients = false;  // a new client id per request (evades per-id quotas)
  std::string method = "health";
};

dds_entity_t Checked(dds_entity_t entity, const char* what) {
  if (entity < 0) throw std::runtime_error(std::string(what) + ": " + dds_strretcode(entity));
  return entity;
}

// Waits until the writer has matched a reader (foidd's), up to `timeout`.
bool WaitForMatch(dds_entity_t writer, std::chrono::seconds timeout) {
  return foid::test_support::WaitUntil(Clock::now() + timeout, [writer] {
    dds_publication_matched_status_t status{};
    return dds_get_publication_matched_status(writer, &status) == DDS_RETCODE_OK &&
           status.current_count > 0;
  });
}

// Takes at most one reply; true if one was read.
bool TakeOneReply(dds_entity_t reader) {
  void* sample = nullptr;
  dds_sample_info_t info;
  const dds_return_t taken = dds_take(reader, &sample, &info, 1, 1);
  if (taken <= 0) return false;
  const bool valid = info.valid_data;
  dds_return_loan(reader, &sample, taken);
  return valid;
}

// The entities it creates live as long as `participant`, which main never deletes.
nlohmann::json Flood(const foid::transport::Participant& participant, const FloodOptions& options) {
  const dds_entity_t topic_participant = participant.handle();
  const dds_entity_t requests = Checked(
      dds_create_topic(topic_participant, &foid_wire_Request_desc, foid::transport::kRequestTopic,
                       nullptr, nullptr),
      "dds_create_topic(request)");
  const dds_entity_t replies = Checked(
      dds_create_topic(topic_participant, &foid_wire_Reply_desc, foid::transport::kReplyTopic,
                       nullptr, nullptr),
      "dds_create_topic(reply)");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t writer =
      Checked(dds_create_writer(topic_participant, requests, qos, nullptr), "dds_create_writer");
  dds_qset_resource_limits(qos, options.reply_queue, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  const dds_entity_t reader =
      Checked(dds_create_reader(topic_participant, replies, qos, nullptr), "dds_create_reader");
  dds_delete_qos(qos);
  if (!WaitForMatch(writer, std::chrono::seconds(20)))
    throw std::runtime_error("no daemon's request reader matched within 20 s");

  std::string client_id = "flooder";
  std::string method = options.method;
  std::string body = "{}";
  std::string any_daemon;
  int written = 0, failed = 0, replies_read = 0;
  const Clock::time_point burst_start = Clock::now();
  // Cyclone delivers a reply on the receive thread that also handles foidd's
  // acknowledgements of these writes, and a full KEEP_ALL reader holds that thread (it retries
  // the delivery): a flooder that read nothing during its burst would block its own writes for
  // good once foidd's first `reply_queue` replies arrived (seen: the flooder in dds_write, its
  // recvUC thread in dds_sleepfor, for minutes). So a thread empties the reader while the
  // burst lasts; the flooder reads slowly, or never, only after it.
  std::atomic<bool> bursting{true};
  std::atomic<int> replies_taken_in_burst{0};
  std::thread drain([&] {
    while (bursting.load()) {
      if (TakeOneReply(reader)) ++replies_taken_in_burst;
      else std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  for (int i = 0; i < options.requests; ++i) {
    std::string request_id = "flood-" + std::to_string(i);
    if (options.distinct_clients) client_id = "flooder-" + std::to_string(i);
    foid_wire_Request sample{request_id.data(), client_id.data(), method.data(), body.data(),
                             any_daemon.data()};
    if (dds_write(writer, &sample) == DDS_RETCODE_OK)
      ++written;
    else
      ++failed;
  }
  const double burst_ms =
      std::chrono::duration<double, std::milli>(Clock::now() - burst_start).count();
  bursting = false;
  drain.join();

  const Clock::time_point leave_at =
      Clock::now() + std::chrono::milliseconds(static_cast<long long>(options.stay_seconds * 1000));
  while (Clock::now() < leave_at) {
    if (options.reads_per_second <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (TakeOneReply(reader)) ++replies_read;
    std::this_thread::sleep_for(
        std::chrono::microseconds(static_cast<long long>(1e6 / options.reads_per_second)));
  }
  return {{"written", written},
          {"failed_writes", failed},
          {"replies_taken_in_burst", replies_taken_in_burst.load()},
          {"replies_read", replies_read},
          {"burst_ms", burst_ms}};
}

}  // namespace

int main(int argc, char** argv) {
  FloodOptions options;
  CLI::App app{"foid_request_flooder: a participant that floods foidd and reads slowly"};
  app.add_option("--domain", options.domain, "DDS domain id")->required();
  app.add_option("--security", options.security_folder, "DDS Security identity folder");
  app.add_option("--requests", options.requests, "requests in the burst")->check(CLI::Range(1, 10'000'000));
  app.add_option("--read-per-second", options.reads_per_second,
                 "replies read per second after the burst (0: never)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--reply-queue", options.reply_queue, "the reply reader's max_samples")
      ->check(CLI::Range(1, 1'000'000));
  app.add_option("--stay", options.stay_seconds, "seconds on the domain after the burst")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_flag("--distinct-clients", options.distinct_clients, "a new client id per request");
  app.add_option("--method", options.method, "the request method");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto* participant =
        new foid::transport::Participant(options.domain, options.security_folder);
    std::cout << Flood(*participant, options).dump() << std::endl;
    // Leaves without deleting its participant: Cyclone 0.10's dds_delete of a participant
    // whose KEEP_ALL reader still holds refused replies was seen to wait without end; a
    // hostile program simply goes (its lease then expires at the daemon).
    std::_Exit(0);
  } catch (const std::exception& error) {
    std::cerr << "foid_request_flooder: " << error.what() << "\n";
    return 1;
  }
}
