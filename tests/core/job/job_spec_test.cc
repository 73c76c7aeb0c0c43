#include "core/job/job_spec.h"

#include <utility>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "tests/core/job/rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

json SimulateSpec() {
  return json::parse(R"({
    "kind": "simulate",
    "plant": {"gain": 1.0, "time_constant": 1.0, "alpha": 0.9},
    "model_ora": {"band": [0.1, 100.0], "pairs": 1},
    "sampling_time": 0.05, "samples": 500, "noise_variance": 0.1,
    "input": {"type": "white", "power": 1.0, "seed": 3}
  })");
}

json IdentifySpec() {
  return json::parse(R"({
    "kind": "identify",
    "plant": {"alpha": 1.0},
    "model": {"free": "all"},
    "data": {"u": [1, 0, 0, 1], "y": [0, 0.05, 0.04, 0.03]}
  })");
}

json With(json spec, const json::json_pointer& pointer, const json& value) {
  spec[pointer] = value;
  return spec;
}

TEST(ParseJobSpec, ReadsTheDocumentedFields) {
  const JobSpec spec = ParseJobSpec(SimulateSpec());
  EXPECT_EQ(spec.kind, JobKind::kSimulate);
  EXPECT_EQ(spec.alpha, 0.9);
  EXPECT_EQ(spec.samples, 500);
  EXPECT_EQ(spec.noise_variance, 0.1);
  EXPECT_EQ(spec.input.seed, 3u);
  EXPECT_EQ(spec.model_ora.pairs, 1);
  EXPECT_EQ(spec.plant_ora.pairs, 1);  // defaults to the model's fidelity
  const JobSpec high = ParseJobSpec(
      With(SimulateSpec(), "/plant_ora"_json_pointer, {{"band", {1e-3, 1e3}}, {"pairs", 8}}));
  EXPECT_EQ(high.plant_ora.pairs, 8);
  EXPECT_EQ(high.plant_ora.band_low_rad_s, 1e-3);
  EXPECT_EQ(RejectedField(IdentifySpec()), "");
  EXPECT_EQ(spec.simulation.method, SimulationMethod::kCvode);  // the default
  for (const auto& [name, method] : {std::pair{"cvode", SimulationMethod::kCvode},
                                     std::pair{"arkode", SimulationMethod::kArkode},
                                     std::pair{"exact", SimulationMethod::kExactRecursion}}) {
    EXPECT_EQ(ParseJobSpec(With(SimulateSpec(), "/simulation"_json_pointer, {{"method", name}}))
                  .simulation.method,
              method)
        << name;
  }
}

TEST(ParseJobSpec, ReadsGeneralTransferFunctions) {
  const JobSpec spec = ParseJobSpec(With(
      SimulateSpec(), "/plant"_json_pointer, json::parse(R"({"num": [[2, 0]], "den": [[1, 1.5], [1, 0]]})")));
  EXPECT_FALSE(spec.alpha.has_value());
  ASSERT_EQ(spec.plant.denominator.size(), 2u);
}

