#!/usr/bin/env python3
"""Markdown tables of uuvsim results next to the paper's Tables 3-4 and error claims.

Usage: python3 scripts/results_table.py OUT_DIR

Reads OUT_DIR/*/*/summary.json. Prints two tables: transmissions per thrust channel (with
the ratio to the time-triggered samples) and the error figures (final_max = largest
single-axis error over the last 20 s; rms over the run), with the paper's values in the
rows marked "paper". docs/results.md holds them for the nominal runs
(`python3 scripts/results.py`, which calls render() here).
"""
import argparse
import sys

from uuvtrack_results import ERROR_FIGURES, ERROR_KEYS, error_heading, label, load_summaries, \
    sort_controllers

CHANNELS = ["u", "v", "w", "p", "q", "r"]

# Table 3 (scenario 1) and Table 4 (scenario 2) of Ju et al. 2025, EDLISMC transmissions out of
# 1000. Table 4 is cut after tau_p in our copy of the paper.
PAPER_TRIGGERS = {
    "scenario1": {"u": 296, "v": 351, "w": 370, "p": 204, "q": 362, "r": 807},
    "scenario2": {"u": 276, "v": 313, "w": 354, "p": 70},
}


def scenario_order(names):
    paper = [n for n in ("scenario1", "scenario2") if n in names]
    return paper + sorted(n for n in names if n not in paper)


def trigger_table(runs):
    lines = ["| scenario | controller | " + " | ".join(f"tau_{c}" for c in CHANNELS) + " | all six |",
             "|---|---|" + "---:|" * 7]
    for sc in scenario_order(runs):
        ctrls = runs[sc]
        n = next(iter(ctrls.values()))["samples"]
        lines.append(f"| {sc} | time-triggered | " + " | ".join(f"{n}" for _ in CHANNELS) + f" | {6 * n} |")
        if sc in PAPER_TRIGGERS:
            p = PAPER_TRIGGERS[sc]
            cells = [f"{p[c]} ({100 * p[c] / 1000:.1f} %)" if c in p else "lost" for c in CHANNELS]
            total = f"{sum(p.values())} ({100 * sum(p.values()) / 6000:.1f} %)" if len(p) == 6 else "-"
            lines.append(f"| {sc} | EDLISMC, paper | " + " | ".join(cells) + f" | {total} |")
        for c in sort_controllers(ctrls):
            s = ctrls[c]
            m = s["samples"]
            tr = s["triggers"]
            cells = [f"{tr[ch]} ({100 * tr[ch] / m:.1f} %)" for ch in CHANNELS]
            tot = sum(tr[ch] for ch in CHANNELS)
            flag = "" if s.get("status", "ok") == "ok" else " (FAILED)"
            lines.append(f"| {sc} | {label(c)}{flag} | " + " | ".join(cells) + f" | {tot} ({100 * tot / (6 * m):.1f} %) |")
    return "\n".join(lines)


def error_table(runs):
    lines = ["| scenario | controller | " + " | ".join(error_heading(f) for f in ERROR_FIGURES) + " |",
             "|---|---|" + "---:|" * len(ERROR_FIGURES)]
    for sc in scenario_order(runs):
        ctrls = runs[sc]
        # The claims come from the scenario file's `claims:` block, copied into every summary.
        p = next((s["claims"] for s in ctrls.values() if "claims" in s), None)
        if p is not None:
            lines.append(f"| {sc} | paper claim (all methods) | " + " | ".join(f"{p[k]:g}" for k in ERROR_KEYS) + " |")
        for c in sort_controllers(ctrls):
            s = ctrls[c]
            cells = []
            for k in ERROR_KEYS:
                e = s["errors"][k]
                mark = ""
                if p is not None:
                    mark = " ok" if e["final_max"] <= p[k] else " **over**"
                cells.append(f"{e['final_max']:.4f}{mark} ({e['rms']:.3f})")
            flag = "" if s.get("status", "ok") == "ok" else " (FAILED)"
            lines.append(f"| {sc} | {label(c)}{flag} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def render(runs):
    return ("Transmissions per thrust channel in 100 s (ratio to the 1000 time-triggered samples); "
            "paper: Tables 3 and 4 of Ju et al. 2025.\n\n" + trigger_table(runs) +
            "\n\nErrors: final_max = largest single-axis error over the last 20 s (rms over the whole run "
            "in brackets); paper: the levels of Sec. 5.2 that all methods are said to converge to.\n\n" +
            error_table(runs) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    args = ap.parse_args()
    runs = load_summaries(args.out_dir)
    if not runs:
        print(f"results_table.py: no */*/summary.json under {args.out_dir}", file=sys.stderr)
        return 1
    print(render(runs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
