// foid_compare_probe — foid's side of bench/compare (a plain main; bench/compare/run.sh drives it).
//
//   foid_compare_probe design M OBJECTIVE SDP_OUT.json
//     Builds the design SDP of the paper's α = 1 model (one ORA pair on [0.1, 100] rad/s,
//     Ts = 0.05 s, b free, λ0 = 0.1; δ = 1 for A, D, E; min-power under the application set
//     γ = 100, 95 %, relative frequency error, N = 500) with FIR length M, writes it in the
//     solver-neutral form (block sizes, LP flags, C, A_i, b; 0-based upper-triangle entries)
//     so that cvxopt solves the identical program, and prints one JSON line: the optimum
//     ⟨C, X⟩ of each backend and the CPU and wall seconds per call of
//       basis  ComputeFisherInformationBasis,
//       build  BuildDesignProgram,
//       solve  the backend's Solve of that program alone,
//       design DesignInput end to end, basis excluded (its default path and backend).
//   foid_compare_probe run METHOD [SAMPLES]
//     One Monte-Carlo run of the paper's α = 0.9 experiment (SAMPLES samples, 500 unless given,
//     Ts = 0.05 s, λ0 = 0.1, b free, the A-optimal design for δ = 170, m = 20), METHOD exact,
//     cvode or arkode: CPU and wall seconds per run, the integrator's steps (the key keeps its
//     name, cvode_steps, for report.py), the largest |y − y_exact| / max |y_exact| of the run's
//     simulation and the process's peak RSS
//     (bench/compare/scale.sh's per-run table runs it at N up to 10^6).
//
// Every time is the mean over repeats until at least 0.3 s of CPU have passed (or exactly
// FOID_PROBE_REPEATS calls, for callgrind); CPU time (CLOCK_PROCESS_CPUTIME_ID) is the figure
// to compare on a shared machine. The allocator is set up as in foid run (core/job/heap_retention.h)
// unless FOID_PROBE_DEFAULT_HEAP=1.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/design/design_program.h"
#include "core/design/input_design.h"
#include "core/job/heap_retention.h"
#include "core/experiment/monte_carlo.h"
#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"
#include "core/sdp/csdp_solver.h"
#include "core/sdp/dsdp_solver.h"
#include "core/simulation/input_realization.h"

