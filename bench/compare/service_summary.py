#!/usr/bin/env python3
"""Reduces the output of `bench/run_service_bench.sh BUILD --json` to one JSON line for
bench/compare: ddsperf's median p50 round trips (listener 12 B, waitset 512 B), foid's health
and status p50 round trips, the whole `foid health` (wall p50, CPU) and `foid wait` commands,
and the 2-worker speed-ups (design jobs, one experiment, and the machine's own 2-process
speed-up as the ceiling).

Usage: service_summary.py SERVICE_OUTPUT.txt
"""
import json
import re
import sys


def main():
    text = open(sys.argv[1]).read()
    ddsperf = [float(v) for v in re.findall(r"median of the \d+ per-second lines: p50 ([0-9.]+)", text)]
    start = text.find("{", text.find("foid_service_bench --domain"))
    report, _ = json.JSONDecoder().raw_decode(text[start:])
    trips = report["round_trips"]
    summary = {"kind": "service",
               "ddsperf_listener_p50_us": ddsperf[0] if len(ddsperf) > 0 else None,
               "ddsperf_waitset_512B_p50_us": ddsperf[1] if len(ddsperf) > 1 else None,
               "foid_health_p50_us": trips["health"]["p50_us"],
               "foid_status_p50_us": trips["status"]["p50_us"],
               "foid_health_command_p50_ms": trips["foid_health_command"]["p50_us"] / 1e3,
               "foid_health_command_cpu_ms": trips["foid_health_command"]["mean_cpu_us"] / 1e3,
               "foid_wait_command_p50_ms": trips["foid_wait_command"]["p50_us"] / 1e3,
               "design_jobs_2_vs_1_workers": report["design_throughput"]["speed_up"]}
    if summary["ddsperf_waitset_512B_p50_us"]:
        summary["status_over_ddsperf_waitset"] = (
            summary["foid_status_p50_us"] / summary["ddsperf_waitset_512B_p50_us"])
    if "experiment" in report:
        summary["experiment_2_vs_1_workers"] = report["experiment"]["speed_up"]
        summary["machine_2_process_speed_up"] = report["experiment"]["machine_speed_up"]
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
