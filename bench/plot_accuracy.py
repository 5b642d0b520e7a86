#!/usr/bin/python3
"""Cost/accuracy plot of the plant integrators from bench/accuracy_study.csv (written by
build/bench/bench/accuracy_study, docs/performance.md "Accuracy study"): the largest position
or angle error of DLISMC at any sample against CVODE at rtol 1e-12 (the larger of the two, m
and rad) against the CPU time of the 100 s run, one line per integrator (points: rtol),
one panel per paper scenario; the star is sim::fastSolverOptions(). Also prints the Markdown table of the doc.

usage: /usr/bin/python3 bench/plot_accuracy.py [bench/accuracy_study.csv] [docs/accuracy.png]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BAR = 1e-6  # the accuracy bar: m and rad at every sample
CHOSEN = ("ARKODE_CASH_KARP_6_4_5", 3e-6, 3e-7)  # sim::fastSolverOptions() (src/config/scenario.hpp)


def label(r):
    if r["method"] != "erk":
        return "CVODE " + r["method"]
    return "ERK " + r["table"].replace("ARKODE_", "")


def swept(r):
    """True for the rows of the rtol sweep (atol = rtol / 10); the study adds a few rows with
    another atol, which are plotted as single points and not joined into the sweep's line."""
    return math.isclose(float(r["atol"]), float(r["rtol"]) / 10, rel_tol=1e-9)


def chosen(r):
    return (r["table"] == CHOSEN[0] and math.isclose(float(r["rtol"]), CHOSEN[1], rel_tol=1e-9)
            and math.isclose(float(r["atol"]), CHOSEN[2], rel_tol=1e-9))


def worst(r):
    return max(float(r["err_position_m"]), float(r["err_angle_rad"]))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "accuracy_study.csv")
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.normpath(
        os.path.join(here, "..", "docs", "accuracy.png"))
    rows = list(csv.DictReader(open(src)))
    scenarios = sorted({r["scenario"] for r in rows})
    fig, axes = plt.subplots(1, len(scenarios), figsize=(6.2 * len(scenarios), 4.8), sharey=True)
    for ax, sc in zip(axes, scenarios):
        series, extra = {}, []
        for r in rows:
            if r["scenario"] == sc:
                (series.setdefault(label(r), []) if swept(r) else extra).append(r)
        for name, rs in series.items():
            rs.sort(key=lambda r: -float(r["rtol"]))  # a line from loose to tight
            style = "s--" if name.startswith("CVODE") else "o-"
            ax.loglog([float(r["cpu_ms"]) for r in rs], [worst(r) for r in rs], style,
                      label=name, markersize=4)
        if extra:
            ax.loglog([float(r["cpu_ms"]) for r in extra], [worst(r) for r in extra], "kx",
                      markersize=5, label="ERK, atol other than rtol / 10")
        ax.axhline(BAR, color="k", linewidth=0.8, linestyle=":")
        for r in rows:  # the default of uuvsim montecarlo (sim::fastSolverOptions)
            if r["scenario"] == sc and chosen(r):
                ax.plot([float(r["cpu_ms"])], [worst(r)], "k*", markersize=12, zorder=5)
                ax.annotate("fast default", (float(r["cpu_ms"]), worst(r)),
                            textcoords="offset points", xytext=(6, -12), fontsize=8)
        ax.set_title(f"{sc}: DLISMC, 100 s")
        ax.set_xlabel("CPU time of the 100 s run [ms]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("largest position / angle error at any sample [m, rad]")
    axes[-1].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"written {png}", file=sys.stderr)
    print("| scenario | integrator | rtol | atol | steps | RHS evals | CPU ms | "
          "max error m | max error rad | within 1e-6 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        ok = float(r["err_position_m"]) < BAR and float(r["err_angle_rad"]) < BAR
        print(f"| {r['scenario']} | {label(r)} | {r['rtol']} | {r['atol']} | {r['steps']} | "
              f"{r['rhs_evals']} | {float(r['cpu_ms']):.1f} | {float(r['err_position_m']):.2g} | "
              f"{float(r['err_angle_rad']):.2g} | {'yes' if ok else 'no'} |")


if __name__ == "__main__":
    main()