TEST(ParseJobSpec, RejectsEveryBadInputByName) {
  const json s = SimulateSpec();
  EXPECT_EQ(RejectedField(With(s, "/plant/alpha"_json_pointer, 0.0)), "plant.alpha");
  EXPECT_EQ(RejectedField(With(s, "/plant/alpha"_json_pointer, -1.0)), "plant.alpha");
  EXPECT_EQ(RejectedField(With(s, "/plant/alpha"_json_pointer, "0.9")), "plant.alpha");
  EXPECT_EQ(RejectedField(With(s, "/plant/alpha"_json_pointer, HUGE_VAL)), "plant.alpha");
  EXPECT_EQ(RejectedField(With(s, "/noise_variance"_json_pointer, std::nan(""))), "noise_variance");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/band"_json_pointer, {100.0, 0.1})), "model_ora.band");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/band"_json_pointer, {1.0, 1.0})), "model_ora.band");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/band"_json_pointer, {0.0, 1.0})), "model_ora.band[0]");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/band"_json_pointer, {-1.0, 1.0})), "model_ora.band[0]");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/band"_json_pointer, {1.0})), "model_ora.band");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/pairs"_json_pointer, 0)), "model_ora.pairs");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/pairs"_json_pointer, 51)), "model_ora.pairs");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/pairs"_json_pointer, 1.5)), "model_ora.pairs");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/method"_json_pointer, "xue")), "model_ora.method");
  EXPECT_EQ(RejectedField(With(s, "/simulation"_json_pointer, {{"method", "rk4"}})),
            "simulation.method");
  EXPECT_EQ(RejectedField(With(s, "/plant_ora"_json_pointer, {{"pairs", 60}})), "plant_ora.pairs");
  EXPECT_EQ(RejectedField(With(s, "/sampling_time"_json_pointer, 0.0)), "sampling_time");
  EXPECT_EQ(RejectedField(With(s, "/sampling_time"_json_pointer, -0.05)), "sampling_time");
  EXPECT_EQ(RejectedField(With(s, "/samples"_json_pointer, 0)), "samples");
  EXPECT_EQ(RejectedField(With(s, "/samples"_json_pointer, 10000001)), "samples");
  EXPECT_EQ(RejectedField(With(s, "/noise_variance"_json_pointer, -0.1)), "noise_variance");
  EXPECT_EQ(RejectedField(With(s, "/input/power"_json_pointer, 0.0)), "input.power");
  EXPECT_EQ(RejectedField(With(s, "/input/type"_json_pointer, "chirp")), "input.type");
  EXPECT_EQ(RejectedField(With(s, "/input/samples"_json_pointer, {1.0, "x"})), "input.samples[1]");
  EXPECT_EQ(RejectedField(With(s, "/input/samples"_json_pointer, {1.0, 2.0})), "input");  // and type
  EXPECT_EQ(RejectedField(With(s, "/input"_json_pointer, {{"samples", {1.0, 2.0}}})), "samples");
  EXPECT_EQ(RejectedField(With(s, "/kind"_json_pointer, "optimize")), "kind");
  EXPECT_EQ(RejectedField(With(s, "/sampling_tme"_json_pointer, 0.05)), "sampling_tme");
  EXPECT_EQ(RejectedField(With(s, "/plant/alhpa"_json_pointer, 0.9)), "plant.alhpa");
  EXPECT_EQ(RejectedField(With(s, "/model_ora/pair"_json_pointer, 2)), "model_ora.pair");
  EXPECT_EQ(RejectedField(json::array()), "(document)");
  EXPECT_EQ(RejectedField(json{{"plant", {{"alpha", 1}}}}), "kind");
  // An improper general transfer function.
  EXPECT_EQ(RejectedField(With(s, "/plant"_json_pointer,
                               json::parse(R"({"num": [[1, 2]], "den": [[1, 1], [1, 0]]})"))),
            "plant.num");
  EXPECT_EQ(RejectedField(With(s, "/plant"_json_pointer,
                               json::parse(R"({"num": [[1, 0]], "den": [[1]]})"))),
            "plant.den[0]");
  EXPECT_EQ(RejectedField(With(s, "/plant"_json_pointer,
                               json::parse(R"({"num": [[1, 0]], "den": [[1, 1]], "alpha": 1})"))),
            "plant");
}

TEST(ParseJobSpec, RejectsBadIdentificationData) {
  const json s = IdentifySpec();
  EXPECT_EQ(RejectedField(With(s, "/data/y"_json_pointer, {1.0, 2.0})), "data");
  EXPECT_EQ(RejectedField(With(s, "/data/u"_json_pointer, json::array())), "data.u");
  EXPECT_EQ(RejectedField(With(s, "/data/y/2"_json_pointer, "nan")), "data.y[2]");
  EXPECT_EQ(RejectedField(With(s, "/data/y/2"_json_pointer, nullptr)), "data.y[2]");
  EXPECT_EQ(RejectedField(With(s, "/data/csv"_json_pointer, "data.csv")), "data.csv");
  EXPECT_EQ(RejectedField(With(s, "/model/free"_json_pointer, "some")), "model.free");
  EXPECT_EQ(RejectedField(With(s, "/model/free"_json_pointer, {0, -1})), "model.free[1]");
  EXPECT_EQ(RejectedField(With(s, "/input"_json_pointer, {{"type", "white"}})), "input");
  EXPECT_EQ(RejectedField(With(s, "/samples"_json_pointer, 7)), "samples");
}

}  // namespace
}  // namespace foid

