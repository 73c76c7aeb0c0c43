#include "client/service_report.h"

#include <cstdio>
#include <set>
#include <string>

namespace foid::client {
namespace {

using nlohmann::json;

std::string Number(const json& value, const char* format = "%g") {
  if (!value.is_number()) return "-";
  char text[48];
  std::snprintf(text, sizeof text, format, value.get<double>());
  return text;
}

std::string Text(const json& value) { return value.is_string() ? value.get<std::string>() : "-"; }

std::string Percent(const json& progress) {
  return Number(progress.is_number() ? json(progress.get<double>() * 100.0) : json(nullptr),
                "%.0f %%");
}

std::string PowerRange(const json& bound) {
  const json& low = bound["min"];
  const json& high = bound["max"];
  if (!low.is_number()) return "-";
  if (low == high) return Number(low);
  return Number(low) + ".." + Number(high);
}

// The numbers a user looks for first, when the query asked for results.
std::string Headline(const json& row) {
  if (!row.contains("result") || !row["result"].is_object()) return "";
  const json& result = row["result"];
  if (result.contains("monte_carlo") && result["monte_carlo"].contains("mape")) {
    std::string text = "MAPE";
    for (const json& value : result["monte_carlo"]["mape"]) text += " " + Number(value, "%.3g") + " %";
    return text;
  }
  if (result.contains("spectrum")) return "power " + Number(result["spectrum"]["power"], "%.4g");
  if (result.contains("estimate")) return "fit " + Number(result["estimate"]["fit"], "%.3g") + " %";
  if (result.contains("simulation")) return "simulated";
  return "";
}

}  // namespace

void PrintJobStatus(const json& status, std::ostream& out) {
  out << "job        " << Text(status["job"]) << "\n"
      << "kind       " << Text(status["kind"]) << "\n"
      << "state      " << Text(status["state"]) << " (" << Percent(status["progress"]) << ", "
      << status["units"]["done"].get<int>() << " of " << status["units"]["total"].get<int>()
      << " units done)\n";
  if (status["message"].is_string() && !status["message"].get<std::string>().empty())
    out << "message    " << Text(status["message"]) << "\n";
  if (status["error"].is_object())
    out << "error      " << Text(status["error"]["field"]) << ": " << Text(status["error"]["rule"])
        << "\n";
  out << "created    " << Text(status["created_at"]) << "\n"
      << "started    " << Text(status["started_at"]) << "\n"
      << "finished   " << Text(status["finished_at"]) << "\n"
      << "attempts   " << status["attempts"].get<int>() << "\n";
  if (status.contains("daemon") && status["daemon"].is_string())
    out << "daemon     " << Text(status["daemon"]) << "\n";
  if (status.contains("part_of") && status["part_of"].is_string())
    out << "part of    " << Text(status["part_of"]) << " (a part of that spread experiment)\n";
  if (status["alpha"].is_number()) out << "alpha      " << Number(status["alpha"]) << "\n";
  if (status["objective"].is_string()) out << "objective  " << Text(status["objective"]) << "\n";
  if (status["power_bound"]["min"].is_number())
    out << "δ          " << PowerRange(status["power_bound"]) << " (input power bound)\n";
  if (status["time_limit_s"].is_number())
    out << "time limit " << Number(status["time_limit_s"]) << " s\n";
}

void PrintJobTable(const json& page, std::ostream& out) {
  // Rows of several daemons (docs/service.md "Several daemons") name theirs at the end of the line.
  std::set<std::string> daemons;
  for (const json& row : page["jobs"])
    if (row.contains("daemon") && row["daemon"].is_string()) daemons.insert(row["daemon"].get<std::string>());
  const bool name_daemons = daemons.size() > 1;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s  %-10s  %-9s  %8s  %6s  %-9s  %-13s  %-24s  %s\n",
                "JOB", "KIND", "STATE", "PROGRESS", "ALPHA", "OBJECTIVE", "POWER BOUND",
                "CREATED (UTC)", "");
  out << line;
  for (const json& row : page["jobs"]) {
    std::snprintf(line, sizeof line, "%-16s  %-10s  %-9s  %8s  %6s  %-9s  %-13s  %-24s  %s\n",
                  Text(row["job"]).c_str(), Text(row["kind"]).c_str(), Text(row["state"]).c_str(),
                  Percent(row["progress"]).c_str(), Number(row["alpha"]).c_str(),
                  Text(row["objective"]).c_str(), PowerRange(row["power_bound"]).c_str(),
                  Text(row["created_at"]).c_str(), Headline(row).c_str());
    std::string text = line;
    if (name_daemons) text.insert(text.size() - 1, "  [" + Text(row["daemon"]) + "]");
    if (row.contains("part_of") && row["part_of"].is_string())
      text.insert(text.size() - 1, "  part of " + Text(row["part_of"]));
    out << text;
  }
  const int total = page["total"].get<int>();
  const int offset = page["offset"].get<int>();
  const int shown = static_cast<int>(page["jobs"].size());
  if (shown == 0) {
    out << "no jobs match (" << total << " in all)\n";
    return;
  }
  out << "jobs " << offset + 1 << "-" << offset + shown << " of " << total;
  if (offset + shown < total) out << " (next page: --offset " << offset + shown << ")";
  out << "\n";
}

namespace {

void PrintDaemonHealth(const json& health, std::ostream& out) {
  const json& daemon = health["daemon"];
  const json& jobs = health["jobs"];
  out << "foidd " << Text(daemon["version"]) << "  id " << Text(daemon["id"]) << "  pid "
      << daemon["pid"].get<long>() << "\n"
      << "database   " << Text(daemon["database"]) << "\n"
      << "up since   " << Text(daemon["started_at"]) << " (" << Number(daemon["uptime_s"], "%.1f")
      << " s)\n"
      << "workers    " << health["workers"]["busy"].get<int>() << " busy of "
      << health["workers"]["total"].get<int>() << "\n"
      << "jobs       " << jobs["queued"].get<int>() << " queued, " << jobs["running"].get<int>()
      << " running, " << jobs["done"].get<int>() << " done, " << jobs["failed"].get<int>()
      << " failed, " << jobs["cancelled"].get<int>() << " cancelled\n";
}

}  // namespace

void PrintHealth(const json& health, std::ostream& out) {
  if (!health.contains("daemons") || health["daemons"].size() <= 1) {
    PrintDaemonHealth(health, out);
    return;
  }
  // Several daemons: each one, then the service as a whole.
  for (const json& daemon : health["daemons"]) {
    PrintDaemonHealth(daemon, out);
    out << "\n";
  }
  const json& service = health["service"];
  const json& jobs = service["jobs"];
  out << "service    " << service["daemons"].get<int>() << " daemons, "
      << service["workers"]["busy"].get<int>() << " of " << service["workers"]["total"].get<int>()
      << " workers busy; jobs " << jobs["queued"].get<int>() << " queued, "
      << jobs["running"].get<int>() << " running, " << jobs["done"].get<int>() << " done, "
      << jobs["failed"].get<int>() << " failed, " << jobs["cancelled"].get<int>() << " cancelled\n";
}

}  // namespace foid::client
