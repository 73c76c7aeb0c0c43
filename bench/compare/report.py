#!/usr/bin/env python3
"""bench/compare's report: the table on stdout, results.md and results_design.svg in OUT_DIR.

results.md is also the hand-written performance page: the report replaces only what follows
its MARKER line (all of it when the file has none) and keeps the text above it.

Usage: report.py RESULTS.jsonl OUT_DIR   (run.sh calls it; RESULTS.jsonl is what run.sh wrote)
Growth exponents: the least-squares slope of log(time) against log(m) over the measured m.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

MARKER = "<!-- Everything below this line is written by bench/compare/report.py: edit above it. -->"


def slope(points):
    """Least-squares slope of log y against log x."""
    points = [(math.log(x), math.log(y)) for x, y in points if y > 0]
    if len(points) < 2:
        return float("nan")
    mx = sum(x for x, _ in points) / len(points)
    my = sum(y for _, y in points) / len(points)
    sxx = sum((x - mx) ** 2 for x, _ in points)
    return sum((x - mx) * (y - my) for x, y in points) / sxx if sxx else float("nan")


def ms(seconds):
    return f"{seconds * 1e3:.3g} ms" if seconds >= 1e-3 else f"{seconds * 1e6:.3g} µs"


def design_section(rows):
    lines = ["### Design SDP: foid against cvxopt on the identical program", "",
             "The paper's α = 1 model, b free, λ0 = 0.1; δ = 1 (A, D, E) or the application set "
             "(min-power, γ = 100, 95 %, N = 500); robust16: that min-power design for the α = 0.9 "
             "model robust over 16 scenarios α ∈ [0.85, 0.95] (examples/design_robust_alpha_0.9.json "
             "with 16 scenarios). foid_compare_probe writes foid's SDP; cvxopt "
             "(`solvers.sdp`, abstol 1e-10, reltol 1e-9, feastol 1e-9) solves that same program. "
             "CPU time per solve; *design* is foid's DesignInput end to end (default path: CSDP, "
             "one attempt when it is accepted; FIM basis excluded: it is listed apart); *CSDP, every "
             "row on the Gram block* is CSDP given the program as built "
             "(`reduce_block_coupling` off: core/sdp/coupling_reduction.h), in the same run.", "",
             "| objective | m | constraints | basis | SDP build | foid design (CSDP, the default) | DSDP solve "
             "| CSDP solve | CSDP, every row on the Gram block | cvxopt | cvxopt / foid design "
             "| cvxopt / CSDP | optimum rel. diff. |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    table = []
    for r in rows:
        f, c = r["foid"], r["cvxopt"]
        optimum = f["dsdp"]["optimum"]
        unreduced = f.get("csdp_unreduced")
        diff = max(abs(f[k]["optimum"] - c["optimum"])
                   for k in ("dsdp", "csdp", "csdp_unreduced") if k in f) / max(
            abs(c["optimum"]), 1e-300)
        design_ratio = c["cpu_s"] / f["design"]["cpu_s"]
        csdp_ratio = c["cpu_s"] / f["csdp"]["cpu_s"]
        table.append((f["objective"], f["m"], design_ratio, csdp_ratio, diff))
        lines.append(
            f"| {f['objective']} | {f['m']} | {f['constraints']} | {ms(f['basis']['cpu_s'])} "
            f"| {ms(f['build']['cpu_s'])} | {ms(f['design']['cpu_s'])} "
            f"| {ms(f['dsdp']['cpu_s'])} ({f['dsdp']['iterations']} it.) "
            f"| {ms(f['csdp']['cpu_s'])} ({f['csdp']['iterations']} it.) "
            + (f"| {ms(unreduced['cpu_s'])} ({unreduced['iterations']} it.) " if unreduced else "| — ")
            + f"| {ms(c['cpu_s'])} ({c['iterations']} it., {c['status']}) "
            f"| {design_ratio:.2f}× | {csdp_ratio:.2f}× | {diff:.1e} |")
    return lines, table


def growth(rows):
    series = {}
    for r in rows:
        f, c = r["foid"], r["cvxopt"]
        for name, seconds in (("foid design (CSDP)", f["design"]["cpu_s"]),
                              ("CSDP solve", f["csdp"]["cpu_s"]), ("cvxopt", c["cpu_s"])):
            series.setdefault((f["objective"], name), []).append((f["m"], seconds))
    return series


def plot(series, out_dir):
    svg = os.path.join(out_dir, "results_design.svg")
    with tempfile.TemporaryDirectory() as scratch:
        commands = []
        for index, ((objective, name), points) in enumerate(sorted(series.items())):
            path = os.path.join(scratch, f"s{index}.dat")
            with open(path, "w") as stream:
                for m, seconds in points:
                    stream.write(f"{m} {seconds}\n")
            title = f"{objective}, {name}: m^{{{slope(points):.2f}}}"
            commands.append(f"'{path}' using 1:2 with linespoints title \"{title}\"")
        script = "\n".join([
            "set terminal svg size 900,600 dynamic enhanced font 'sans,11'",
            f"set output '{svg}'",
            "set logscale xy", "set xlabel 'FIR length m'", "set ylabel 'CPU time per solve (s)'",
            "set title 'Design SDP: foid against cvxopt on the identical program "
            "(fitted growth exponents in the key)'",
            "set key outside right", "set grid",
            "plot " + ", ".join(commands)])
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return svg


def main():
    path, out_dir = sys.argv[1], sys.argv[2]
    records = [json.loads(line) for line in open(path) if line.strip()]
    kinds = {}
    for record in records:
        kinds.setdefault(record["kind"], []).append(record)
    machine, end = kinds["machine"][0], kinds.get("machine_end", [{}])[0]
    md = ["## bench/compare: the last run", "",
          f"`bash bench/compare/run.sh{' --quick' if machine['quick'] else ''}` on "
          f"{machine['date']}, {machine['cores']} cores, load average {machine['load_start']} "
          f"at the start and {end.get('load_end', '?')} at the end (the machine is shared: "
          "absolute times are noisy, the ratios measured side by side are the result). "
          "CPU time (user + system) unless marked wall; OPENBLAS_NUM_THREADS=1 on both sides.", ""]
    lines, table = design_section(kinds.get("design", []))
    md += lines
    series = growth(kinds.get("design", []))
    md += ["", "Growth exponents (slope of log time against log m):", ""]
    md += [f"- {objective}, {name}: m^{slope(points):.2f}" for (objective, name), points
           in sorted(series.items())]
    md += ["", "![time against m](results_design.svg)", ""]

    processes = {p["label"]: p for p in kinds.get("process", [])}
    md += ["### Table 1 (α = 0.9, 3 designs + 3 × 100 Monte-Carlo runs), whole process", "",
           "| process | CPU | wall | peak RSS |", "|---|---|---|---|"]
    for label, p in processes.items():
        md.append(f"| {label} | {p['cpu_s']:.3f} s | {p['wall_s']:.2f} s | "
                  f"{p['max_rss_kb'] / 1024:.0f} MiB |")
    numpy = processes.get("numpy/scipy pipeline")
    for method in ("exact", "cvode"):
        p = processes.get(f"foid run, {method}")
        if numpy and p:
            md.append(f"\nnumpy/scipy pipeline / foid run ({method}): "
                      f"{numpy['cpu_s'] / p['cpu_s']:.1f}× CPU, {numpy['wall_s'] / p['wall_s']:.1f}× wall")
    if kinds.get("table1_mape"):
        t = kinds["table1_mape"][0]["numpy"]
        md += ["", f"numpy/scipy pipeline's own loop: {t['pipeline_cpu_s']:.3f} s CPU. "
               "MAPE (%) per free parameter, numpy beside foid (different random streams: "
               "agreement is statistical):", ""]
        for row in t["table"]:
            md.append(f"- δ = {row['power_bound']:g}: numpy "
                      + ", ".join(f"{v:.2f}" for v in row["mape"]) + "; foid "
                      + ", ".join(f"{v:.2f}" for v in row["foid_mape"]))

    md += ["", "### One Monte-Carlo run (500 samples, 2 free parameters)", "",
           "| method | per run in a block of 25 (as jobs run them) | a run alone | CVODE steps "
           "| max \\|y − y_exact\\| / max \\|y_exact\\| |", "|---|---|---|---|---|"]
    runs = {r["foid"]["method"]: r["foid"] for r in kinds.get("run", [])}
    for method, r in runs.items():
        md.append(f"| {method} | {ms(r['run']['cpu_s'])} | {ms(r['single_run']['cpu_s'])} "
                  f"| {r['cvode_steps']} | {r['relative_error_vs_exact']:.1e} |")
    if "exact" in runs and "cvode" in runs:
        md.append(f"\nCVODE / exact recursion: "
                  f"{runs['cvode']['run']['cpu_s'] / runs['exact']['run']['cpu_s']:.0f}× per run")

    if kinds.get("service"):
        s = kinds["service"][0]
        md += ["", "### Service (bench/run_service_bench.sh)", ""]
        md += [f"- {key}: {value}" for key, value in s.items() if key != "kind"]

    text = "\n".join(md) + "\n"
    if series:
        plot(series, out_dir)
    results = os.path.join(out_dir, "results.md")
    kept = ""
    if os.path.exists(results):
        with open(results) as stream:
            previous = stream.read()
        if MARKER in previous:
            kept = previous[:previous.index(MARKER)]
    with open(results, "w") as stream:
        stream.write(kept + MARKER + "\n\n" + text)
    print(text)


if __name__ == "__main__":
    main()
