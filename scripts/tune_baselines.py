#!/usr/bin/env python3
"""Gain search for the PID and dual-loop PID baselines on the paper's two scenarios.

The paper says all four methods converge to its error levels but gives no baseline gains.
This search looks for gains that meet every nominal claim of both scenarios (final_max <=
margin x claim), starting from the library's defaults as the scenario's Scenario.to_dict()
(the dump of `uuvsim dump --json`) reports them (no copy of them is kept here). The runs are
in-process, through the Python module uuvtrack (uuvtrack.sim.run and montecarlo). A point is the controller's section of the scenario file,
with one value for the translational and one for the rotational channels of each gain.

Usage (PYTHONPATH at the module of a build with UUVTRACK_BUILD_PYTHON=ON, the interpreter it
was built for, as python/tests and ctest run it:
`PYTHONPATH=build/default/python /usr/bin/python3 scripts/tune_baselines.py ...`):
    scripts/tune_baselines.py pid|dlpid [--seed S] [--random N] [--local M] [--margin 0.8]
                                        [--mc-runs K] [--start POINT.json] [--spread 0.7]
    scripts/tune_baselines.py show pid|dlpid POINT.json

With --mc-runs K, a point that meets the nominal claims is then ranked by its Monte-Carlo
success rate (K runs of uuvtrack.sim.montecarlo, as `uuvsim montecarlo`, seed 1, the
perturbations of docs/results.md, mean of both scenarios): gains that only fit the nominal run amplify measurement noise.

Prints the best point found (JSON, the section's keys) and its errors against the claims.
"""
import argparse
import json
import math
import os
import random
import sys
# Threads, not processes: uuvtrack.sim.run and montecarlo release the GIL while they simulate.
from multiprocessing.pool import ThreadPool as Pool

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from uuvtrack_results import PAPER_SCENARIOS, controller_kind, error_keys, run_summary, scenario_dict, \
    summary_claims, summary_final_max, uuvtrack_module  # noqa: E402

SCENARIOS = PAPER_SCENARIOS
# The gains searched per baseline kind: the keys of its controllers.<kind> section.
GAINS = {"pid": ("kp", "ki", "kd"), "dlpid": ("kp_location", "ki_location", "kp_speed", "ki_speed")}


def dumped(scenario):
    """The scenario as a dict, every value filled in (Scenario.to_dict())."""
    return scenario_dict(scenario)


def defaults(kind):
    """{gain: [translational, rotational]} of the library's default set."""
    section = dumped(SCENARIOS[0])["controllers"][kind]
    return {g: [section[g][0], section[g][3]] for g in GAINS[kind]}


def section_of(point):
    return {g: [tr, tr, tr, rot, rot, rot] for g, (tr, rot) in point.items()}


MC_RUNS = 0  # set from --mc-runs


def ratios_of(summary):
    """final_max / claim per error figure of one summary (the library's figures' order)."""
    keys = error_keys()
    return [e / c for e, c in zip(summary_final_max(summary, keys), summary_claims(summary, keys))]


def run_one(job):
    """(error/claim ratios of the nominal run, Monte-Carlo success rate or None)."""
    kind, scenario, point = job
    doc = dumped(scenario)
    doc["controllers"][kind].update(section_of(point))
    s = run_summary(doc, controller_kind(kind))
    if s is None:
        return None
    ratios = ratios_of(s)
    success = None
    if MC_RUNS > 0 and max(ratios) <= 1.0:
        try:
            mc = uuvtrack_module().sim.montecarlo(doc, runs=MC_RUNS, seed=1, controllers=[kind], jobs=1)
            success = mc["summary"]["controllers"][kind]["success_rate"]
        except (ValueError, RuntimeError) as e:
            sys.stderr.write(f"{e}\n")
    return ratios, success


def evaluate(pool, kind, points, margin=math.inf):
    """Scores (lower is better) and per-scenario results. A point's score is its worst
    nominal error/claim; with --mc-runs, a point within the margin scores minus its mean
    Monte-Carlo success rate instead (so any such point beats every point outside)."""
    jobs = [(kind, scn, p) for p in points for scn in SCENARIOS]
    res = pool.map(run_one, jobs)
    out = []
    for i in range(len(points)):
        pair = res[2 * i:2 * i + 2]
        if any(r is None for r in pair):
            out.append(math.inf)
            continue
        worst = max(max(r[0]) for r in pair)
        if MC_RUNS > 0 and worst <= margin and all(r[1] is not None for r in pair):
            out.append(-sum(r[1] for r in pair) / len(pair))
        else:
            out.append(worst)
    return out, [res[2 * i:2 * i + 2] for i in range(len(points))]


def search(args):
    rng = random.Random(args.seed)
    base = json.load(open(args.start)) if args.start else defaults(args.kind)
    with Pool(2) as pool:
        def scaled(p, spread):
            return {g: [v[0] * math.exp(rng.gauss(0, spread)), v[1] * math.exp(rng.gauss(0, spread))]
                    for g, v in p.items()}
        best = base
        (best_worst,), _ = evaluate(pool, args.kind, [base], args.margin)
        print(f"defaults: score {best_worst:.3f}", flush=True)
        candidates = [scaled(base, args.spread) for _ in range(args.random)]
        worsts, _ = evaluate(pool, args.kind, candidates, args.margin)
        for p, w in zip(candidates, worsts):
            if w < best_worst:
                best, best_worst = p, w
        print(f"after {args.random} random points: {best_worst:.3f}", flush=True)
        for step in range(args.local):
            batch = [scaled(best, 0.2) for _ in range(2)]
            worsts, _ = evaluate(pool, args.kind, batch, args.margin)
            for p, w in zip(batch, worsts):
                if w < best_worst:
                    best, best_worst = p, w
            if step % 10 == 9:
                print(f"local step {step + 1}: {best_worst:.3f}", flush=True)
        (_,), per = evaluate(pool, args.kind, [best], args.margin)
    rounded = {g: [float(f"{v[0]:.3g}"), float(f"{v[1]:.3g}")] for g, v in best.items()}
    print(json.dumps({"kind": args.kind, "score": best_worst, "point": rounded,
                      "nominal_ratios_and_mc_success": dict(zip(SCENARIOS, per[0]))}, indent=1))
    return 0 if best_worst <= args.margin else 1


def show(args):
    point = json.load(open(args.point))
    with Pool(2) as pool:
        (worst,), per = evaluate(pool, args.kind, [point])
    print(json.dumps({"score": worst, "nominal_ratios_and_mc_success": dict(zip(SCENARIOS, per[0]))},
                     indent=1))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    for kind in GAINS:
        s = sub.add_parser(kind)
        s.set_defaults(kind=kind, func=search)
        s.add_argument("--seed", type=int, default=1)
        s.add_argument("--random", type=int, default=40)
        s.add_argument("--local", type=int, default=60)
        s.add_argument("--margin", type=float, default=0.8)
        s.add_argument("--mc-runs", type=int, default=0)
        s.add_argument("--start", help="a point (JSON) to start from instead of the defaults")
        s.add_argument("--spread", type=float, default=0.7, help="log-normal sigma of the random points")
    s = sub.add_parser("show")
    s.add_argument("kind", choices=sorted(GAINS))
    s.add_argument("point")
    s.set_defaults(func=show)
    args = ap.parse_args()
    global MC_RUNS
    MC_RUNS = getattr(args, "mc_runs", 0)
    controller_kind(args.kind)  # a kind of the library (or an exit naming how to find the module)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
