#!/usr/bin/env python3
"""Markdown table of Monte-Carlo success rates from `uuvsim montecarlo` (or `merge`) summaries.

    python3 scripts/montecarlo_table.py MC.json...

Prints the table. docs/results.md holds it for the stored 1000-run documents
(`python3 scripts/results.py`, which calls table() here).
"""
import argparse
import sys

from uuvtrack_results import CONTROLLERS, label, read_json


class IncompleteSummary(Exception):
    """A Monte-Carlo document whose summary does not cover every run (shards not merged)."""


def table(docs):
    """The table of the uuvsim Monte-Carlo documents `docs` (parsed JSON), one row each."""
    first = docs[0]["config"]
    lines = [
        f"Success rate (every error claim of the scenario met, as final_max) over "
        f"{first['runs']} runs, seed {first['seed']}: plant parameters x U[{1 - first['param_spread']:g}, "
        f"{1 + first['param_spread']:g}], disturbances x{first['disturbance_scale'][0]:g} to "
        f"x{first['disturbance_scale'][1]:g}, noise sigma {first['noise_sigma_eta']} (eta) and "
        f"{first['noise_sigma_nu']} (nu). In brackets: the median of the run's trigger total "
        f"(of 6000) and the 95th percentile of the angle error [rad].",
        "",
        "| scenario | " + " | ".join(label(c) for c in CONTROLLERS) + " |",
        "|---|" + "---:|" * len(CONTROLLERS),
    ]
    for d in docs:
        if not d["summary"].get("complete", False):
            raise IncompleteSummary(f"{d['config']['scenario']}: summary is not complete (merge all shards)")
        cells = []
        for key in CONTROLLERS:
            c = d["summary"]["controllers"].get(key)
            if c is None:
                cells.append("-")
                continue
            cells.append(f"{100 * c['success_rate']:.1f} % ({c['triggers']['p50']:.0f}, "
                         f"{c['final_max']['angle_rad']['p95']:.4f})")
        lines.append(f"| {d['config']['scenario']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("summaries", nargs="+")
    args = ap.parse_args()
    try:
        print(table([read_json(p) for p in args.summaries]))
    except (OSError, ValueError, KeyError, IncompleteSummary) as e:
        sys.exit(f"montecarlo_table.py: {e}")


if __name__ == "__main__":
    main()
