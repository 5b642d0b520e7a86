#!/usr/bin/env python3
"""Updates sent against success rate for each trigger policy over a sweep of its parameter.

For both paper scenarios and each point of the sweep below, EDLISMC runs the Monte-Carlo set
of docs/results.md (uuvtrack.sim.montecarlo, as `uuvsim montecarlo`: its default
perturbations, seed 1) and the nominal scenario (uuvtrack.sim.run); DLISMC's Monte-Carlo
success rate is the time-triggered reference. The scenario variants are the scenario's
Scenario.to_dict() (the dump of `uuvsim dump --json`) with controllers.edlismc.trigger
changed, so the rest of the configuration is the library's. Everything runs in-process,
through the Python module uuvtrack.

Usage (PYTHONPATH at the module of a build with UUVTRACK_BUILD_PYTHON=ON, the interpreter it
was built for, as python/tests and ctest run it):
    PYTHONPATH=build/default/python /usr/bin/python3 scripts/trigger_pareto.py [--runs 200]
        [--data docs/results/trigger_pareto.json] [--png docs/results/trigger_pareto.png]
        [-- extra montecarlo options, as `uuvsim montecarlo` spells them: --param-spread 0.1]

Writes the data (--data, with the command and the machine), prints the Markdown table and
draws the figure (matplotlib; re-run under /usr/bin/python3 if needed). docs/results.md
holds the table of the stored data: `python3 scripts/results.py --pareto` runs this sweep
and re-assembles it, `python3 scripts/results.py` re-assembles it from the stored data.
The figure alone, from written data: --plot-only PNG --from DATA (no module needed, nor
for table(), which results.py calls on the stored data).
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from uuvtrack_results import PAPER_SCENARIOS, ROOT, claims_missed, controller_kind, error_keys, \
    machine, montecarlo_keywords, run_summary, scenario_dict, scenario_channel_samples, summary_claims, \
    summary_final_max, uuvtrack_module, write_json  # noqa: E402

SCENARIOS = PAPER_SCENARIOS
# The controller swept (its trigger) and the time-triggered reference.
SWEPT, REFERENCE = "edlismc", "dlismc"
# The channel samples (samples x six channels) of each scenario when a data file does not say
# (written before the `channel_samples` entry; the paper scenarios' 1000 samples). New data
# carry them from the scenario (uuvtrack_results.scenario_channel_samples).
STORED_SAMPLES = 6000

# (label, policy section, scale of the default xi), around the library's default gains and
# thresholds. Every point names the whole rule, so that the default's own policy does not
# leak into the others; `limit` is policy.event_at_limit (docs/equations.md T-5).
def _policy(kind, limit=True, **extra):
    return dict({"kind": kind, "event_at_limit": limit}, **extra)


# The label of the sweep's paper point (the static rule without limit events), drawn apart.
PAPER_POINT = "static (paper)"
SWEEP = (
    [(PAPER_POINT, _policy("static", False), 1.0)]
    + [("static", _policy("static"), s) for s in (0.5, 1.0, 1.5, 2.0)]
    + [("dynamic", _policy("dynamic", theta=t, **{"lambda": 0.5}), 1.0) for t in (0.5, 1.0, 2.0)]
    + [("filtered", _policy("filtered", filter_time_constant=tc), 1.0) for tc in (0.05, 0.1, 0.2)]
    + [("confirmed", _policy("confirmed", confirm_samples=n), s)
       for n, s in ((2, 0.75), (2, 1.0), (2, 1.5), (3, 1.0))]
)


def point_name(policy, scale):
    limit = "" if policy.get("event_at_limit") else ", no limit events"
    if policy["kind"] == "dynamic":
        return f"dynamic theta={policy['theta']:g} lambda={policy['lambda']:g}{limit}"
    if policy["kind"] == "filtered":
        return f"filtered T_f={policy['filter_time_constant']:g} s{limit}"
    if policy["kind"] == "confirmed":
        return f"confirmed n={policy['confirm_samples']:g} xi x{scale:g}{limit}"
    return f"static xi x{scale:g}{limit}"


def variant(scenario, policy, scale):
    """The scenario as a dict with EDLISMC's xi scaled and its policy section updated."""
    doc = scenario_dict(scenario)
    trig = doc["controllers"][controller_kind(SWEPT)]["trigger"]
    trig["xi"] = [x * scale for x in trig["xi"]]
    trig["policy"].update(policy)
    return doc


def montecarlo(scenario, controller, runs, extra):
    """The Monte-Carlo summary of one controller (seed 1, `extra` the keywords of
    uuvtrack.sim.montecarlo beyond runs, seed and controllers)."""
    doc = uuvtrack_module().sim.montecarlo(scenario, runs=runs, seed=1, controllers=[controller],
                                           jobs=2, **extra)
    return doc["summary"]["controllers"][controller]


def nominal(scenario):
    """EDLISMC's nominal run: its updates and whether it meets the claims."""
    s = run_summary(scenario, controller_kind(SWEPT))
    if s is None:
        sys.exit("trigger_pareto.py: a nominal run failed")
    keys = error_keys()
    met = not any(claims_missed(summary_final_max(s, keys), summary_claims(s, keys)))
    return {"triggers": sum(s["triggers"].values()), "claims_met": met}


def samples_of(results, s):
    """The channel samples of scenario s in a data document (STORED_SAMPLES when it predates
    the `channel_samples` entry)."""
    return results.get("channel_samples", {}).get(s, STORED_SAMPLES)


