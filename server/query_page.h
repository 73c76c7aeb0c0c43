#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "server/store/job_filter.h"
#include "server/store/job_records.h"
#include "server/store/stored_documents.h"

namespace foid::server {

// The reply body of `list` and `query`: {"jobs": [status rows], "total", "limit", "offset"}.
//
// With results (`query` with include_results), each row also carries its job's "result", but
// the reply is one DDS sample and must stay within the bound every reply keeps (4 MiB,
// server/result_pages.h): a page of 1000 jobs, or one 10^7-sample simulation, is far larger.
// Results are therefore added in the page's order while they fit; a row whose result does not
// fit carries "result": null and "result_omitted": {"bytes": N} instead, and the client
// fetches that one through the paged `result` method (client/result_fetch.h). A page is never
// cut short: every matching row is in it, with or without its result.

/// The page of `jobs` (status only: their documents need not be loaded).
nlohmann::json JobPage(const std::vector<store::JobRecord>& jobs, int total,
                       const store::JobFilter& filter);

/// The page with results, each read from `documents` only if it fits the reply's bound.
nlohmann::json JobPageWithResults(store::StoredDocuments documents,
                                  const std::vector<store::JobRecord>& jobs, int total,
                                  const store::JobFilter& filter);

}  // namespace foid::server
