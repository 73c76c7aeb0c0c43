#include "server/worker/worker_loop.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <future>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/job/experiment_units.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "server/worker/frame.h"
#include "tests/worker/worker_tasks.h"

namespace foid::server {
namespace {

using nlohmann::json;
using testing::ExperimentSpec;
using testing::ReadExample;
using testing::TaskPayload;
using testing::WholeJobUnit;

// Drops the wall-clock fields ("seconds" anywhere), the only part of a result that differs
// between two runs of the same spec.
json WithoutTiming(json value) {
  if (value.is_object()) {
    value.erase("seconds");
    for (auto& [key, item] : value.items()) item = WithoutTiming(item);
  } else if (value.is_array()) {
    for (json& item : value) item = WithoutTiming(item);
  }
  return value;
}

// RunWorkerLoop on a thread of this process, talking over two real pipes.
class WorkerLoopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(pipe2(tasks_.data(), O_CLOEXEC), 0);
    ASSERT_EQ(pipe2(results_.data(), O_CLOEXEC), 0);
    loop_ = std::async(std::launch::async, [this] {
      const int status = RunWorkerLoop(tasks_[0], results_[1]);
      close(results_[1]);
      return status;
    });
  }
  void TearDown() override {
    CloseTasks();
    if (loop_.valid()) loop_.wait();
    close(tasks_[0]);
    close(results_[0]);
  }

  json Run(const std::string& task) {
    WriteFrame(tasks_[1], task);
    const std::optional<std::string> result = ReadFrame(results_[0]);
    if (!result) throw std::runtime_error("the worker loop ended without a result");
    return json::parse(*result);
  }
  void CloseTasks() {
    if (tasks_[1] >= 0) close(tasks_[1]);
    tasks_[1] = -1;
  }
  int task_fd() const { return tasks_[1]; }
  int LoopStatus() {
    CloseTasks();
    return loop_.get();
  }

 private:
  std::array<int, 2> tasks_{-1, -1};
  std::array<int, 2> results_{-1, -1};
  std::future<int> loop_;
};

TEST_F(WorkerLoopTest, DesignJobEqualsRunJob) {
  const json spec = ReadExample("design_alpha_1.0.json");
  const json result = Run(TaskPayload(spec, WholeJobUnit()));
  ASSERT_TRUE(result.contains("output")) << result.dump();
  // The unit's time (the worker's clock around RunJob) covers the SDP solve inside it, timed
  // on the same monotonic clock.
  const double solver_seconds = result["output"]["result"]["solver"]["seconds"].get<double>();
  EXPECT_GT(solver_seconds, 0.0);
  EXPECT_LE(solver_seconds, result.at("seconds").get<double>());
  const json expected = RunJobJson(ParseJobSpec(spec));
  EXPECT_EQ(result["output"]["status"], "done");
  EXPECT_EQ(WithoutTiming(result["output"]), WithoutTiming(expected));
  EXPECT_EQ(LoopStatus(), 0);
}

TEST_F(WorkerLoopTest, ExperimentUnitEqualsRunJobUnit) {
  const json spec = ExperimentSpec(4);
  const json unit = {{"bound_index", 0}, {"first_run", 1}, {"run_count", 2}};
  const json result = Run(TaskPayload(spec, unit));
  ASSERT_TRUE(result.contains("output")) << result.dump();
  const json expected = RunJobUnit(ParseJobSpec(spec), JobUnitFromJson(unit));
  EXPECT_EQ(WithoutTiming(result["output"]), WithoutTiming(expected));
}

TEST_F(WorkerLoopTest, InvalidSpecIsClassInvalidWithTheField) {
  json spec = ReadExample("design_alpha_1.0.json");
  spec["sampling_time"] = -1.0;
  const json result = Run(TaskPayload(spec, WholeJobUnit()));
  EXPECT_EQ(result.value("class", ""), "invalid") << result.dump();
  EXPECT_EQ(result["error"]["field"], "sampling_time");
  EXPECT_FALSE(result["error"]["rule"].get<std::string>().empty());
  EXPECT_FALSE(result.contains("output"));
}

TEST_F(WorkerLoopTest, InvalidUnitAndTaskAreClassInvalid) {
  const json spec = ReadExample("design_alpha_1.0.json");
  const auto field_of = [&](const std::string& task) {
    const json result = Run(task);
    EXPECT_EQ(result.value("class", ""), "invalid") << result.dump();
    return result["error"]["field"].get<std::string>();
  };
  EXPECT_EQ(field_of(TaskPayload(spec, {{"bound_index", -1}, {"first_run", 0}, {"run_count", 0}})),
            "unit.bound_index");
  EXPECT_EQ(field_of(TaskPayload(spec, {{"bound_index", 0}, {"first_run", 0}, {"run_count", 3}})),
            "unit.run_count");  // a design is one unit
  EXPECT_EQ(field_of("{not json"), "task");
  EXPECT_EQ(field_of("[1, 2]"), "task");
  EXPECT_EQ(field_of(json{{"spec", spec}}.dump()), "task.unit");
  EXPECT_EQ(field_of(json{{"spec", spec}, {"unit", WholeJobUnit()}, {"extra", 1}}.dump()),
            "task.extra");
}

TEST_F(WorkerLoopTest, KeepsServingAfterAFailedTask) {
  EXPECT_EQ(Run("{}").value("class", ""), "invalid");
  const json result = Run(TaskPayload(ReadExample("design_alpha_1.0.json"), WholeJobUnit()));
  EXPECT_EQ(result["output"]["status"], "done");
  EXPECT_EQ(LoopStatus(), 0);
}

TEST_F(WorkerLoopTest, BrokenTaskStreamEndsTheLoopWithStatusOne) {
  const std::array<unsigned char, 4> oversize{0xff, 0xff, 0xff, 0xff};
  ASSERT_EQ(write(task_fd(), oversize.data(), oversize.size()), 4);
  EXPECT_EQ(LoopStatus(), 1);
}

TEST(WorkerTask, NeverThrows) {
  ExperimentInputCache inputs;
  EXPECT_NO_THROW(RunWorkerTask("", inputs));
  EXPECT_EQ(json::parse(RunWorkerTask("", inputs))["class"], "invalid");
}

// The second unit of a bound reuses the first one's design and still gives its own output.
TEST(WorkerTask, UnitsOfABoundShareItsDesign) {
  const json spec = ExperimentSpec(4);
  ExperimentInputCache inputs;
  for (const int first_run : {0, 2}) {
    const json unit = {{"bound_index", 0}, {"first_run", first_run}, {"run_count", 2}};
    const json result = json::parse(RunWorkerTask(TaskPayload(spec, unit), inputs));
    ASSERT_TRUE(result.contains("output")) << result.dump();
    EXPECT_EQ(WithoutTiming(result["output"]),
              WithoutTiming(RunJobUnit(ParseJobSpec(spec), JobUnitFromJson(unit))));
  }
  EXPECT_EQ(inputs.misses(), 1u);
  EXPECT_EQ(inputs.hits(), 1u);
}

}  // namespace
}  // namespace foid::server
