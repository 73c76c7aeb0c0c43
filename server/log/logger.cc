#include "server/log/logger.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <stdexcept>

namespace foid::server {
namespace {

const char* LevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarning: return "warning";
    case LogLevel::kError: return "error";
  }
  return "error";
}

// RFC 3339 in UTC with milliseconds: "2026-12-24T22:31:07.125Z".
std::string Rfc3339(long long unix_ms) {
  const std::time_t seconds = static_cast<std::time_t>(unix_ms / 1000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[64];  // room for any int the fields could hold
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(unix_ms % 1000));
  return text;
}

// The whole line in one write: with O_APPEND (a log file) the kernel appends it at once.
void WriteAll(const std::string& line) {
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t step = write(STDERR_FILENO, line.data() + written, line.size() - written);
    if (step < 0 && errno == EINTR) continue;
    if (step <= 0) return;  // nowhere to log to: the line is lost, the daemon goes on
    written += static_cast<std::size_t>(step);
  }
}

}  // namespace

LogFormat ParseLogFormat(const std::string& text) {
  if (text == "text") return LogFormat::kText;
  if (text == "json") return LogFormat::kJson;
  throw std::invalid_argument("--log-format: must be text or json (got \"" + text + "\")");
}

std::string FormatLogLine(LogFormat format, const std::string& program,
                          const std::string& daemon_id, long long unix_ms,
                          const LogRecord& record) {
  if (format == LogFormat::kText) return program + ": " + record.message;
  nlohmann::json line = {{"time", Rfc3339(unix_ms)},
                         {"level", LevelName(record.level)},
                         {"program", program},
                         {"daemon", daemon_id},
                         {"event", record.event},
                         {"message", record.message},
                         {"fields", record.fields.is_object() ? record.fields
                                                              : nlohmann::json::object()}};
  if (!record.job.empty()) line["job"] = record.job;
  // A message may quote bytes a client sent: ill-formed UTF-8 is replaced, never thrown.
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

Logger& Logger::Process() {
  static Logger logger;
  return logger;
}

void Logger::Configure(std::string program, LogFormat format) {
  std::lock_guard lock(mutex_);
  program_ = std::move(program);
  format_ = format;
}

void Logger::SetDaemonId(std::string id) {
  std::lock_guard lock(mutex_);
  daemon_id_ = std::move(id);
}

LogFormat Logger::format() const {
  std::lock_guard lock(mutex_);
  return format_;
}

void Logger::Write(const LogRecord& record) {
  const long long unix_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count();
  std::string line;
  {
    std::lock_guard lock(mutex_);
    line = FormatLogLine(format_, program_, daemon_id_, unix_ms, record) + "\n";
  }
  WriteAll(line);
}

void Log(LogLevel level, std::string event, std::string message, nlohmann::json fields,
         std::string job) {
  Logger::Process().Write(
      LogRecord{level, std::move(event), std::move(message), std::move(job), std::move(fields)});
}

}  // namespace foid::server
