#include "server/worker/worker_pool.h"

#include <unistd.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include "server/worker/frame.h"
#include "server/worker/worker_process.h"
#include "core/invalid_argument.h"
#include "core/invariant.h"

namespace foid::server {

struct WorkerPool::Slot {
  explicit Slot(WorkerProcessOptions options) : process(std::move(options)) {}

  WorkerProcess process;
  // Guarded by the pool's mutex: the task handed over by Start (until the slot thread takes
  // it), the job it belongs to (until its task has ended), and cancellation.
  std::optional<WorkerTask> assigned;
  std::optional<std::string> job_id;  // set while the slot is busy
  bool cancelled = false;
  std::thread thread;
};

namespace {

TaskOutcomeKind OutcomeKind(TaskEnd end) {
  switch (end) {
    case TaskEnd::kCompleted: return TaskOutcomeKind::kCompleted;
    case TaskEnd::kTimedOut: return TaskOutcomeKind::kTimedOut;
    case TaskEnd::kKilled: return TaskOutcomeKind::kCancelled;
    case TaskEnd::kCrashed: return TaskOutcomeKind::kCrashed;
  }
  FOID_UNREACHABLE("a TaskEnd outside the enum");
}

}  // namespace

WorkerPool::WorkerPool(WorkerPoolOptions options, std::function<void(TaskOutcome)> on_outcome)
    : on_outcome_(std::move(on_outcome)) {
  if (options.workers < 1)
    throw InvalidArgument("workers", "must be ≥ 1 (got " + std::to_string(options.workers) + ")");
  if (options.worker_executable.empty() || access(options.worker_executable.c_str(), X_OK) != 0)
    throw InvalidArgument("worker_executable",
                          "must be an executable file (got \"" + options.worker_executable + "\")");
  Require(static_cast<bool>(on_outcome_), "on_outcome", "must be callable");
  for (int i = 0; i < options.workers; ++i) {
    slots_.push_back(std::make_unique<Slot>(
        WorkerProcessOptions{options.worker_executable, options.memory_limit_mib}));
  }
  try {
    for (const std::unique_ptr<Slot>& slot : slots_) {
      slot->thread = std::thread([this, &owned = *slot] { RunSlot(owned); });
    }
  } catch (...) {
    Shutdown();
    throw;
  }
}

WorkerPool::~WorkerPool() { Shutdown(); }

void WorkerPool::RunSlot(Slot& slot) {
  // The worker starts with the thread (its PR_SET_PDEATHSIG parent), so the first task does
  // not wait for it; a failure here shows again, as kCrashed, at the first task.
  try {
    slot.process.Start();
  } catch (const std::exception&) {
  }
  while (true) {
    WorkerTask task;
    {
      std::unique_lock lock(mutex_);
      task_assigned_.wait(lock, [&] { return stopping_ || slot.assigned.has_value(); });
      if (stopping_) break;
      task = std::move(*slot.assigned);
      slot.assigned.reset();
    }
    TaskRun run = slot.process.RunTask(task.payload_json, task.deadline);
    bool report = true;
    {
      std::lock_guard lock(mutex_);
      if (stopping_ && run.end == TaskEnd::kKilled && !slot.cancelled) report = false;
      slot.job_id.reset();
      slot.cancelled = false;
      // A CancelJob that came after the task ended must not kill the next one.
      slot.process.ClearKill();
    }
    // Idle before the outcome goes out, so that a scheduler woken by it finds the slot free.
    slot_idle_.notify_all();
    if (report) {
      on_outcome_(TaskOutcome{std::move(task), OutcomeKind(run.end), std::move(run.result_json),
                              run.end == TaskEnd::kKilled ? "cancelled" : std::move(run.detail),
                              run.seconds});
    }
  }
  slot.process.Stop();
}

WorkerPool::Slot* WorkerPool::FindIdleSlot() {
  for (const std::unique_ptr<Slot>& slot : slots_) {
    if (!slot->job_id) return slot.get();
  }
  return nullptr;
}

bool WorkerPool::WaitForIdleSlot(std::chrono::milliseconds timeout) {
  // Past a century the deadline would overflow the clock; it means "no timeout" anyway.
  const auto bounded = std::min<std::chrono::milliseconds>(timeout, std::chrono::hours(24 * 36525));
  std::unique_lock lock(mutex_);
  slot_idle_.wait_for(lock, bounded, [&] { return stopping_ || FindIdleSlot() != nullptr; });
  return !stopping_ && FindIdleSlot() != nullptr;
}

void WorkerPool::Start(WorkerTask task) {
  if (task.payload_json.size() > kMaxMessageBytes)
    throw InvalidArgument("payload_json", std::to_string(task.payload_json.size()) +
                                              " bytes exceed the message maximum");
  {
    std::lock_guard lock(mutex_);
    Require(!stopping_, "WorkerPool::Start", "must not be called after Shutdown");
    Slot* slot = FindIdleSlot();
    if (slot == nullptr)
      throw InvalidArgument("WorkerPool::Start", "needs an idle slot (all " +
                                                     std::to_string(slots_.size()) + " are busy)");
    slot->job_id = task.job_id;
    slot->assigned = std::move(task);
  }
  task_assigned_.notify_all();
}

void WorkerPool::CancelJob(const std::string& job_id) {
  std::lock_guard lock(mutex_);
  for (const std::unique_ptr<Slot>& slot : slots_) {
    if (slot->job_id == job_id) {
      slot->cancelled = true;
      slot->process.Kill();
    }
  }
}

int WorkerPool::busy() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(std::count_if(slots_.begin(), slots_.end(),
                                        [](const auto& slot) { return slot->job_id.has_value(); }));
}

std::vector<pid_t> WorkerPool::worker_pids() const {
  std::vector<pid_t> pids;
  for (const std::unique_ptr<Slot>& slot : slots_) {
    if (const pid_t pid = slot->process.pid(); pid > 0) pids.push_back(pid);
  }
  return pids;
}

void WorkerPool::Shutdown() {
  std::lock_guard shutdown_lock(shutdown_mutex_);
  for (const std::unique_ptr<Slot>& slot : slots_) {
    if (slot->thread.get_id() == std::this_thread::get_id())
      throw InvalidArgument("WorkerPool::Shutdown",
                            "must not be called from on_outcome (it would join its own thread)");
  }
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (const std::unique_ptr<Slot>& slot : slots_) {
      if (slot->job_id) slot->process.Kill();
    }
  }
  task_assigned_.notify_all();
  slot_idle_.notify_all();
  for (const std::unique_ptr<Slot>& slot : slots_) {
    if (slot->thread.joinable()) slot->thread.join();
  }
}

}  // namespace foid::server
