#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "proto/wire_messages.h"
#include "server/store/job_filter.h"
#include "server/store/job_records.h"

namespace foid::server {

/// Reading a request, apart from acting on it: pure functions of the request's text, so that
/// the hostile-input corpus and the fuzzer (tests/server_parts/request_decoder_fuzzer.cc)
/// reach all of it without a store. Each throws InvalidArgument naming the field and the rule.

/// The request's body as a document, after the envelope's checks: a request id, a body of at
/// most kMaxBodyBytes (checked before parsing), nesting and numbers as ParseJsonText bounds
/// them. An empty body reads as {}.
nlohmann::json DecodeRequestBody(const transport::RequestMessage& request);

/// The body of status, result and cancel: {"job": "<id>"}.
std::string ReadJobId(const nlohmann::json& body);

/// The body of result: {"job": "<id>"} or {"job": "<id>", "offset": B}, B ≥ 0 the byte
/// offset of the page wanted (result_pages.h).
struct ResultRequest {
  std::string job_id;
  std::optional<std::int64_t> offset;
};
ResultRequest ReadResultBody(const nlohmann::json& body);

/// What list and query ask for.
struct JobQuery {
  store::JobFilter filter;
  bool include_results = false;
};

/// The body of list: {kind?, status?, limit?, offset?, parts?}; parts (default false) keeps
/// the parts of spread experiments in the page.
JobQuery ReadListBody(const nlohmann::json& body);

/// The body of query: list's fields and alpha, alpha_min/max, objective, power_bound_min/max,
/// created_after/before (UTC text or unix seconds) and include_results.
JobQuery ReadQueryBody(const nlohmann::json& body);

/// The body of prune: {older_than_days, status?, kind?, dry_run?, limit?}. older_than_days
/// (0 to 36500, required) selects jobs finished at least that many days ago; status only done,
/// failed or cancelled (a queued or running job is never pruned); dry_run defaults to true;
/// limit (1 to 1000, default 1000) bounds the jobs one call removes and its reply lists.
struct PruneRequest {
  double older_than_days = 0;
  store::PruneFilter filter;  // finished_before left 0: the handler sets it from its clock
  bool dry_run = true;
};
PruneRequest ReadPruneBody(const nlohmann::json& body);

/// The body of backup: {"file": "<absolute path on the daemon's machine>"}.
std::string ReadBackupBody(const nlohmann::json& body);

}  // namespace foid::server