namespace foid {
namespace {

nlohmann::json DesignSpecJson() {
  return nlohmann::json::parse(R"({
    "kind": "experiment", "plant": {"alpha": 1.0}, "noise_variance": 0.1,
    "design": {"objective": "A", "fir_length": 20,
               "application": {"gamma": 100, "confidence": 0.95}},
    "experiment": {"runs": 10, "seed": 1, "power_bounds": [1, 170, 1000]}
  })");
}

std::string DesignRejectedField(const nlohmann::json& spec) {
  try {
    ParseJobSpec(spec);
  } catch (const InvalidArgument& error) {
    return error.field();
  }
  return "";
}

TEST(ParseJobSpec, RejectsBadDesignsAndExperiments) {
  using nlohmann::json;
  const json s = DesignSpecJson();
  auto with = [&](const json::json_pointer& pointer, const json& value) {
    json spec = s;
    spec[pointer] = value;
    return DesignRejectedField(spec);
  };
  EXPECT_EQ(DesignRejectedField(s), "");
  EXPECT_EQ(with("/design/fir_length"_json_pointer, 1), "design.fir_length");
  EXPECT_EQ(with("/design/fir_length"_json_pointer, 1001), "design.fir_length");
  EXPECT_EQ(with("/design/power_bound"_json_pointer, 0.0), "design.power_bound");
  EXPECT_EQ(with("/design/power_bound"_json_pointer, -5.0), "design.power_bound");
  EXPECT_EQ(with("/design/objective"_json_pointer, "G"), "design.objective");
  EXPECT_EQ(with("/design/solver"_json_pointer, "mosek"), "design.solver");
  EXPECT_EQ(with("/design/application/gamma"_json_pointer, 0.0), "design.application.gamma");
  EXPECT_EQ(with("/design/application/confidence"_json_pointer, 1.0), "design.application.confidence");
  EXPECT_EQ(with("/design/application/confidence"_json_pointer, 0.0), "design.application.confidence");
  EXPECT_EQ(with("/design/application/criterion"_json_pointer, "h2"), "design.application.criterion");
  EXPECT_EQ(with("/design/application/mode"_json_pointer, "warn"), "design.application.mode");
  EXPECT_EQ(with("/design/application/criterion"_json_pointer, "hessian"), "design.application.hessian");
  json hessian = s;
  hessian["design"]["application"]["criterion"] = "hessian";
  hessian["design"]["application"]["hessian"] = {{1.0, 0.0}, {0.0}};
  EXPECT_EQ(DesignRejectedField(hessian), "design.application.hessian[1]");
  EXPECT_EQ(with("/experiment/runs"_json_pointer, 0), "experiment.runs");
  EXPECT_EQ(with("/experiment/runs"_json_pointer, 1000001), "experiment.runs");
  EXPECT_EQ(with("/experiment/power_bounds/1"_json_pointer, -1.0), "experiment.power_bounds[1]");
  EXPECT_EQ(with("/noise_variance"_json_pointer, 0.0), "noise_variance");
  EXPECT_EQ(with("/experiment/rums"_json_pointer, 3), "experiment.rums");
  json no_design = s;
  no_design.erase("design");
  EXPECT_EQ(DesignRejectedField(no_design), "design");
  json min_power_check = s;
  min_power_check["design"]["objective"] = "min-power";
  min_power_check["design"]["application"]["mode"] = "check";
  EXPECT_EQ(DesignRejectedField(min_power_check), "design.application.mode");
}

}  // namespace
}  // namespace foid

