#include "server/http/dashboard_page.h"

namespace foid::server {

std::string_view DashboardHtml() {
  return R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>foidd</title>
<link rel="icon" href="data:,">
<style>
body{font-family:sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em}th,td{border:1px solid #ccc;padding:0.25em 0.6em;text-align:left}
th{background:#f3f3f3}.state-done{color:#070}.state-failed{color:#b00}.state-running{color:#05a}
.bar{display:inline-block;width:120px;height:0.8em;background:#eee;vertical-align:middle;margin-right:0.4em}
.bar span{display:block;height:100%;background:#4a8}#problems{color:#b00}#updated{color:#777}
</style>
<script src="/dashboard.js" defer></script>
</head>
<body>
<h1>foidd <span id="daemon"></span></h1>
<p id="updated">loading…</p>
<h2>Health</h2>
<table id="health"><tbody></tbody></table>
<h2>Peers</h2>
<table id="peers"><thead><tr><th>daemon</th><th>host</th><th>workers</th><th>queued</th><th>running</th><th>version</th></tr></thead><tbody></tbody></table>
<h2>Jobs</h2>
<table id="jobs"><thead><tr><th>job</th><th>kind</th><th>state</th><th>progress</th><th>message</th><th>created (UTC)</th><th>report</th></tr></thead><tbody></tbody></table>
<pre id="problems"></pre>
</body>
</html>
)html";
}

std::string_view DashboardScript() {
  return R"js('use strict';
(function () {
  const problems = [];
  function problem(text) {
    problems.push(String(text));
    document.getElementById('problems').textContent = problems.join('\n');
  }
  window.addEventListener('error', function (e) {
    problem(e.message || ('cannot load ' + (e.target && (e.target.src || e.target.href))));
  }, true);
  document.addEventListener('securitypolicyviolation', function (e) {
    problem('blocked by the content security policy: ' + e.blockedURI);
  });
  function cell(row, text, className) {
    const td = document.createElement('td');
    td.textContent = text === null || text === undefined ? '' : String(text);
    if (className) td.className = className;
    row.appendChild(td);
    return td;
  }
  function utc(seconds) {
    return seconds === null ? '' : new Date(seconds * 1000).toISOString().replace('T', ' ').slice(0, 19);
  }
  function fill(table, rows) {
    const body = document.querySelector('#' + table + ' tbody');
    body.replaceChildren.apply(body, rows);
  }
  function showHealth(health) {
    document.getElementById('daemon').textContent = health.daemon.id;
    const lines = [
      ['daemon', health.daemon.id + ' on ' + health.daemon.host + ' (pid ' + health.daemon.pid + ')'],
      ['version', health.daemon.version],
      ['database', health.daemon.database],
      ['up since', utc(health.daemon.started_at) + ' UTC (' + Math.round(health.daemon.uptime_s) + ' s)'],
      ['workers', health.workers.busy + ' busy of ' + health.workers.total],
      ['jobs', Object.keys(health.jobs).map(function (k) { return health.jobs[k] + ' ' + k; }).join(', ')]];
    fill('health', lines.map(function (line) {
      const row = document.createElement('tr');
      const th = document.createElement('th');
      th.textContent = line[0];
      row.appendChild(th);
      cell(row, line[1]);
      return row;
    }));
    fill('peers', health.peers.map(function (peer) {
      const row = document.createElement('tr');
      [peer.id, peer.host, peer.workers, peer.queue_length, peer.running, peer.version]
          .forEach(function (value) { cell(row, value); });
      return row;
    }));
  }
  function showJobs(page) {
    fill('jobs', page.jobs.map(function (job) {
      const row = document.createElement('tr');
      row.id = 'job-' + job.job;
      cell(row, job.job);
      cell(row, job.kind);
      cell(row, job.state, 'state-' + job.state);
      const progress = cell(row, '');
      const bar = document.createElement('span');
      bar.className = 'bar';
      const fillBar = document.createElement('span');
      fillBar.style.width = Math.round(100 * job.progress) + '%';
      bar.appendChild(fillBar);
      progress.appendChild(bar);
      progress.appendChild(document.createTextNode(job.units.done + '/' + job.units.total + ' units'));
      cell(row, job.error ? job.error : job.message);
      cell(row, utc(job.created_at));
      const report = cell(row, '');
      if (job.report) {
        const link = document.createElement('a');
        link.href = job.report;
        link.textContent = 'report';
        report.appendChild(link);
      }
      return row;
    }));
  }
  function get(path) {
    return fetch(path, {credentials: 'same-origin', cache: 'no-store'}).then(function (response) {
      if (!response.ok) throw new Error(path + ': HTTP ' + response.status);
      return response.json();
    });
  }
  function refresh() {
    Promise.all([get('/api/health'), get('/api/jobs')]).then(function (answers) {
      showHealth(answers[0]);
      showJobs(answers[1]);
      document.getElementById('updated').textContent =
          answers[1].jobs.length + ' of ' + answers[1].total + ' jobs, updated ' + new Date().toISOString();
      document.body.dataset.loaded = 'true';
    }).catch(problem).finally(function () { window.setTimeout(refresh, 2000); });
  }
  refresh();
})();
)js";
}

std::string_view DashboardPolicy() {
  return "default-src 'none'; script-src 'self'; connect-src 'self'; style-src 'unsafe-inline'; "
         "img-src data:; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";
}

std::string_view ReportPolicy() {
  return "default-src 'none'; style-src 'unsafe-inline'; img-src data:; base-uri 'none'; "
         "form-action 'none'; frame-ancestors 'none'";
}

}  // namespace foid::server
