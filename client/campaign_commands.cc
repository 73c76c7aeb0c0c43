#include "client/campaign_commands.h"

#include <iostream>

#include "client/campaign_report.h"
#include "client/csv_data.h"
#include "client/exit_codes.h"
#include "client/number_text.h"
#include "client/realize/realize_command.h"
#include "client/result_fetch.h"
#include "client/spec_file.h"
#include "core/invalid_argument.h"
#include "core/job/job_result.h"

namespace foid::client {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

std::string SignalFileOf(const ServiceCommandOptions& options, const std::string& campaign, int round) {
  if (!options.out_path.empty()) return options.out_path;
  return "campaign-" + campaign + "-round-" + std::to_string(round) + ".csv";
}

// After a step's job has ended: the next round's signal written for the rig, or the end of the
// campaign (its table), or the job's error.
int ReportStep(const ServiceCommandOptions& options, ServiceConnection& connection,
               const std::string& campaign, const std::string& job_id) {
  const ServiceReply fetched = FetchResult(connection, job_id);
  if (fetched.status != ReplyStatus::kOk && fetched.status != ReplyStatus::kJobFailed)
    return ReportFailure(options, fetched);
  const JobResult result = JobResultFromJson(fetched.body);
  if (!result.Done() || !result.result) {
    if (options.json_output) {
      std::cout << json{{"campaign", campaign}, {"job", job_id}, {"result", fetched.body}}.dump(2) << "\n";
    } else {
      const std::string why = result.error ? result.error->field + ": " + result.error->rule
                                           : std::string(ToString(result.status));
      std::cerr << "foid: campaign " << campaign << ": job " << job_id << " failed: " << why << "\n";
    }
    return kExitJobFailed;
  }
  const auto& computed = std::get<CampaignResult>(*result.result);
  json report = {{"campaign", campaign},
                 {"job", job_id},
                 {"rounds", computed.totals.rounds},
                 {"stopped", computed.totals.stopped},
                 {"satisfied", computed.totals.satisfied}};
  if (computed.next) {
    const result::CampaignNextRound& next = *computed.next;
    const std::vector<double>& u = next.signal.u.value();
    const double ts = computed.setup.sampling_time;
    const std::string file = SignalFileOf(options, campaign, next.round);
    WriteSignalCsv(file, ts, u);
    report["next"] = {{"round", next.round},
                      {"signal_file", file},
                      {"samples", u.size()},
                      {"sampling_time", ts},
                      {"design_power", next.design_power},
                      {"sample_power", next.signal.sample_power},
                      {"peak", next.signal.peak}};
    if (options.json_output) {
      std::cout << report.dump(2) << "\n";
    } else {
      std::cout << "campaign " << campaign << ": round " << next.round << "'s signal is " << file
                << " (" << u.size() << " samples at " << NumberText(ts) << " s, power "
                << NumberText(next.signal.sample_power) << " (input units)^2, peak "
                << NumberText(next.signal.peak) << " input units)\n"
                << "play it on the rig, then: foid campaign add " << campaign
                << " DATA.csv (columns t, u, y: every sample played, as measured)\n";
    }
    return kExitSuccess;
  }
  if (options.json_output) {
    report["result"] = fetched.body;
    std::cout << report.dump(2) << "\n";
  } else {
    PrintCampaign(computed, std::cout);
    std::cout << "campaign " << campaign << " has ended: " << computed.totals.stopped << "\n";
  }
  return kExitSuccess;
}

// The reply of campaign_start or campaign_add: its step's job is followed until it ends.
int FollowStep(const ServiceCommandOptions& options, ServiceConnection& connection,
               const ServiceReply& reply) {
  if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
  const std::string campaign = reply.body["campaign"].get<std::string>();
  const std::string job_id = reply.body["job"].get<std::string>();
  if (!options.json_output)
    std::cerr << "campaign " << campaign << ": designing round " << reply.body["round"].get<int>()
              << " (job " << job_id << ")\n";
  if (const int waited = WaitForJobEnd(options, connection, job_id); waited != kExitSuccess)
    return waited;
  return ReportStep(options, connection, campaign, job_id);
}

}  // namespace

int CampaignStartCommand(const ServiceCommandOptions& options) {
  const json spec = LoadSpecFile(options.spec_path);
  ServiceConnection connection(options.connection);
  return FollowStep(options, connection,
                    connection.CallWithText("campaign_start", spec.dump(), options.request_id));
}

int CampaignAddCommand(const ServiceCommandOptions& options) {
  const InputOutputData data =
      ReadInputOutputCsv(options.data_path, options.columns.empty() ? CsvColumns{}
                                                                    : ParseCsvColumnsOption(options.columns));
  json measured = {{"u", data.u}, {"y", data.y}};
  if (!data.t.empty()) measured["t"] = data.t;
  ServiceConnection connection(options.connection);
  return FollowStep(options, connection,
                    connection.Call("campaign_add", {{"campaign", options.job_id}, {"data", measured}},
                                    options.request_id));
}

int CampaignShowCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  const ServiceReply steps = connection.Call("campaign_show", {{"campaign", options.job_id}});
  if (steps.status != ReplyStatus::kOk) return ReportFailure(options, steps);
  json shown = steps.body;
  std::optional<JobResult> latest;
  if (steps.body["latest_done"].is_string()) {
    const ServiceReply fetched = FetchResult(connection, steps.body["latest_done"].get<std::string>());
    if (fetched.status != ReplyStatus::kOk) return ReportFailure(options, fetched);
    shown["result"] = fetched.body;
    latest = JobResultFromJson(fetched.body);
  }
  if (options.json_output) {
    std::cout << shown.dump(2) << "\n";
    return kExitSuccess;
  }
  if (latest && latest->result) PrintCampaign(std::get<CampaignResult>(*latest->result), std::cout);
  std::cout << "steps:";
  for (const json& step : steps.body["steps"])
    std::cout << " " << step["step"].get<int>() << " job " << step["job"].get<std::string>() << " "
              << step["state"].get<std::string>() << ";";
  std::cout << "\n";
  if (latest && latest->result) {
    const auto& computed = std::get<CampaignResult>(*latest->result);
    const bool last_done = steps.body["steps"].back()["job"] == steps.body["latest_done"];
    if (computed.next && last_done)
      std::cout << "next: round " << computed.next->round << " (foid campaign add "
                << options.job_id << " DATA.csv)\n";
  }
  return kExitSuccess;
}

}  // namespace foid::client