namespace foid {
namespace {

TEST(ParseJobSpec, ReadsTheDaemonTimeLimit) {
  nlohmann::json spec = nlohmann::json::parse(R"({"kind": "simulate", "plant": {"alpha": 0.9},
                                                  "limits": {"time_s": 30}})");
  EXPECT_DOUBLE_EQ(ParseJobSpec(spec).time_limit_s, 30.0);
  spec["limits"]["time_s"] = 0;
  EXPECT_THROW(ParseJobSpec(spec), InvalidArgument);
  spec["limits"] = {{"memory", 1}};
  EXPECT_THROW(ParseJobSpec(spec), InvalidArgument);
}

}  // namespace
}  // namespace foid

namespace foid {
namespace {

// A field the runner of a kind never reads is rejected by name, like an unknown field.
TEST(ParseJobSpec, RejectsFieldsTheKindIgnores) {
  using nlohmann::json;
  const json design = json::parse(R"({"kind": "design", "plant": {"alpha": 1.0},
      "noise_variance": 0.1, "design": {"objective": "A", "power_bound": 1.0}})");
  json experiment = DesignSpecJson();
  const auto rejected = [](const json& spec, const std::string& field) {
    try {
      ParseJobSpec(spec);
    } catch (const InvalidArgument& error) {
      return error.field() == field ? std::string(error.rule()) : "field " + error.field();
    }
    return std::string("accepted");
  };
  const auto with = [](json spec, const std::string& key, const json& value) {
    spec[key] = value;
    return spec;
  };
  const json ora = {{"pairs", 4}};
  const json identification = {{"max_iterations", 10}};
  // noise_seed: simulate only (an experiment's noise comes from experiment.seed).
  EXPECT_EQ(rejected(with(design, "noise_seed", 2), "noise_seed"),
            "is for simulate jobs (an experiment draws its noise seeds from experiment.seed)");
  EXPECT_NE(rejected(with(IdentifySpec(), "noise_seed", 2), "noise_seed"), "accepted");
  EXPECT_NE(rejected(with(experiment, "noise_seed", 2), "noise_seed"), "accepted");
  // plant_ora: simulate and experiment.
  EXPECT_NE(rejected(with(design, "plant_ora", ora), "plant_ora"), "accepted");
  EXPECT_NE(rejected(with(IdentifySpec(), "plant_ora", ora), "plant_ora"), "accepted");
  // identification: identify and experiment.
  EXPECT_NE(rejected(with(design, "identification", identification), "identification"),
            "accepted");
  EXPECT_NE(rejected(with(SimulateSpec(), "identification", identification), "identification"),
            "accepted");
  // noise_variance: not identify (the estimate reports it).
  EXPECT_NE(rejected(with(IdentifySpec(), "noise_variance", 0.1), "noise_variance"), "accepted");
  for (const json& spec : {with(design, "noise_seed", 2), with(IdentifySpec(), "plant_ora", ora),
                           with(SimulateSpec(), "identification", identification),
                           with(IdentifySpec(), "noise_variance", 0.1)}) {
    EXPECT_THROW(ParseJobSpec(spec), InvalidArgument) << spec.dump();
  }

  // The refined filter's weights go with method "refined" only.
  const json oustaloup_weights = {{"pairs", 2}, {"refined_b", 12}};
  EXPECT_NE(rejected(with(SimulateSpec(), "model_ora", oustaloup_weights), "model_ora.refined_b"),
            "accepted");
  const json refined = {{"method", "refined"}, {"refined_b", 12}, {"refined_d", 8}};
  const JobSpec weighted = ParseJobSpec(with(SimulateSpec(), "model_ora", refined));
  EXPECT_EQ(weighted.model_ora.refined_b, 12.0);
  EXPECT_EQ(weighted.model_ora.refined_d, 8.0);

