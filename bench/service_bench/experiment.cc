// c. One Monte-Carlo experiment (the paper's α = 0.9 spec: 3 power bounds × 100 runs), submit
// to done, on 1 and 2 workers, with the times at which its units were seen done.
#include <string>
#include <vector>

#include "bench/service_bench/measurements.h"

namespace foid::bench {
namespace {

json MeasureExperiment(const BenchOptions& options, const json& spec, int workers) {
  std::cerr << "experiment: foidd --workers " << workers << "\n";
  FoiddSession daemon(options, workers);
  const auto start = Clock::now();
  const json submitted = daemon.Call("submit", spec);
  json status;
  // When each unit was seen done (to the poll interval): shows how evenly the workers share.
  std::vector<double> units_done_at_s;
  while (true) {
    ThrowIfStopRequested();
    status = daemon.Call("status", {{"job", submitted["job"]}});
    const double now_s = SecondsSince(start);
    while (static_cast<int>(units_done_at_s.size()) < status["units"]["done"].get<int>())
      units_done_at_s.push_back(now_s);
    const std::string state = status["state"].get<std::string>();
    if (state != "queued" && state != "running") break;
    if (SecondsSince(start) > options.job_timeout_s)
      throw std::runtime_error("the experiment did not finish within " +
                               SecondsText(options.job_timeout_s) + ": " + status.dump());
    std::this_thread::sleep_for(milliseconds(20));
  }
  const double wall_s = SecondsSince(start);
  const json load = LoadAverage();
  if (status["state"] != "done") throw std::runtime_error("the experiment ended " + status.dump());
  const auto reply = daemon.CallText("result", json{{"job", submitted["job"]}}.dump());
  const json result = json::parse(reply.body);
  return {{"workers", workers},
          {"units", submitted["units"]},
          {"wall_s", wall_s},
          {"job_s", result.at("timing").at("seconds")},
          {"queued_s", result.at("timing").at("queued_seconds")},
          {"units_done_at_s", units_done_at_s},
          {"result_bytes", reply.body.size()},
          {"session_cpu_s", daemon.StopForCpuSeconds()},
          {"load_average", load}};
}

}  // namespace

json MeasureExperiments(const BenchOptions& options) {
  const json spec = ReadExample("paper_experiment_alpha_0.9.json");
  json runs = json::array();
  for (int workers : {1, 2}) runs.push_back(MeasureExperiment(options, spec, workers));
  std::cerr << "experiment: foid run (in-process), once and twice at once\n";
  const json in_process = RunInProcess(options, spec);
  // The control: what two independent processes gain here, on a machine others share.
  const json in_process_pair = RunInProcess(options, spec, 2);
  return {{"runs", runs},
          {"speed_up", runs[0]["wall_s"].get<double>() / runs[1]["wall_s"].get<double>()},
          {"foid_run", in_process},
          {"foid_run_pair", in_process_pair},
          {"machine_speed_up",
           2 * in_process["wall_s"].get<double>() / in_process_pair["wall_s"].get<double>()}};
}

}  // namespace foid::bench