def of_samples(results):
    """The scenarios' channel samples as the table says it ("6000"; joined by "/" if they differ)."""
    return "/".join(str(n) for n in sorted({samples_of(results, s) for s in SCENARIOS}))


def table(results):
    n = of_samples(results)
    lines = ["Per trigger policy and parameter: EDLISMC's Monte-Carlo success rate (every claim met, "
             f"{results['runs']} runs, seed 1, the perturbations of the Monte-Carlo table) and the median of the "
             f"updates sent (of {n}), then the nominal run's updates and whether it meets the claims. "
             f"DLISMC (time-triggered, {n} updates) for reference.", "",
             "| policy | S1 success | S1 median updates | S1 nominal | S2 success | S2 median updates | S2 nominal |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    ref = results["dlismc"]
    lines.append("| DLISMC (time-triggered) | " + " | ".join(
        f"{100 * ref[s]:.1f} % | {samples_of(results, s)} | {samples_of(results, s)}" for s in SCENARIOS) + " |")
    for p in results["points"]:
        cells = []
        for s in SCENARIOS:
            r = p[s]
            total = samples_of(results, s)
            nom = f"{r['nominal']['triggers']} ({100 * r['nominal']['triggers'] / total:.1f} %)" + \
                ("" if r["nominal"]["claims_met"] else " **misses**")
            cells.append(f"{100 * r['success_rate']:.1f} % | {r['median_updates']:.0f} "
                         f"({100 * r['median_updates'] / total:.1f} %) | {nom}")
        name = p["name"] + (" **(default)**" if p.get("is_default") else "")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(results, png, data):
    """The figure of `results` into png; data is the file that holds results (for the
    re-run under /usr/bin/python3 when this interpreter has no matplotlib)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
            subprocess.run(["/usr/bin/python3", __file__, "--plot-only", png, "--from", data], check=True)
            return
        raise
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    # One line style per kind of the data, in the sweep's order, the paper point last (crosses).
    kinds = sorted(dict.fromkeys(p["kind"] for p in results["points"]), key=lambda k: k == PAPER_POINT)
    styles = iter(("o-", "s-", "^-", "D-", "v-", "P-", "*-", "h-"))
    markers = {k: "kx" if k == PAPER_POINT else next(styles) for k in kinds}
    for ax, s in zip(axes, SCENARIOS):
        for kind in markers:
            pts = sorted((p for p in results["points"] if p["kind"] == kind),
                         key=lambda p: p[s]["median_updates"])
            ax.plot([100 * p[s]["median_updates"] / samples_of(results, s) for p in pts], [100 * p[s]["success_rate"] for p in pts],
                    markers[kind], label=kind)
        ax.axhline(100 * results["dlismc"][s], color="k", ls="--", lw=1, label="DLISMC (100 % updates)")
        ax.set_title(s)
        ax.set_xlabel(f"median updates sent [% of {samples_of(results, s)}]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("Monte-Carlo success rate [%]")
    axes[1].legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--data", default=os.path.join(ROOT, "docs", "results", "trigger_pareto.json"))
    ap.add_argument("--png", default=os.path.join(ROOT, "docs", "results", "trigger_pareto.png"))
    ap.add_argument("--plot-only")
    ap.add_argument("--from", dest="source")
    ap.add_argument("extra", nargs="*", help="Monte-Carlo options as uuvsim montecarlo spells them "
                    "(after --), read through uuvtrack.sim.montecarlo_options()")
    args = ap.parse_args()
    if args.plot_only:
        plot(json.load(open(args.source)), args.plot_only, args.source)
        return 0
    uuvtrack_module()  # or an exit naming how to find the module
    try:
        extra = montecarlo_keywords(args.extra)
    except ValueError as e:
        sys.exit(f"trigger_pareto.py: {e}")
    fixed = {"runs", "seed", "controllers"} & set(extra)
    if fixed:
        sys.exit(f"trigger_pareto.py: {', '.join(sorted(fixed))}: set by the sweep (--runs; seed 1; "
                 "EDLISMC and DLISMC), not an extra option")
    os.makedirs(os.path.dirname(os.path.abspath(args.data)), exist_ok=True)
    command = "python3 scripts/trigger_pareto.py --runs " + str(args.runs) + \
        ("" if not args.extra else " -- " + " ".join(args.extra))
    results = {"command": command, "machine": machine(), "runs": args.runs, "extra": args.extra,
               "channel_samples": {s: scenario_channel_samples(s) for s in SCENARIOS}, "dlismc": {}, "points": []}
    for s in SCENARIOS:
        results["dlismc"][s] = montecarlo(scenario_dict(s), controller_kind(REFERENCE), args.runs,
                                          extra)["success_rate"]
    default = variant(SCENARIOS[0], {}, 1.0)["controllers"][SWEPT]["trigger"]["policy"]
    for kind, policy, scale in SWEEP:
        point = {"name": point_name(policy, scale), "kind": kind, "policy": policy, "xi_scale": scale,
                 "is_default": scale == 1.0 and all(default.get(k) == v for k, v in policy.items())}
        for s in SCENARIOS:
            doc = variant(s, policy, scale)
            mc = montecarlo(doc, controller_kind(SWEPT), args.runs, extra)
            point[s] = {"success_rate": mc["success_rate"], "median_updates": mc["triggers"]["p50"],
                        "nominal": nominal(doc)}
        results["points"].append(point)
        print(point["name"], {s: (point[s]["success_rate"], point[s]["median_updates"]) for s in SCENARIOS},
              flush=True)
    # Written whole (a temporary file, then renamed), so that a failed run leaves the old data.
    write_json(args.data, results)
    print(table(results))
    plot(results, args.png, args.data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
