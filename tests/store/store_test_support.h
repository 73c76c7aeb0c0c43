#pragma once

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "server/store/job_records.h"
#include "server/store/sqlite_database.h"
#include "server/store/sqlite_statement.h"
#include "tests/support/temp_directory.h"

namespace foid::store::testing {

using test_support::TempDirectory;

/// A forked child process that runs `body(report)` and exits with its return value; `report`
/// sends text to the parent through a pipe. The parent must not share SQLite connections or
/// DatabaseLocks with the child: the child opens its own.
class ForkedChild {
 public:
  template <typename Body>
  explicit ForkedChild(Body body) {
    int ends[2];
    if (pipe(ends) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork");
    if (pid_ == 0) {
      close(ends[0]);
      const auto report = [fd = ends[1]](std::string_view text) {
        if (write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) _exit(125);
      };
      int code = 126;
      try {
        code = body(report);
      } catch (...) {
      }
      _exit(code);
    }
    close(ends[1]);
    report_fd_ = ends[0];
  }
  ~ForkedChild() {
    close(report_fd_);
    if (status_ < 0) {
      kill(pid_, SIGKILL);
      Wait();
    }
  }
  ForkedChild(const ForkedChild&) = delete;
  ForkedChild& operator=(const ForkedChild&) = delete;

  pid_t pid() const { return pid_; }

  /// Up to `bytes` of what the child reported: fewer if it exits (or closes the pipe) first.
  std::string Read(std::size_t bytes = std::string::npos) {
    std::string text;
    char buffer[256];
    while (text.size() < bytes) {
      const ssize_t size = read(report_fd_, buffer, std::min(sizeof buffer, bytes - text.size()));
      if (size <= 0) break;
      text.append(buffer, static_cast<std::size_t>(size));
    }
    return text;
  }

  /// waitpid's status (test it with WIFEXITED, WTERMSIG, ...).
  int Wait() {
    if (status_ < 0 && waitpid(pid_, &status_, 0) != pid_) throw std::runtime_error("waitpid");
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int report_fd_ = -1;
  int status_ = -1;
};

/// A design job with `units` unit payloads {"unit": i} and the given filter fields.
inline NewJob DesignJob(const std::string& request_id, int units = 1) {
  NewJob job;
  job.request_id = request_id;
  job.client_id = "client-1";
  job.kind = JobKind::kDesign;
  job.spec_json = R"({"kind":"design","request":")" + request_id + R"("})";
  job.alpha = 0.9;
  job.objective = "A";
  job.power_bound_min = 1000.0;
  job.power_bound_max = 1000.0;
  job.time_limit_s = 60;
  for (int index = 0; index < units; ++index)
    job.units.push_back(R"({"unit":)" + std::to_string(index) + "}");
  return job;
}

/// The detail lines of EXPLAIN QUERY PLAN `sql`, one per plan step, joined by newlines.
inline std::string QueryPlan(SqliteDatabase& database, const std::string& sql) {
  Statement explain(database, "EXPLAIN QUERY PLAN " + sql);
  std::string plan;
  while (explain.Step()) plan += explain.ColumnText(3) + "\n";
  return plan;
}

/// The whole file, byte for byte (to show that a refused file was left as it was).
inline std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

/// The first page of `table`'s b-tree in the file at `path` (sqlite_schema.rootpage).
inline int RootPageOf(const std::string& path, const std::string& table) {
  SqliteDatabase database = SqliteDatabase::OpenReadOnly(path);
  Statement select(database, "SELECT rootpage FROM sqlite_schema WHERE name = :name");
  select.Bind(":name", table);
  if (!select.Step()) throw std::runtime_error("no table " + table + " in " + path);
  return select.ColumnInt(0);
}

/// Overwrites the b-tree page header at the start of page `page` (1-based; the store's pages
/// are SQLite's default 4096 bytes) with an invalid page type, which PRAGMA quick_check finds.
/// For a file whose WAL was checkpointed (its last connection closed).
inline void DamagePage(const std::string& path, int page) {
  std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
  file.seekp(static_cast<std::streamoff>(page - 1) * 4096);
  const std::string garbage(16, '\x7f');
  file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  if (!file) throw std::runtime_error("could not overwrite page " + std::to_string(page) + " of " + path);
}

}  // namespace foid::store::testing
