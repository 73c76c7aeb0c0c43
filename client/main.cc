// foid — the command-line client. `model`, `run` and `advise` work in-process; the service commands
// (submit, status, wait, result, list, query, cancel, health, prune, backup, campaign) talk to foidd over
// Cyclone DDS; `export` reads a result file or fetches a job's result from foidd.
// All translate the command line and print JSON (--json) or a readable report.
// Every error ends in one printer (client/error_printer.h) with an exit code of
// client/exit_codes.h.

#include <dlfcn.h>

#include <chrono>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "client/campaign_commands.h"
#include "client/command_line_errors.h"
#include "client/csv_data.h"
#include "client/error_printer.h"
#include "client/exit_codes.h"
#include "client/export/export_command.h"
#include "client/foid_version.h"
#include "client/plot/plot_command.h"
#include "client/realize/realize_command.h"
#include "client/security/security_cli.h"
#include "client/service_commands.h"
#include "client/spec_file.h"
#include "client/text_report.h"
#include "core/invalid_argument.h"
#include "core/job/advise_jobs.h"
#include "core/job/enum_names.h"
#include "core/job/heap_retention.h"
#include "core/job/job_kind.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "core/job/result_enums.h"

namespace {

using nlohmann::json;

using foid::client::kExitInvalidInput;
using foid::client::kExitJobFailed;

struct Options {
  std::string spec_path;
  bool json_output = false;
  std::string data_out;
  std::string data_in;
  std::string columns;
};

int RunModel(const Options& options) {
  const json report = foid::ModelReport(foid::ParseModelSpec(foid::client::LoadSpecFile(options.spec_path)));
  if (options.json_output) std::cout << report.dump(2) << "\n";
  else foid::client::PrintModelReport(report, std::cout);
  return 0;
}

// OpenBLAS (which Debian's SUNDIALS pulls in as the system BLAS) rounds differently with more
// than one thread. foidd's workers run with one; `foid run` does the same, so that a job gives
// the same numbers, to the last bit, in-process and through the daemon. The reference BLAS has
// no such function and needs nothing.
void UseOneBlasThread() {
  using SetThreads = void (*)(int);
  if (void* symbol = dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))
    reinterpret_cast<SetThreads>(symbol)(1);
}

// `foid advise` runs AsAdviseSpec(spec): an advise spec as it is, any other kind advised on
// its model_ora.
int RunJobInProcess(const Options& options, bool advise) {
  UseOneBlasThread();
  foid::JobSpec spec = foid::ParseJobSpec(foid::client::LoadSpecFile(options.spec_path, options.data_in, options.columns));
  if (advise) spec = foid::AsAdviseSpec(std::move(spec));
  const auto start = std::chrono::steady_clock::now();
  foid::JobResult result = foid::RunJob(spec);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.timing = foid::JobTiming{seconds, std::nullopt, std::nullopt};  // in-process: no job id
  if (!options.data_out.empty()) {
    foid::Require(spec.kind == foid::JobKind::kSimulate, "--data-out",
                  "only a simulate job produces data to write");
    const foid::result::Simulation& simulation = std::get<foid::SimulateResult>(*result.result).simulation;
    foid::client::WriteInputOutputCsv(options.data_out, simulation.t, simulation.u, simulation.y);
  }
  if (options.json_output) std::cout << foid::ToJson(result).dump(2) << "\n";
  else foid::client::PrintJobResult(result, std::cout);
  return result.Done() ? 0 : kExitJobFailed;
}

// The options every command takes, before or after the command's name (`foid --domain 5
// health` and `foid health --domain 5`): declared once on the app, and the subcommands fall
// through to it for options they do not know. One line here per global option.
struct GlobalOptions {
  bool json_output = false;
  std::uint32_t domain = 0;
  CLI::Option* domain_option = nullptr;
  double timeout_s = foid::client::ConnectionOptions{}.timeout_s;
  std::string security_folder;  // empty: DDS Security off
};

