#include "server/http/http_front.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "client/plot/plot_input.h"
#include "client/report/html_report.h"
#include "core/invalid_argument.h"
#include "server/http/dashboard_page.h"
#include "server/http/guarded_server.h"
#include "server/http/report_cache.h"
#include "server/http/request_guard.h"
#include "server/metrics/metrics_exposition.h"
#include "server/metrics/prometheus_text.h"
#include "server/store/job_state.h"
#include "server/store/job_store.h"

namespace foid::server {
namespace {

using nlohmann::json;

// Threads answering HTTP, and connections that may wait for one (guarded_server.h): a
// dashboard and a scraper need no more, and each connection is bounded in time.
constexpr std::size_t kHttpThreads = 2;
constexpr std::size_t kHttpWaitingConnections = 16;
// The largest result a report is drawn of here; larger ones: `foid report JOB` on a client.
constexpr std::int64_t kMaxReportResultBytes = 32 << 20;
constexpr int kDefaultJobsListed = 50, kMaxJobsListed = 500;

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::int64_t FileBytes(const std::string& path) {
  std::error_code error;
  const auto bytes = std::filesystem::file_size(path, error);
  return error ? 0 : static_cast<std::int64_t>(bytes);
}

json OptionalSeconds(const std::optional<double>& seconds) {
  return seconds ? json(*seconds) : json(nullptr);
}

// "field: rule" of a stored error document, or "".
std::string ErrorText(const std::string& error_json) {
  if (error_json.empty()) return "";
  const json error = json::parse(error_json, nullptr, /*allow_exceptions=*/false);
  if (!error.is_object()) return error_json;
  return error.value("field", "") + ": " + error.value("rule", "");
}

json JobRow(const store::JobRecord& job) {
  return {{"job", job.id},
          {"kind", ToString(job.kind)},
          {"state", store::ToString(job.state)},
          {"progress", job.progress},
          {"message", job.message},
          {"error", ErrorText(job.error_json)},
          {"created_at", job.created_at},
          {"started_at", OptionalSeconds(job.started_at)},
          {"finished_at", OptionalSeconds(job.finished_at)},
          {"units", {{"total", job.units_total}, {"done", job.units_done}}},
          {"report", job.state == store::JobState::kDone ? json("/jobs/" + job.id + "/report")
                                                         : json(nullptr)}};
}

json CountsJson(const store::StateCounts& counts) {
  return {{"queued", counts.queued},
          {"running", counts.running},
          {"done", counts.done},
          {"failed", counts.failed},
          {"cancelled", counts.cancelled}};
}

void Refuse(httplib::Response& response, int status, const std::string& reason) {
  response.status = status;
  response.set_header("Connection", "close");
  response.set_content(reason + "\n", "text/plain; charset=utf-8");
}

}  // namespace

struct HttpFront::Impl {
  Impl(const HttpOptions& options, HttpSources sources_in)
      : address(CheckHttpOptions(options)),
        token(options.token),
        sources(std::move(sources_in)),
        store(store::JobStore::OpenReadOnly(sources.database_path)) {
    server.new_task_queue = [] {
      return new BoundedThreadPool(kHttpThreads, kHttpWaitingConnections);
    };
    server.set_keep_alive_max_count(1);
    server.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
      std::optional<std::string> authorization;
      if (request.has_header("Authorization")) authorization = request.get_header_value("Authorization");
      const bool has_body =
          request.has_header("Transfer-Encoding") ||
          (request.has_header("Content-Length") && request.get_header_value("Content-Length") != "0");
      const std::optional<HttpRefusal> refusal =
          RefuseHttpRequest({request.method, authorization, has_body}, token);
      if (!refusal) return httplib::Server::HandlerResponse::Unhandled;
      Refuse(response, refusal->status, refusal->reason);
      if (refusal->status == 401) {
        response.set_header("WWW-Authenticate", "Bearer realm=\"foidd\"");
        response.headers.emplace("WWW-Authenticate", "Basic realm=\"foidd\", charset=\"UTF-8\"");
      }
      if (refusal->status == 405) response.set_header("Allow", "GET, HEAD");
      return httplib::Server::HandlerResponse::Handled;
    });
    server.set_exception_handler(
        [](const httplib::Request&, httplib::Response& response, std::exception_ptr) {
          Refuse(response, 500, "foidd could not answer this request");
        });
    server.set_error_handler([](const httplib::Request&, httplib::Response& response) {
      if (!response.body.empty()) return;
      response.set_content(response.status == 404 ? "no such page on foidd\n" : "refused\n",
                           "text/plain; charset=utf-8");
    });
    server.set_post_routing_handler([](const httplib::Request&, httplib::Response& response) {
      response.set_header("X-Content-Type-Options", "nosniff");
      response.set_header("Cache-Control", "no-store");
    });
    Routes();
    port = address.port == 0 ? server.bind_to_any_port(address.host)
                             : (server.bind_to_port(address.host, address.port) ? address.port : -1);
    if (port < 0)
      throw std::runtime_error("--http " + options.listen + ": cannot listen on that address");
    listener = std::thread([this] {
      server.listen_after_bind();
      listen_returned.store(true);
    });
    // stop() only stops a server that is running: wait until it is (or failed), so that the
    // destructor can never miss it.
    while (!server.is_running() && !listen_returned.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  ~Impl() {
    server.BeginStop();
    server.stop();
    if (listener.joinable()) listener.join();
  }

  void Routes() {
    server.Get("/", [](const httplib::Request&, httplib::Response& response) {
      response.set_header("Content-Security-Policy", std::string(DashboardPolicy()));
      response.set_content(std::string(DashboardHtml()), "text/html; charset=utf-8");
    });
    server.Get("/dashboard.js", [](const httplib::Request&, httplib::Response& response) {
      response.set_content(std::string(DashboardScript()), "text/javascript; charset=utf-8");
    });
    server.Get("/metrics", [this](const httplib::Request&, httplib::Response& response) {
      response.set_content(Metrics(), std::string(PrometheusText::kContentType).c_str());
    });
    server.Get("/api/health", [this](const httplib::Request&, httplib::Response& response) {
      response.set_content(Health().dump(), "application/json");
    });
    server.Get("/api/jobs", [this](const httplib::Request& request, httplib::Response& response) {
      try {
        response.set_content(Jobs(request).dump(), "application/json");
      } catch (const InvalidArgument& error) {
        Refuse(response, 400, error.field() + ": " + error.rule());
      }
    });
    server.Get(R"(/jobs/([0-9a-f]{16})/report)",
               [this](const httplib::Request& request, httplib::Response& response) {
                 Report(request.matches[1].str(), response);
               });
  }

  std::string Metrics() {
    // The jobs ended since the last scrape are timed from the store's times; the rest of the
    // counts were kept as things happened.
    const std::vector<std::string> ended = sources.metrics->TakeEndedJobs();
    DaemonGauges gauges;
    {
      std::lock_guard lock(store_mutex);
      for (const std::string& job_id : ended) {
        const std::optional<store::JobRecord> job = store.jobs().FindStatus(job_id);
        if (job && job->started_at && job->finished_at)
          sources.metrics->JobDuration(store::ToString(job->state),
                                       *job->finished_at - *job->started_at);
      }
      gauges.jobs = store.jobs().Counts();
    }
    gauges.workers = sources.workers();
    gauges.busy_workers = sources.busy_workers();
    gauges.peers = static_cast<int>(sources.peers().size());
    gauges.database_bytes = FileBytes(sources.database_path);
    gauges.wal_bytes = FileBytes(sources.database_path + "-wal");
    gauges.uptime_s = UnixNow() - sources.started_at;
    return ExposeMetrics(sources.metrics->Read(), gauges);
  }

  json Health() {
    store::StateCounts counts;
    {
      std::lock_guard lock(store_mutex);
      counts = store.jobs().Counts();
    }
    json peers = json::array();
    for (const transport::DaemonAnnouncementMessage& peer : sources.peers())
      peers.push_back({{"id", peer.id},
                       {"host", peer.host},
                       {"workers", peer.workers},
                       {"queue_length", peer.queue_length},
                       {"running", peer.running},
                       {"version", peer.version}});
    const double now = UnixNow();
    return {{"daemon",
             {{"id", sources.daemon_id},
              {"host", sources.host},
              {"pid", static_cast<long>(getpid())},
              {"version", sources.version},
              {"database", sources.database_path},
              {"started_at", sources.started_at},
              {"uptime_s", now - sources.started_at}}},
            {"workers", {{"total", sources.workers()}, {"busy", sources.busy_workers()}}},
            {"jobs", CountsJson(counts)},
            {"peers", peers}};
  }

  json Jobs(const httplib::Request& request) {
    store::JobFilter filter{.include_parts = false, .limit = kDefaultJobsListed};
    if (request.has_param("limit")) {
      const std::string text = request.get_param_value("limit");
      int limit = -1;
      try {
        limit = std::stoi(text);
      } catch (const std::exception&) {
      }
      Require(limit >= 1 && limit <= kMaxJobsListed && text.size() <= 3, "limit",
              "must be 1-" + std::to_string(kMaxJobsListed));
      filter.limit = limit;
    }
    if (request.has_param("state")) {
      filter.state = store::JobStateFromString(request.get_param_value("state"));
      Require(filter.state.has_value(), "state",
              "must be queued, running, done, failed or cancelled");
    }
    std::lock_guard lock(store_mutex);
    json rows = json::array();
    for (const store::JobRecord& job : store.jobs().Query(filter)) rows.push_back(JobRow(job));
    return {{"jobs", rows}, {"total", store.jobs().Count(filter)}, {"counts", CountsJson(store.jobs().Counts())}};
  }

  void Report(const std::string& job_id, httplib::Response& response) {
    std::optional<store::JobRecord> job;
    {
      std::lock_guard lock(store_mutex);
      job = store.jobs().FindStatus(job_id);
      if (!job) return Refuse(response, 404, "no job has the id " + job_id);
      if (job->state != store::JobState::kDone)
        return Refuse(response, 409, "job " + job_id + " is " + store::ToString(job->state) +
                                         ": only a job that is done has a report");
      if (store.documents().ResultBytes(job_id) > kMaxReportResultBytes)
        return Refuse(response, 413, "the result of job " + job_id +
                                         " is too large to draw here: run `foid report " +
                                         job_id + " --out FILE` on a client");
    }
    try {
      const std::string html = reports.Get(job_id, [&] {
        std::string result;
        {
          std::lock_guard lock(store_mutex);
          const std::optional<store::JobRecord> full = store.jobs().Find(job_id);
          if (full) result = full->result_json;
        }
        const JobResult job = JobResultFromJson(json::parse(result));
        return client::HtmlReport(job, client::ReadPlotInput(job));
      });
      response.set_header("Content-Security-Policy", std::string(ReportPolicy()));
      response.set_content(html, "text/html; charset=utf-8");
    } catch (const std::exception& error) {
      Refuse(response, 500, std::string("the report could not be drawn: ") + error.what());
    }
  }

  ListenAddress address;
  std::string token;
  HttpSources sources;
  std::mutex store_mutex;
  store::JobStore store;  // read-only, this front's own connection; guarded by store_mutex
  ReportCache reports;
  GuardedHttpServer server;
  int port = -1;
  std::atomic<bool> listen_returned{false};
  std::thread listener;
};

HttpFront::HttpFront(const HttpOptions& options, HttpSources sources)
    : impl_(std::make_unique<Impl>(options, std::move(sources))) {}

HttpFront::~HttpFront() = default;

int HttpFront::port() const { return impl_->port; }

std::string HttpFront::url() const {
  const std::string& host = impl_->address.host;
  return "http://" + (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
         std::to_string(impl_->port) + "/";
}

}  // namespace foid::server
