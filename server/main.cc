// foidd — the foid daemon: answers requests over Cyclone DDS, runs jobs on supervised worker
// processes, keeps every job and result in SQLite. SIGTERM or SIGINT stops it cleanly: the
// request loop ends, running units are killed and re-queued, the database is closed. SIGHUP
// reopens --log-file (docs/service.md "Logs"); under systemd it reports READY=1, WATCHDOG=1 and
// STOPPING=1 (server/log/service_notify.h).
//
// Exit codes (docs/service.md "Exit codes of foidd"): 0 clean stop, 2 invalid command line,
// 3 could not start (database in use, unreadable, not a foid database or newer than this
// foidd, DDS failure, unusable --security folder, no worker executable), 4 a fatal error while
// serving (DDS failed under the request loop), 5 the database is damaged (the start-up check
// refused it; the message says how to restore or salvage it: docs/limits-and-faults.md
// "A damaged file"). Each is logged as one line (--log-format); nothing ends in
// std::terminate.

#include <csignal>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <cstring>
#include <filesystem>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "server/daemon.h"
#include "server/daemon_id.h"
#include "server/http/http_options.h"
#include "server/log/log_file.h"
#include "server/log/logger.h"
#include "server/log/service_notify.h"
#include "server/store/store_error.h"

namespace {

using foid::server::Log;
using foid::server::LogLevel;

constexpr int kExitCannotStart = 3;
constexpr int kExitFatal = 4;
// Apart from 3: restarting does not help, the file must be restored or salvaged first.
constexpr int kExitDamagedDatabase = 5;

// What the exception in flight says, for the one line foidd prints before it exits.
std::string CurrentExceptionText() {
  const std::exception_ptr current = std::current_exception();
  if (!current) return "terminate called without an exception";
  try {
    std::rethrow_exception(current);
  } catch (const std::exception& error) {
    return error.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

// The path of this executable, to find foid-worker beside it.
std::filesystem::path SelfDirectory() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path(".") : self.parent_path();
}

}  // namespace

int main(int argc, char** argv) {
  foid::server::DaemonOptions options;
  CLI::App app{"foidd: the foid daemon (optimal input design and identification of "
               "fractional-order systems), serving requests over Cyclone DDS"};
  app.add_option("--db", options.database_path, "SQLite database file (created if missing)")
      ->capture_default_str();
  app.add_option("--daemon-id", options.daemon_id,
                 "this daemon's id among several on one DDS domain (default: HOST-HASH, the host "
                 "name and a hash of the database path, stable across restarts)");
  app.add_option("--peer-discovery", options.peer_discovery_s,
                 "s a start waits for peers: the duplicate check of unfinished jobs waits this "
                 "long, and only then does the announcement list the peers seen")
      ->check(CLI::Range(0.0, 60.0))
      ->capture_default_str();
  app.add_option("--workers", options.workers, "worker processes running jobs in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  std::uint32_t domain = 0;
  auto* domain_option = app.add_option("--domain", domain,
                                       "DDS domain id (default: CYCLONEDDS_URI's, else 0)")
                            ->check(CLI::Range(0, 232));
  app.add_option("--security", options.security_folder,
                 "DDS Security identity folder (e.g. DIR/daemon from `foid security init DIR`)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--worker-executable", options.worker_executable,
                 "path of foid-worker (default: beside foidd)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a wrapper may override it
  app.add_option("--worker-memory-mib", options.worker_memory_limit_mib,
                 "address-space limit of each worker in MiB, 0 for none")
      ->capture_default_str();
  CLI::Option* runs_per_unit_option =
      app.add_option("--runs-per-unit", options.admission.runs_per_unit,
                     "Monte-Carlo runs per unit of work (experiments are split into units); "
                     "without it, exact-recursion experiments get units of at least 250000 "
                     "simulated samples")
          ->check(CLI::Range(1, 1000000))
          ->capture_default_str();
  app.add_option("--retain", options.retain_days,
                 "days a finished job is kept: older ones are pruned every 10 minutes (0: keep all)")
      ->check(CLI::Range(0.0, 36500.0))
      ->capture_default_str();
  app.add_option("--default-time-limit", options.admission.default_time_limit_s,
                 "time limit in s for jobs without limits.time_s, 0 for none")
      ->check(CLI::Range(0.0, 604800.0))
      ->capture_default_str();
  app.add_option("--http", options.http.listen,
                 "HOST:PORT to serve /metrics (Prometheus) and a read-only dashboard on, e.g. "
                 "127.0.0.1:9464 (port 0: any free one); off by default. A host that is not "
                 "loopback needs a token");
  auto* token_option = app.add_option("--http-token", options.http.token,
                                      "the token every HTTP request must carry (Authorization: "
                                      "Bearer TOKEN); 16-256 characters");
  std::string token_file;
  app.add_option("--http-token-file", token_file,
                 "a file whose first line is the HTTP token (keeps it out of the process list)")
      ->excludes(token_option);
  std::string log_format = "text";
  app.add_option("--log-format", log_format,
                 "text: one \"foidd: ...\" line per event; json: one JSON object a line "
                 "(docs/service.md, Logs)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  std::string log_file;
  app.add_option("--log-file", log_file,
                 "append the log (and the workers' lines) to this file instead of stderr; "
                 "SIGHUP reopens it, for logrotate");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  }
  // Before any thread: the workers read FOID_LOG_FORMAT, and setenv is safe only now.
  foid::server::Logger::Process().Configure("foidd", foid::server::ParseLogFormat(log_format));
  setenv("FOID_LOG_FORMAT", log_format.c_str(), /*overwrite=*/1);
  if (!log_file.empty()) {
    try {
      foid::server::OpenLogFile(log_file);
    } catch (const std::exception& error) {
      Log(LogLevel::kError, "cannot_start", std::string("cannot start: ") + error.what(),
          {{"error", error.what()}});
      return kExitCannotStart;
    }
  }
  if (*domain_option) options.domain_id = domain;
  options.admission.exact_units_by_samples = runs_per_unit_option->count() == 0;
  if (!options.daemon_id.empty()) {
    try {
      foid::server::CheckDaemonId(options.daemon_id);
    } catch (const std::exception& error) {
      Log(LogLevel::kError, "invalid_command_line", error.what(), {{"error", error.what()}});
      return 2;
    }
  }
  try {
    if (!token_file.empty()) options.http.token = foid::server::ReadHttpTokenFile(token_file);
    if (!options.http.token.empty() && options.http.listen.empty())
      throw std::invalid_argument("--http-token: needs --http HOST:PORT");
    if (!options.http.listen.empty()) foid::server::CheckHttpOptions(options.http);
  } catch (const std::exception& error) {
    Log(LogLevel::kError, "invalid_command_line", error.what(), {{"error", error.what()}});
    return 2;
  }
  if (options.worker_executable.empty())
    options.worker_executable = (SelfDirectory() / "foid-worker").string();

  // Signals go to one thread that waits for them; the handler-free design keeps everything
  // that stops the daemon out of async-signal context. Blocked before any thread starts, so
  // every thread inherits the mask. A writer to a dead worker's pipe must get EPIPE, not die.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGHUP);  // not a stop: reopens the log file
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  // The last resort: an exception that escapes a thread ends the process with a message and
  // the fatal exit code instead of "terminate called without an active exception".
  std::set_terminate([] {
    const std::string what = CurrentExceptionText();
    Log(LogLevel::kError, "fatal", "fatal: " + what, {{"error", what}});
    std::_Exit(kExitFatal);
  });

  std::optional<foid::server::Daemon> daemon;
  try {
    daemon.emplace(options);
  } catch (const foid::store::StoreError& error) {
    Log(LogLevel::kError, "cannot_start", std::string("cannot start: ") + error.what(),
        {{"error", error.what()}});
    return error.fault() == foid::store::StoreFault::kDamaged ? kExitDamagedDatabase
                                                              : kExitCannotStart;
  } catch (...) {
    const std::string what = CurrentExceptionText();
    Log(LogLevel::kError, "cannot_start", "cannot start: " + what, {{"error", what}});
    return kExitCannotStart;
  }
  // The store is open and DDS is up: what systemd's Type=notify waits for.
  foid::server::ServiceNotifier notifier;
  notifier.Ready();
  std::thread signal_waiter([&daemon, &notifier, &log_file, stop_signals] {
    for (;;) {
      int received = 0;
      sigwait(&stop_signals, &received);
      if (received == SIGHUP) {
        if (log_file.empty()) continue;
        try {
          foid::server::OpenLogFile(log_file);
          Log(LogLevel::kInfo, "log_reopened", "reopened the log file " + log_file,
              {{"path", log_file}});
        } catch (const std::exception& error) {
          // The old file (fd 2) stays in use: nothing is lost but the rotation.
          Log(LogLevel::kError, "log_reopen_failed", error.what(), {{"path", log_file}});
        }
        continue;
      }
      Log(LogLevel::kInfo, "stopping", std::string(strsignal(received)) + ", stopping",
          {{"signal", strsignal(received)}});
      notifier.Stopping();
      daemon->Stop();
      return;
    }
  });
  int code = 0;
  try {
    daemon->Serve([&notifier] { notifier.Heartbeat(); });
  } catch (...) {
    const std::string what = CurrentExceptionText();
    Log(LogLevel::kError, "fatal", "fatal: " + what, {{"error", what}});
    code = kExitFatal;
  }
  if (code != 0) {
    // The waiter still waits for a signal: send it one, so that it can be joined.
    daemon->Stop();
    pthread_kill(signal_waiter.native_handle(), SIGTERM);
  }
  signal_waiter.join();
  try {
    daemon.reset();  // stops the scheduler and closes the store
  } catch (...) {
    const std::string what = CurrentExceptionText();
    Log(LogLevel::kError, "fatal", "fatal while stopping: " + what, {{"error", what}});
    return kExitFatal;
  }
  return code;
}