namespace {

using nlohmann::json;

double Seconds(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// {cpu, wall} seconds per call of `work`, averaged over repeats until 0.3 s of CPU.
json Time(const std::function<void()>& work, double minimum_cpu_s = 0.3) {
  const double cpu0 = Seconds(CLOCK_PROCESS_CPUTIME_ID);
  const double wall0 = Seconds(CLOCK_MONOTONIC);
  // FOID_PROBE_REPEATS=N: exactly N calls, for instruction counts under callgrind.
  const char* fixed = std::getenv("FOID_PROBE_REPEATS");
  const long fixed_repeats = fixed ? std::atol(fixed) : 0;
  long repeats = 0;
  do {
    work();
    ++repeats;
  } while (fixed_repeats > 0 ? repeats < fixed_repeats
                             : Seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0 < minimum_cpu_s);
  const double n = static_cast<double>(repeats);
  return {{"cpu_s", (Seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0) / n},
          {"wall_s", (Seconds(CLOCK_MONOTONIC) - wall0) / n},
          {"repeats", repeats}};
}

long PeakRssKib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

foid::DiscreteOeModel PaperModel(double alpha) {
  return foid::OeModelFromStateSpace(foid::DiscretizeZeroOrderHold(
      foid::ApproximateFractionalPlant(foid::FractionalInertialPlant(1, 1, alpha), {}).state_space,
      0.05));
}

foid::DesignObjective ParseObjective(const std::string& name) {
  if (name == "A") return foid::DesignObjective::kAOptimal;
  if (name == "D") return foid::DesignObjective::kDOptimal;
  if (name == "E") return foid::DesignObjective::kEOptimal;
  if (name == "min-power" || name.rfind("robust", 0) == 0) return foid::DesignObjective::kMinPower;
  throw std::invalid_argument("objective must be A, D, E, min-power or robustK (got " + name + ")");
}

json Entries(const std::vector<foid::SdpEntry>& entries) {
  json rows = json::array();
  for (const foid::SdpEntry& e : entries) rows.push_back({e.block, e.row, e.column, e.value});
  return rows;
}

int Design(int m, const std::string& objective_name, const std::string& sdp_path) {
  // robustK: the least-costly design of examples/design_robust_alpha_0.9.json with K
  // scenarios, α evenly over [0.85, 0.95] (K ≥ 2).
  const bool robust = objective_name.rfind("robust", 0) == 0;
  const int scenarios = robust ? std::stoi(objective_name.substr(6)) : 0;
  if (robust && scenarios < 2) throw std::invalid_argument("robustK needs K >= 2");
  const foid::DiscreteOeModel model = PaperModel(robust ? 0.9 : 1.0);
  const std::vector<int> free{0, 1};
  foid::InputDesignProblem problem;
  problem.objective = ParseObjective(objective_name);
  problem.samples = 500;
  for (int i = 0; i < scenarios; ++i) {
    const foid::DiscreteOeModel scenario_model = PaperModel(0.85 + 0.1 * i / (scenarios - 1));
    problem.scenarios.push_back(
        {foid::ComputeFisherInformationBasis(scenario_model, free, 0.1, m),
         foid::ApplicationHessian(scenario_model, free,
                                  foid::ApplicationCriterion::kRelativeFrequencyError)});
  }
  if (problem.objective == foid::DesignObjective::kMinPower) {
    problem.application = foid::ApplicationRequirement{
        100.0, 0.95,
        foid::ApplicationHessian(model, free, foid::ApplicationCriterion::kRelativeFrequencyError)};
  } else {
    problem.power_bound = 1.0;
  }
  foid::FisherInformationBasis basis;
  const json basis_time = Time([&] { basis = foid::ComputeFisherInformationBasis(model, free, 0.1, m); });
  foid::DesignProgram program;
  const json build_time = Time([&] { program = foid::BuildDesignProgram(basis, problem); });

  const foid::SemidefiniteProgram& sdp = program.sdp;
  json constraints = json::array();
  for (const auto& row : sdp.constraints) constraints.push_back(Entries(row));
  json diagonal = json::array();
  for (const bool flag : sdp.diagonal_blocks) diagonal.push_back(flag);
  std::ofstream(sdp_path) << json{{"block_sizes", sdp.block_sizes},
                                  {"diagonal_blocks", diagonal},
                                  {"objective", Entries(sdp.objective)},
                                  {"constraints", constraints},
                                  {"rhs", sdp.rhs}}
                                 .dump();

  json report{{"m", m}, {"objective", objective_name}, {"constraints", sdp.rhs.size()},
              {"block_sizes", sdp.block_sizes}, {"basis", basis_time}, {"build", build_time}};
  // "csdp_unreduced": CSDP given every constraint on the Gram block (SdpSolverOptions::
  // reduce_block_coupling off), beside the default, in the same run.
  for (const char* backend : {"dsdp", "csdp", "csdp_unreduced"}) {
    const std::string name = backend;
    foid::SdpSolverOptions options;
    options.reduce_block_coupling = name != "csdp_unreduced";
    const auto solver = name == "dsdp" ? foid::MakeDsdpSolver(options) : foid::MakeCsdpSolver(options);
    foid::SdpSolution solution;
    json solve_time = Time([&] { solution = solver->Solve(sdp); });
    solve_time["status"] = foid::ToString(solution.status);
    solve_time["optimum"] = solution.primal_objective;
    solve_time["dual_optimum"] = solution.dual_objective;
    solve_time["iterations"] = solution.iterations;
    report[name] = solve_time;
  }
  foid::InputDesign design;
  json design_time = Time([&] { design = foid::DesignInput(basis, problem); });
  design_time["solver"] = design.solver;
  design_time["status"] = foid::ToString(design.status);
  design_time["attempts"] = design.attempts.size();
  report["design"] = design_time;
  std::cout << report.dump() << "\n";
  return 0;
}

int Run(const std::string& method, int samples) {
  if (method != "exact" && method != "cvode" && method != "arkode") {
    throw std::invalid_argument("METHOD must be exact, cvode or arkode (got " + method + ")");
  }
  // The paper's α = 0.9 setup as a job builds it: the plant is the ORA model itself.
  const foid::StateSpace plant =
      foid::ApproximateFractionalPlant(foid::FractionalInertialPlant(1, 1, 0.9), {}).state_space;
  const foid::DiscreteOeModel model = PaperModel(0.9);
  const std::vector<int> free{0, 1};
  foid::InputDesignProblem problem;
  problem.power_bound = 170.0;
  const foid::InputDesign design =
      foid::DesignInput(foid::ComputeFisherInformationBasis(model, free, 0.1, 20), problem);
  foid::MonteCarloSetup setup;
  setup.spectrum = design.c;
  setup.plant = plant;
  setup.model = model;
  setup.free = free;
  setup.samples = samples;
  setup.simulation.method = method == "exact"    ? foid::SimulationMethod::kExactRecursion
                            : method == "arkode" ? foid::SimulationMethod::kArkode
                                                 : foid::SimulationMethod::kCvode;
  // As a job runs them: a block of runs sharing the input's spectral factor (25 is foidd's
  // default unit; foid run takes all runs of a power bound as one block).
  // Long records are timed in blocks of one run: 25 CVODE runs of 10^6 samples take minutes.
  const int kBlock = samples <= 4000 ? 25 : 1;
  int first = 0;
  json run_time = Time([&] { foid::RunMonteCarloTrials(setup, (first += kBlock), kBlock); }, 1.0);
  run_time["cpu_s"] = run_time["cpu_s"].get<double>() / kBlock;
  run_time["wall_s"] = run_time["wall_s"].get<double>() / kBlock;
  int index = 0;
  const json single_time = Time([&] { foid::RunMonteCarloTrial(setup, index++); }, 0.5);

  // The simulation error of this method against the exact recursion on run 0's input.
  const foid::RealizedInput input = foid::RealizeInput(setup.spectrum, setup.samples, 7);
  foid::SimulationOptions exact = setup.simulation;
  exact.method = foid::SimulationMethod::kExactRecursion;
  const auto reference =
      foid::SimulateSampled(setup.plant, input.u, setup.sampling_period_s, 0.0, 1, exact);
  const auto simulated =
      foid::SimulateSampled(setup.plant, input.u, setup.sampling_period_s, 0.0, 1, setup.simulation);
  if (!simulated.diagnostics.succeeded) std::cerr << simulated.diagnostics.message << "\n";
  double error = 0.0;
  double scale = 0.0;
  for (std::size_t k = 0; k < reference.output.size(); ++k) {
    error = std::max(error, std::abs(simulated.output[k] - reference.output[k]));
    scale = std::max(scale, std::abs(reference.output[k]));
  }
  json report{{"method", method}, {"run", run_time}, {"single_run", single_time},
              {"relative_error_vs_exact", error / scale},
              {"cvode_steps", simulated.diagnostics.internal_steps},
              {"samples", setup.samples}, {"peak_rss_kib", PeakRssKib()}};
  std::cout << report.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // As foid run and foid-worker do; FOID_PROBE_DEFAULT_HEAP=1 measures glibc's defaults.
  const char* default_heap = std::getenv("FOID_PROBE_DEFAULT_HEAP");
  if (default_heap == nullptr || std::string(default_heap) != "1") foid::RetainFreedHeapMemory();
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "design" && argc == 5) return Design(std::stoi(argv[2]), argv[3], argv[4]);
    if (command == "run" && (argc == 3 || argc == 4)) {
      return Run(argv[2], argc == 4 ? std::stoi(argv[3]) : 500);
    }
  } catch (const std::exception& error) {
    std::cerr << "foid_compare_probe: " << error.what() << "\n";
    return 2;
  }
  std::cerr << "usage: foid_compare_probe design M A|D|E|min-power|robustK SDP_OUT.json\n"
               "       foid_compare_probe run exact|cvode|arkode [SAMPLES]\n";
  return 2;
}
