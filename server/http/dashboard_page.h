#pragma once

#include <string_view>

namespace foid::server {

/// The dashboard at / (docs/service.md "Metrics and dashboard"): the daemon's health and
/// peers and its newest jobs with state and progress, refreshed every 2 s from /api/health
/// and /api/jobs by /dashboard.js; each finished job links to its HTML report. Read-only: the
/// page has no form and the server takes no write. Data goes into the page as text nodes only
/// (textContent), never as HTML, so a job's message cannot inject markup. Problems the page
/// meets (a failed fetch, a script error, a blocked resource) are listed in #problems.
std::string_view DashboardHtml();
std::string_view DashboardScript();

/// The Content-Security-Policy of the dashboard: scripts and fetches from this origin only.
std::string_view DashboardPolicy();
/// That of a report page: no script at all, inline styles (the report's own) only.
std::string_view ReportPolicy();

}  // namespace foid::server