  // Where a kind reads the field, it is taken.
  EXPECT_EQ(ParseJobSpec(with(SimulateSpec(), "noise_seed", 7)).noise_seed, 7u);
  EXPECT_EQ(ParseJobSpec(with(SimulateSpec(), "plant_ora", ora)).plant_ora.pairs, 4);
  experiment["plant_ora"] = ora;
  experiment["identification"] = identification;
  const JobSpec parsed = ParseJobSpec(experiment);
  EXPECT_EQ(parsed.plant_ora.pairs, 4);
  EXPECT_EQ(parsed.identification.max_iterations, 10);
  EXPECT_EQ(ParseJobSpec(with(IdentifySpec(), "identification", identification))
                .identification.max_iterations,
            10);
}

TEST(ParseJobSpec, ObjectiveNamesRoundTrip) {
  for (const DesignObjective objective :
       {DesignObjective::kMinPower, DesignObjective::kAOptimal, DesignObjective::kDOptimal,
        DesignObjective::kEOptimal}) {
    EXPECT_EQ(DesignObjectiveFromName(ToString(objective)), objective);
  }
  EXPECT_EQ(DesignObjectiveFromName("a"), std::nullopt);
  EXPECT_EQ(DesignObjectiveNames(), R"("min-power", "A", "D" or "E")");
}

}  // namespace
}  // namespace foid

namespace foid {
namespace {

// A misspelled field is named as itself, with the nearest known name, before any rule about
// the fields that are there: a design needs noise_variance > 0, but "noise_varience" is what
// the user wrote.
TEST(ParseJobSpec, NamesAMisspelledFieldFirstWithTheNearestName) {
  using nlohmann::json;
  const json design = json::parse(R"({"kind": "design", "plant": {"alpha": 1.0},
      "noise_varience": 0.1, "design": {"objective": "A", "power_bound": 1.0}})");
  EXPECT_EQ(Refusal(design), "noise_varience: is not a known field here; did you mean \"noise_variance\"?");
  EXPECT_EQ(Refusal(With(SimulateSpec(), "/plant"_json_pointer, {{"alpah", 0.9}})),
            "plant.alpah: is not a known field here; did you mean \"alpha\"?");
  EXPECT_EQ(Refusal(With(SimulateSpec(), "/model_ora/pairz"_json_pointer, 2)),
            "model_ora.pairz: is not a known field here; did you mean \"pairs\"?");
  json structure = IdentifySpec();
  structure.erase("plant");
  EXPECT_EQ(Refusal(With(structure, "/model"_json_pointer, {{"structure", {{"nbb", 2}, {"nf", 1}}}})),
            "model.structure.nbb: is not a known field here; did you mean \"nb\"?");
  EXPECT_EQ(Refusal(With(SimulateSpec(), "/colour"_json_pointer, "red")), "colour: is not a known field here");
  // Sections read by their own readers suggest among the fields they read.
  EXPECT_EQ(Refusal(With(DesignSpecJson(), "/experiment/rums"_json_pointer, 3)),
            "experiment.rums: is not a known field here; did you mean \"runs\"?");
  EXPECT_EQ(Refusal(With(DesignSpecJson(), "/placement"_json_pointer, {{"spred", true}})),
            "placement.spred: is not a known field here; did you mean \"spread\"?");
  EXPECT_EQ(Refusal(With(DesignSpecJson(), "/design/robust"_json_pointer, {{"alpah", {0.8, 0.9}}})),
            "design.robust.alpah: is not a known field here; did you mean \"alpha\"?");
}

TEST(ParseJobSpec, RefusesADesignBoundBesideTheExperimentsBounds) {
  EXPECT_EQ(Refusal(With(DesignSpecJson(), "/design/power_bound"_json_pointer, 1.0)),
            "design.power_bound: must not be given beside experiment.power_bounds (the experiment "
            "designs one input per bound of experiment.power_bounds and would ignore it): give "
            "one of the two");
  nlohmann::json one_bound = DesignSpecJson();
  one_bound["design"]["power_bound"] = 1.0;
  one_bound["experiment"].erase("power_bounds");
  EXPECT_EQ(Refusal(one_bound), "accepted");
}

}  // namespace
}  // namespace foid
