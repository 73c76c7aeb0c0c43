#include "client/service_commands.h"

#include "client/counted_noun.h"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "client/error_printer.h"
#include "client/exit_codes.h"
#include "client/final_state.h"
#include "client/progress_bar.h"
#include "client/query_filter.h"
#include "client/result_fetch.h"
#include "client/service_report.h"
#include "client/spec_file.h"
#include "client/text_report.h"
#include "proto/job_event_listener.h"

namespace foid::client {
namespace {

using nlohmann::json;
using transport::ReplyStatus;
using Clock = std::chrono::steady_clock;

// How often `wait` asks for the status although no event came: events are the fast path, the
// poll covers a daemon restart (its new event writer starts empty).
constexpr std::chrono::seconds kStatusPollInterval(5);

// A word as a POSIX shell reads it back: quoted unless it is made of safe characters only.
std::string ShellWord(const std::string& word) {
  const bool safe = !word.empty() && word.find_first_not_of(
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._/-=:,+@%") == std::string::npos;
  if (safe) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// `foid COMMAND` with the connection options this command was given, so that the line a user
// copies finds the same daemon (the domain, the identity) and waits as long.
std::string FollowUpCommand(const ConnectionOptions& connection, const std::string& command) {
  std::string line = "foid " + command;
  if (connection.domain_id) line += " --domain " + std::to_string(*connection.domain_id);
  if (!connection.security_folder.empty()) line += " --security " + ShellWord(connection.security_folder);
  if (connection.timeout_s != ConnectionOptions{}.timeout_s) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", connection.timeout_s);
    line += std::string(" --timeout ") + seconds;
  }
  return line;
}

// A finished job's result, printed as `foid run` prints it.
int PrintResult(const ServiceCommandOptions& options, ServiceConnection& connection,
                const std::string& job_id) {
  ServiceReply reply = FetchResult(connection, job_id);
  if (reply.status != ReplyStatus::kOk && reply.status != ReplyStatus::kJobFailed)
    return ReportFailure(options, reply);
  // Where it ran: the daemon holding the job (several may serve, docs/service.md "Several daemons").
  if (reply.body.is_object() && !reply.daemon.empty()) reply.body["daemon"] = reply.daemon;
  if (options.json_output) std::cout << reply.body.dump(2) << "\n";
  else PrintJobResult(JobResultFromJson(reply.body), std::cout);
  return reply.status == ReplyStatus::kOk ? kExitSuccess : kExitJobFailed;  // the daemon maps done to kOk
}

int WaitForJob(const ServiceCommandOptions& options, ServiceConnection& connection,
               const std::string& job_id) {
  if (const int waited = WaitForJobEnd(options, connection, job_id); waited != kExitSuccess)
    return waited;
  return PrintResult(options, connection, job_id);
}

}  // namespace

int ReportFailure(const ServiceCommandOptions& options, const ServiceReply& reply) {
  return PrintErrorDocument(options.json_output, reply.body, ToString(reply.status),
                            ExitCodeOf(reply.status));
}

int WaitForJobEnd(const ServiceCommandOptions& options, ServiceConnection& connection,
                  const std::string& job_id) {
  transport::JobEventListener listener(connection.participant(), job_id);
  ProgressBar bar(std::cerr, !options.json_output && StandardErrorIsTerminal());
  const auto give_up = options.max_wait_s > 0
                           ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(options.max_wait_s))
                           : Clock::time_point::max();
  std::string state;
  // Due at once (not time_point::min(): now() - min() overflows).
  auto last_status = Clock::now() - kStatusPollInterval;
  while (!IsFinalState(state)) {
    if (Clock::now() - last_status >= kStatusPollInterval) {
      const ServiceReply status = connection.Call("status", {{"job", job_id}});
      if (status.status != ReplyStatus::kOk) return ReportFailure(options, status);
      state = status.body["state"].get<std::string>();
      bar.Update(status.body["progress"].get<double>(), state, status.body["message"].get<std::string>());
      last_status = Clock::now();
      continue;
    }
    if (Clock::now() >= give_up) {
      bar.Finish();
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", options.max_wait_s);
      const std::string rule = "job " + job_id + " is still " + state + " after " + seconds + " s";
      return PrintError(options.json_output, {"--max-wait", rule, kExitNotFinished});
    }
    if (const auto event = listener.WaitForEvent(std::chrono::milliseconds(500))) {
      state = event->state;
      bar.Update(event->progress, event->state, event->message);
    }
  }
  bar.Finish();
  return kExitSuccess;
}

int SubmitCommand(const ServiceCommandOptions& options) {
  json spec = LoadSpecFile(options.spec_path, options.data_path, options.columns);
  // docs/service.md "Several daemons"; a placement that is not an object is the daemon's to refuse.
  if (options.spread && (!spec.contains("placement") || spec["placement"].is_object()))
    spec["placement"]["spread"] = true;
  ServiceConnection connection(options.connection);
  const ServiceReply reply = connection.CallWithText("submit", spec.dump(), options.request_id);
  if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
  const std::string job_id = reply.body["job"].get<std::string>();
  if (options.wait) {
    if (!options.json_output) std::cerr << "job " << job_id << " submitted\n";
    return WaitForJob(options, connection, job_id);
  }
  if (options.json_output) {
    std::cout << reply.body.dump(2) << "\n";
  } else {
    std::cout << job_id << "\n";
    std::cerr << "job " << job_id << " " << reply.body["state"].get<std::string>() << " ("
              << spec.value("kind", "?") << ", " << CountedNoun(reply.body["units"].get<int>(), "unit")
              << (reply.body["duplicate"].get<bool>() ? "; already submitted with this request id"
                                                      : "")
              << "); `" << FollowUpCommand(options.connection, "wait " + job_id) << "` follows it\n";
  }
  return kExitSuccess;
}

int StatusCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  ServiceReply reply = connection.Call("status", {{"job", options.job_id}});
  if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
  reply.body["daemon"] = reply.daemon;
  if (options.json_output) std::cout << reply.body.dump(2) << "\n";
  else PrintJobStatus(reply.body, std::cout);
  return kExitSuccess;
}

int WaitCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  return WaitForJob(options, connection, options.job_id);
}

int ResultCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  return PrintResult(options, connection, options.job_id);
}

namespace {

json PagingBody(const ServiceCommandOptions& options) {
  json body = json::object();
  if (!options.kind.empty()) body["kind"] = options.kind;
  if (!options.status.empty()) body["status"] = options.status;
  body["limit"] = options.limit;
  body["offset"] = options.offset;
  // Only with --parts: a daemon older than the key refuses it, and absent means false.
  if (options.include_parts) body["parts"] = true;
  return body;
}

int PrintPage(const ServiceCommandOptions& options, const ServiceReply& reply) {
  if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
  if (options.json_output) std::cout << reply.body.dump(2) << "\n";
  else PrintJobTable(reply.body, std::cout);
  return kExitSuccess;
}

// A query page carries the results that fit in one reply; each row whose result did not
// ("result_omitted", server/query_page.h) gets it through the paged `result` method, so the
// page printed is whole.
int FetchOmittedResults(const ServiceCommandOptions& options, ServiceConnection& connection,
                        json& page) {
  for (json& row : page["jobs"]) {
    if (!row.contains("result_omitted")) continue;
    const ServiceReply fetched = FetchResult(connection, row["job"].get<std::string>());
    if (fetched.status != ReplyStatus::kOk && fetched.status != ReplyStatus::kJobFailed)
      return ReportFailure(options, fetched);
    row["result"] = fetched.body.contains("result") ? fetched.body["result"] : json(nullptr);
    row.erase("result_omitted");
  }
  return kExitSuccess;
}

}  // namespace

int ListCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  return PrintPage(options, connection.Call("list", PagingBody(options)));
}

int QueryCommand(const ServiceCommandOptions& options) {
  json body = QueryBodyFromConditions(options.where);
  body.update(PagingBody(options));  // --kind/--status given as options override --where
  if (!options.objective.empty()) body["objective"] = options.objective;
  if (options.include_results) body["include_results"] = true;
  ServiceConnection connection(options.connection);
  ServiceReply page = connection.Call("query", body);
  if (page.status == ReplyStatus::kOk && options.include_results) {
    const int fetched = FetchOmittedResults(options, connection, page.body);
    if (fetched != kExitSuccess) return fetched;
  }
  return PrintPage(options, page);
}

int CancelCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  const ServiceReply reply = connection.Call("cancel", {{"job", options.job_id}});
  if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
  if (options.json_output) {
    std::cout << reply.body.dump(2) << "\n";
  } else if (reply.body["cancelled"].get<bool>()) {
    std::cout << "job " << options.job_id << " cancelled\n";
  } else {
    std::cout << "job " << options.job_id << " had already ended: "
              << reply.body["state"].get<std::string>() << "\n";
  }
  return kExitSuccess;
}

int HealthCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  const ServiceReply reply = connection.Call("health", json::object());
  if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
  if (options.json_output) std::cout << reply.body.dump(2) << "\n";
  else PrintHealth(reply.body, std::cout);
  return kExitSuccess;
}

}  // namespace foid::client
