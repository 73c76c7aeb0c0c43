#pragma once

#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

namespace foid::server {

/// docs/service.md "Logs": `text` is one "PROGRAM: message" line, as people read them;
/// `json` one object a line, for a collector: time (RFC 3339, UTC, milliseconds), level,
/// program, daemon (its id, once known), job (when the line is about one), event (a stable
/// snake_case name), message (the text line's) and fields (an object of the values in it).
enum class LogFormat { kText, kJson };
enum class LogLevel { kInfo, kWarning, kError };

/// "text" or "json"; throws std::invalid_argument naming the rule for anything else.
LogFormat ParseLogFormat(const std::string& text);

/// One line to log. `fields` is an object (null: none).
struct LogRecord {
  LogLevel level = LogLevel::kInfo;
  std::string event;
  std::string message;
  std::string job;
  nlohmann::json fields = nlohmann::json::object();
};

/// What the line says and who says it, formatted (without the newline). `unix_ms` is the time
/// in unix milliseconds. Pure: the tests read it back.
std::string FormatLogLine(LogFormat format, const std::string& program,
                          const std::string& daemon_id, long long unix_ms,
                          const LogRecord& record);

/// The process's log: every line foidd and foid-worker print goes through it, to stderr
/// (fd 2; `--log-file` puts the file there, so that the workers, which inherit fd 2, and
/// Cyclone's own messages land in it too). One process-wide instance because every part of
/// the daemon logs, from threads of its own; it is configured in main before any thread
/// starts, and each line is one write(2), so lines never interleave.
class Logger {
 public:
  static Logger& Process();

  void Configure(std::string program, LogFormat format);
  /// The daemon's id, once the store has given it (lines before it have an empty one).
  void SetDaemonId(std::string id);
  LogFormat format() const;
  void Write(const LogRecord& record);

 private:
  mutable std::mutex mutex_;
  std::string program_ = "foidd";
  LogFormat format_ = LogFormat::kText;
  std::string daemon_id_;
};

/// Logger::Process().Write of one line.
void Log(LogLevel level, std::string event, std::string message,
         nlohmann::json fields = nlohmann::json::object(), std::string job = "");

}  // namespace foid::server
