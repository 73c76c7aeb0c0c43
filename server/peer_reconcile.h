#pragma once

#include <chrono>
#include <string>

#include "proto/daemon_presence.h"
#include "proto/request_client.h"
#include "server/store/stored_jobs.h"

namespace foid::server {

/// Who this daemon is among its peers.
struct PeerSelf {
  std::string id;
  double started = 0;  ///< unix seconds, as announced
};

/// Duplicates after a resubmission elsewhere (docs/design.md "Several daemons"): a client
/// whose daemon died may resubmit the same request id to another daemon; when the first one
/// comes back, its copy must not run as well. At start, before the scheduler runs anything,
/// this daemon asks each live peer that started before it (by start time, then id: a strict
/// order, so two daemons never yield to each other) which of its unfinished request ids the
/// peer holds (`find_requests`); each it holds queued, running or done supersedes the copy here,
/// which is cancelled with an error naming the peer's job. Waits up to `discovery` for peers
/// when there is anything unfinished, not at all otherwise. A peer that does not answer within
/// the call timeout is skipped (its copy, if any, then runs too: the results are identical, as
/// every job is seeded). Returns the number of copies superseded; never throws for a peer's
/// failure. Its request client lives only for the call: a daemon holding a reply reader would
/// receive every reply to every client (a reader's filter runs where it reads).
int SupersedeCopiesHeldByPeers(store::StoredJobs jobs, const transport::DaemonDirectory& directory,
                               const transport::Participant& participant, const PeerSelf& self,
                               std::chrono::milliseconds discovery);

}  // namespace foid::server