void AddGlobalOptions(CLI::App& app, GlobalOptions& global) {
  app.add_flag("--json", global.json_output, "Print JSON instead of text (errors too)");
  global.domain_option =
      app.add_option("--domain", global.domain, "DDS domain id of foidd (default: CYCLONEDDS_URI's, else 0)")
          ->check(CLI::Range(0, 232));
  app.add_option("--security", global.security_folder,
                 "DDS Security identity folder (`foid security init|add-client`)")
      ->envname("FOID_SECURITY");
  app.add_option("--timeout", global.timeout_s,
                 "seconds to wait for foidd to be found and to answer each call")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

constexpr const char* kGlobalFooter =
    "Global options, before or after the command: --json, --domain D, --timeout S, --security DIR "
    "(see `foid --help`).";

constexpr const char* kColumnsHelp =
    "identify: the CSV's columns, e.g. u=input,y=output,t=time (names ignore case)";

// "simulate, identify, …, advise or campaign": the kinds --kind takes, as JobKind names them.
std::string KindNames() { return foid::JoinedAlternatives(foid::EnumNames<foid::JobKind>()); }

using ServiceCommand = int (*)(const foid::client::ServiceCommandOptions&);
using ServiceCommands = std::vector<std::pair<CLI::App*, ServiceCommand>>;

CLI::App* AddServiceCommand(CLI::App& app, ServiceCommands& commands, const std::string& name,
                            const std::string& description, ServiceCommand command) {
  CLI::App* sub = app.add_subcommand(name, description);
  sub->footer(kGlobalFooter);
  commands.emplace_back(sub, command);
  return sub;
}

void AddServiceCommands(CLI::App& app, foid::client::ServiceCommandOptions& o,
                        ServiceCommands& commands) {
  using namespace foid::client;
  CLI::App* submit = AddServiceCommand(app, commands, "submit", "Submit a job to foidd; prints its id", SubmitCommand);
  submit->add_option("SPEC", o.spec_path, "Job spec (JSON)")->required();
  submit->add_option("--data", o.data_path, "identify: read u,y from this CSV file");
  submit->add_option("--columns", o.columns, kColumnsHelp);
  submit->add_flag("--wait", o.wait, "Wait for the job (progress bar on a terminal) and print its result");
  submit->add_option("--max-wait", o.max_wait_s, "with --wait: give up after this many seconds");
  submit->add_option("--request-id", o.request_id,
                     "resend an earlier submit: the same id returns the original job");
  submit->add_flag("--spread", o.spread,
                   "experiment: share its units with the other live daemons (docs/service.md \"Several daemons\")");
  submit->add_option("--daemon", o.connection.daemon,
                     "submit to the daemon with this id (`foid health` lists them; default: the least loaded)");
  struct JobCommand {
    const char* name;
    const char* description;
    ServiceCommand command;
  };
  for (const JobCommand& job_command :
       {JobCommand{"status", "Show a job's state and progress", StatusCommand},
        JobCommand{"wait", "Wait for a job to end (progress bar on a terminal), print its result", WaitCommand},
        JobCommand{"result", "Print a finished job's result", ResultCommand},
        JobCommand{"cancel", "Cancel a queued or running job", CancelCommand}}) {
    const std::string name = job_command.name;
    CLI::App* sub = AddServiceCommand(app, commands, name, job_command.description, job_command.command);
    sub->add_option("JOB", o.job_id, "Job id")->required();
    if (name == "wait")
      sub->add_option("--max-wait", o.max_wait_s, "give up after this many seconds (exit code 6)");
  }
  for (CLI::App* sub : {AddServiceCommand(app, commands, "list", "List jobs, newest first", ListCommand),
                        AddServiceCommand(app, commands, "query", "Find stored jobs and results", QueryCommand)}) {
    sub->add_option("--kind", o.kind, KindNames());
    sub->add_option("--status", o.status, "queued, running, done, failed or cancelled");
    sub->add_option("--limit", o.limit, "jobs per page")->check(CLI::Range(1, 1000))->capture_default_str();
    sub->add_option("--offset", o.offset, "jobs to skip (paging)")->check(CLI::NonNegativeNumber);
    sub->add_flag("--parts", o.include_parts,
                  "also the parts of spread experiments, each naming its parent (part_of)");
  }
  CLI::App* query = commands.back().first;
  query->add_option("--where", o.where,
                    "conditions: alpha=0.9, alpha>=0.8, objective=A, power_bound>=10, "
                    "created>=2026-12-01, kind=design, status=done (comma-separated or repeated)");
  query->add_option("--objective", o.objective, "min-power, A, D or E");
  query->add_flag("--results", o.include_results, "include each job's result (headline in text)");
  AddServiceCommand(app, commands, "health", "Show the daemon's state: workers, jobs, uptime", HealthCommand);
  CLI::App* prune = AddServiceCommand(
      app, commands, "prune", "Remove finished jobs by age, state and kind (a dry run unless --yes)",
      PruneCommand);
  prune->add_option("--older-than", o.older_than_days, "DAYS since the job finished (0 to 36500)")
      ->required()
      ->check(CLI::Range(0.0, 36500.0));
  prune->add_option("--state", o.status, "done, failed or cancelled (queued and running jobs are never pruned)")
      ->check(CLI::IsMember(foid::EnumNames<foid::JobStatus>()));
  prune->add_option("--kind", o.kind, KindNames());
  prune->add_flag("--yes", o.yes, "remove them (without it: list what would be removed)");
  CLI::App* backup = AddServiceCommand(
      app, commands, "backup",
      "Have foidd copy its database, consistently while it runs, into a new file on its machine",
      BackupCommand);
  backup->add_option("FILE", o.backup_file, "absolute path on foidd's machine; must not exist")->required();
  for (CLI::App* sub : {prune, backup})
    sub->add_option("--daemon", o.connection.daemon, "the daemon to ask, when several are live");
  CLI::App* campaign = app.add_subcommand(
      "campaign", "A campaign on a rig through foidd: start, add each round's data, show the table");
  campaign->require_subcommand(1);
  campaign->footer(kGlobalFooter);
  CLI::App* campaign_start = AddServiceCommand(
      *campaign, commands, "start",
      "Store a campaign spec without plant (the rig is the plant); write round 1's signal",
      CampaignStartCommand);
  campaign_start->add_option("SPEC", o.spec_path, "Campaign spec (JSON) without plant")->required();
  CLI::App* campaign_add = AddServiceCommand(
      *campaign, commands, "add",
      "Add the rig's data of the round played; write the next round's signal, or say it ended",
      CampaignAddCommand);
  campaign_add->add_option("CAMPAIGN", o.job_id, "Campaign id (from campaign start)")->required();
  campaign_add->add_option("DATA", o.data_path, "CSV with columns t (optional), u and y")->required();
  campaign_add->add_option("--columns", o.columns, kColumnsHelp);
  for (CLI::App* sub : {campaign_start, campaign_add}) {
    sub->add_option("--out", o.out_path, "the signal CSV to write (default campaign-ID-round-R.csv)");
    sub->add_option("--request-id", o.request_id, "resend an earlier request: the same id, the same step");
    sub->add_option("--max-wait", o.max_wait_s, "give up waiting for the step after this many seconds");
  }
  AddServiceCommand(*campaign, commands, "show", "Print a campaign's table of rounds", CampaignShowCommand)
      ->add_option("CAMPAIGN", o.job_id, "Campaign id")->required();
  CLI::App* export_command = AddServiceCommand(
      app, commands, "export",
      "Write a result's input, spectrum, estimates and models for MATLAB or Python", ExportCommand);
  export_command->add_option("SOURCE", o.job_id, "a job id (fetched from foidd) or a result file of `foid run --json`")
      ->required();
  export_command->add_option("--format", o.format, "csv (a directory of tables), json (the models) or mat (MATLAB v5)")
      ->required()
      ->check(CLI::IsMember({"csv", "json", "mat"}));
  export_command->add_option("--out", o.out_path, "the file (json, mat) or directory (csv) to write")->required();
}

// `foid help [COMMAND]`: the app's or that command's --help. The formatter is called directly:
// app.help() would print the selected subcommand's help, which here is `help` itself.
int PrintHelp(const CLI::App& app, const std::string& command, const Options& options) {
  const CLI::App* target = command.empty() ? &app : nullptr;
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->get_name() == command) target = sub;
  if (target == nullptr)
    return foid::client::PrintError(
        options.json_output, {"COMMAND", foid::client::NoSuchCommandRule(app, command), kExitInvalidInput});
  const std::string name = target == &app ? app.get_name() : app.get_name() + " " + command;
  std::cout << app.get_formatter()->make_help(target, name, CLI::AppFormatMode::Normal);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  foid::RetainFreedHeapMemory();  // foid run's Monte-Carlo runs reuse their buffers (heap_retention.h)
  CLI::App app{"foid: optimal input design and identification of fractional-order systems", "foid"};
  app.require_subcommand(1);
  app.fallthrough();  // before the subcommands: they inherit it
  app.set_version_flag("--version", std::string("foid ") + FOID_VERSION);
  GlobalOptions global;
  AddGlobalOptions(app, global);
  Options options;

  CLI::App* model = app.add_subcommand(
      "model", "Print the rational (ORA) and discrete OE models of a spec's plant");
  model->add_option("SPEC", options.spec_path, "Job spec (JSON)")->required();

  CLI::App* run = app.add_subcommand("run", "Run a job in this process (no daemon)");
  run->add_option("SPEC", options.spec_path, "Job spec (JSON)")->required();
  run->add_option("--data-out", options.data_out,
                  "simulate: also write t,u,y to this CSV file (input for identify)");
  run->add_option("--data", options.data_in,
                  "identify: read u,y from this CSV file instead of the spec's data");
  run->add_option("--columns", options.columns, kColumnsHelp);
  CLI::App* advise = app.add_subcommand(
      "advise", "Choose the ORA pairs and band whose bias is below the identification error (no daemon)");
  advise->add_option("SPEC", options.spec_path, "Job spec (JSON): advise, design, experiment or simulate")
      ->required();
  for (CLI::App* sub : {model, run, advise}) sub->footer(kGlobalFooter);

  foid::client::ServiceCommandOptions service;
  ServiceCommands service_commands;
  AddServiceCommands(app, service, service_commands);

  std::string help_command;
  CLI::App* help = app.add_subcommand("help", "Show the help of a command: foid help COMMAND");
  help->add_option("COMMAND", help_command, "a command's name");
  const foid::client::security::SecurityCommands security(app);
  foid::client::PlotCli plots;
  foid::client::AddPlotCommands(app, plots);
  for (CLI::App* sub : {plots.plot, plots.report}) sub->footer(kGlobalFooter);
  foid::client::RealizeCli realize;
  foid::client::AddRealizeCommand(app, realize);
  realize.command->footer(kGlobalFooter);

  // Errors of the command line itself are answered like the others: a misspelled command
  // with the nearest one, and under --json as {"error": {field, rule}} on stdout.
  options.json_output = foid::client::AsksForJson(argc, argv);
  if (const auto rule = foid::client::UnknownCommandRule(app, argc, argv))
    return foid::client::PrintError(options.json_output, {"COMMAND", *rule, kExitInvalidInput});
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0 || !options.json_output) return app.exit(error) == 0 ? 0 : kExitInvalidInput;
    const auto [field, rule] = foid::client::FieldAndRuleOf(error);
    return foid::client::PrintError(options.json_output, {field, rule, kExitInvalidInput});
  }
  options.json_output = service.json_output = global.json_output;
  service.connection.timeout_s = global.timeout_s;
  service.connection.security_folder = global.security_folder;
  if (*global.domain_option) service.connection.domain_id = global.domain;
  plots.json_output = global.json_output;
  plots.connection = service.connection;
  realize.json_output = global.json_output;
  realize.connection = service.connection;
  try {
    if (const auto code = foid::client::RunPlotCommands(plots)) return *code;
    if (const auto code = foid::client::RunRealizeCommand(realize)) return *code;
    if (*help) return PrintHelp(app, help_command, options);
    if (security.Selected()) return security.Run(global.json_output);
    for (const auto& [sub, command] : service_commands)
      if (*sub) return command(service);
    if (*model) return RunModel(options);
    return RunJobInProcess(options, advise->parsed());
  } catch (...) {
    return foid::client::PrintError(options.json_output,
                                    foid::client::CommandErrorOf(std::current_exception()));
  }
}
