#!/usr/bin/env python3
"""Gain search and trigger/error trade-off for EDLISMC on the paper's two scenarios.

Runs the simulator in-process (the Python module uuvtrack: uuvtrack.sim.run and
uuvtrack.sim.montecarlo) on copies of scenarios/scenario1.yaml and scenario2.yaml, as dicts,
whose `controllers:` block is replaced by `edlismc:` and `dlismc:` sections (DLISMC with the
same gains; the values rounded to six significant digits). A parameter point is a small dict (rates per loop and per translational/rotational
group, per-channel xi and the trigger rule):

    Kl_t, Kl_r    location alpha2/alpha1 [1/s]      el_t, el_r   location eps [1/s]
    a1l_t, a1l_r  location alpha1 [-]
    Ks_t, Ks_r    speed alpha2/alpha1 [1/s]         es_t, es_r   speed eps [1/s]
    a1s_t, a1s_r  speed alpha1 [-]
    sigma [-], xi [6 values, N and N m]
    policy        the trigger.policy section (kind, confirm_samples, event_at_limit, ...)
    min_interval  [s] (optional)
    coupling      "measured", "commanded" or "none" (optional: the speed loop's coupling option;
                  absent, the default preset's, which `uuvsim dump` reports)
    sigma_r       [-] (optional) sigma of the moments when it differs from the forces'

A rate may also be a list of three, one per axis (u v w for _t, p q r for _r): the
robust search's steps change one axis at a time ("Kl_r@q") as well as the whole group.

Usage (the module of a build with UUVTRACK_BUILD_PYTHON=ON, the default preset's, and
the interpreter it was built for, as python/tests and ctest run it):
    export PYTHONPATH=build/default/python; alias tune='/usr/bin/python3 scripts/tune.py'
    scripts/tune.py show POINT.json            evaluate one point on both scenarios
    scripts/tune.py search --seed S --random N --local M [--margin 0.8] [--out BEST.json]
    scripts/tune.py robust [--start POINT.json] [--iterations N] [--mc-runs R] ...
                                               gains and trigger against the Monte-Carlo set
    scripts/tune.py tradeoff POINT.json [--doc docs/lab/tuning.md]
                                               xi scaled x0.25 ... x3: triggers vs errors
    scripts/tune.py defaults                   prints the library's default set as a point
    scripts/tune.py spread [POINT.json] [--copies 13] [--step 0.003] [--key Kl_t] [--check]
                                               nominal totals of copies with one rate moved
                                               by (1 + j step): mean, sd, range per scenario
    scripts/tune.py --solver scenario ...      the scenario files' CVODE plant instead of the
                                               fast ERK one (sim.run fast_solver=True,
                                               as uuvsim run --solver fast);
                                               --solver both: the worse of the two

The objective of `search`: minimise the larger of the two scenarios' EDLISMC trigger totals,
subject to every error claim met with final_max <= margin x claim.
"""
import argparse
import functools
import json
import math
import os
import random
import statistics
import sys
# Threads, not processes: uuvtrack.sim.run and montecarlo release the GIL while they simulate.
from multiprocessing.pool import ThreadPool as Pool

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from uuvtrack_results import PAPER_SCENARIOS, MissingBlock, claims_missed, \
    controller_kind, error_heading, error_keys, replace_block, report_figures, run_summary, scenario_dict, \
    scenario_channel_samples, summary_claims, summary_final_max, uuvtrack_module  # noqa: E402
# The plant integrators of the nominal runs: "fast" (uuvsim's ERK setting, docs/performance.md)
# unless --solver asks for the scenario files' CVODE section ("scenario") or for both, where a
# point's figures are the worse of the two runs (the trigger's event sequence is chaotic: the
# two integrators' last-bit differences move a scenario's total by a few per cent).
SOLVERS = ("fast",)
SCENARIOS = PAPER_SCENARIOS
# The controller tuned (event-triggered) and its time-triggered reference with the same gains
# (checked against uuvtrack.controller_kinds() when a point is run).
TUNED, REFERENCE = "edlismc", "dlismc"
# The speed loop's coupling readings (docs/equations.md D-6), in the order a search step
# cycles through them.
COUPLINGS = ("measured", "commanded", "none")
# The claims (final_max) come from each scenario file's `claims:` block, which the simulator
# copies into summary.json (run_one returns them with the errors, in the order of the
# library's error figures, uuvtrack.sim.error_figures()).
# The trigger rules the robust search draws (uuvtrack.trigger_policies(), in that order), with
# their weight in the draw and the draw of their parameter; a policy the library adds is drawn
# once, with its defaults.
POLICY_WEIGHTS = {"confirmed": 2}


def _draw_dynamic(rng, pol):
    pol["theta"] = math.exp(rng.uniform(math.log(0.5), math.log(8)))
    pol["lambda"] = math.exp(rng.uniform(math.log(0.2), math.log(5)))


def _draw_filtered(rng, pol):
    pol["filter_time_constant"] = rng.choice([0.02, 0.04, 0.06, 0.1])


def _draw_confirmed(rng, pol):
    pol["confirm_samples"] = rng.choice([2, 2, 3])


POLICY_DRAWS = {"dynamic": _draw_dynamic, "filtered": _draw_filtered, "confirmed": _draw_confirmed}


def policy_choices():
    """The policy kinds of a draw, each as often as its weight, in the library's order."""
    return [k for k in uuvtrack_module().trigger_policies() for _ in range(POLICY_WEIGHTS.get(k, 1))]


def samples(scn):
    """The channel samples of a scenario (samples x channels: the updates of a time-triggered
    controller, the denominator of every update fraction)."""
    return scenario_channel_samples(scn)


def of_samples():
    """The channel samples of the paper scenarios as a table heading says it ("6000"; the
    counts joined by "/" if they differed)."""
    return "/".join(str(n) for n in sorted({samples(s) for s in SCENARIOS}))


def nominal_fraction(per):
    """The largest nominal update fraction of the scenarios' runs (run_one's dicts)."""
    return max(per[s]["total"] / samples(s) for s in SCENARIOS)


def point_from_dump(edlismc):
    """A parameter point from the `controllers.edlismc` section of `uuvsim dump --json`."""
    loc, spd, trig = edlismc["location"], edlismc["speed"], edlismc["trigger"]

    def group(values):
        """A number when the three axes agree, else the list of three."""
        values = [round(x, 12) for x in values]  # drop the last bits of alpha2 / alpha1
        return values[0] if len(set(values)) == 1 else values

    p = {}
    for prefix, loop in (("l", loc), ("s", spd)):
        for suffix, axes in (("_t", range(3)), ("_r", range(3, 6))):
            p[f"K{prefix}{suffix}"] = group([loop["alpha2"][i] / loop["alpha1"][i] for i in axes])
            p[f"e{prefix}{suffix}"] = group([loop["eps"][i] for i in axes])
            p[f"a1{prefix}{suffix}"] = group([loop["alpha1"][i] for i in axes])
    p.update(sigma=trig["sigma"][0], xi=list(trig["xi"]), policy=dict(trig["policy"]),
             coupling=edlismc["coupling"])
    if trig["sigma"][3] != trig["sigma"][0]:
        p["sigma_r"] = trig["sigma"][3]
    return p


@functools.lru_cache(maxsize=1)
def _dumped_defaults():
    section = scenario_dict(SCENARIOS[0])["controllers"][controller_kind(TUNED)]
    return json.dumps(point_from_dump(section))


def library_defaults():
    """The library's default EDLISMC set, as the first scenario's Scenario.to_dict() (the
    dump of `uuvsim dump`) reports it (no copy kept here)."""
    return json.loads(_dumped_defaults())


def three(x):
    """A group's value per axis: a list of three as it is, a number for all three."""
    return list(x) if isinstance(x, list) else [x] * 3


def sig6(x):
    """x rounded to six significant digits (the precision of a point's scenario copy)."""
    return float(f"{x:.6g}")


def v6(t, r):
    """Six channels from a translational and a rotational value (either may be a list of 3)."""
    return [sig6(x) for x in three(t) + three(r)]


def times(a, b):
    """a * b for numbers or lists of 3 (element-wise, a number broadcast)."""
    if isinstance(a, list) or isinstance(b, list):
        return [x * y for x, y in zip(three(a), three(b))]
    return a * b


def policy_section(p):
    """The trigger's `policy` entries of a point (absent: the defaults), numbers of six
    significant digits."""
    return {k: (sig6(v) if isinstance(v, float) else v) for k, v in sorted((p.get("policy") or {}).items())}


def controller_sections(p):
    """The `controllers:` block of a point: EDLISMC with the point's gains and trigger, and
    DLISMC with the same gains (time-triggered), so that the Monte-Carlo objective compares
    the trigger with the same controller sampled every period. The other kinds are left out
    (their defaults)."""
    gains = {
        "preset": "default",
        "location": {"alpha1": v6(p["a1l_t"], p["a1l_r"]),
                     "alpha2": v6(times(p["a1l_t"], p["Kl_t"]), times(p["a1l_r"], p["Kl_r"])),
                     "eps": v6(p["el_t"], p["el_r"])},
        "speed": {"alpha1": v6(p["a1s_t"], p["a1s_r"]),
                  "alpha2": v6(times(p["a1s_t"], p["Ks_t"]), times(p["a1s_r"], p["Ks_r"])),
                  "eps": v6(p["es_t"], p["es_r"])},
    }
    for key in ("anti_windup", "coupling"):
        if p.get(key):
            gains[key] = p[key]
    trigger = {"sigma": v6(p["sigma"], p.get("sigma_r", p["sigma"])), "xi": [sig6(x) for x in p["xi"]]}
    if p.get("policy"):
        trigger["policy"] = policy_section(p)
    if p.get("min_interval"):
        trigger["min_interval"] = sig6(p["min_interval"])
    return {controller_kind(TUNED): dict(json.loads(json.dumps(gains)), trigger=trigger),
            controller_kind(REFERENCE): gains}


def scenario_with(scn, p):
    """Scenario `scn` as a dict (Scenario.to_dict()) with point p's controllers block."""
    d = scenario_dict(scn)
    d["controllers"] = controller_sections(p)
    return d


def run_one(job):
    """The nominal run of point p on scenario scn with an integrator of SOLVERS: the errors
    and claims (the library's error figures' order), the triggers per channel and their total;
    None when the run fails."""
    scn, p, solver = job
    s = run_summary(scenario_with(scn, p), controller_kind(TUNED), fast_solver=solver == "fast")
    if s is None:
        return None
    keys = error_keys()
    return {"errors": summary_final_max(s, keys), "claims": summary_claims(s, keys),
            "triggers": s["triggers"], "total": sum(s["triggers"].values())}


def worse(a, b):
    """The run of a and b with more updates, its errors the larger of the two per figure
    (--solver both: a point must meet its figures with either integrator)."""
    if a is None or b is None:
        return None
    r = dict(a if a["total"] >= b["total"] else b)
    r["errors"] = [max(x, y) for x, y in zip(a["errors"], b["errors"])]
    return r


def run_points(pool, points):
    """Every run of every point, per point a dict scenario -> [one run per integrator of
    SOLVERS] (None for a failed run)."""
    flat = pool.map(run_one, [(scn, p, solver) for p in points for scn in SCENARIOS
                              for solver in SOLVERS])
    it = iter(flat)
    return [{s: [next(it) for _ in SOLVERS] for s in SCENARIOS} for _ in points]


def summarise(runs):
    """Per point of run_points()'s result (worst error/claim, max total, per-scenario run),
    each scenario's run the worse of its integrators'."""
    out = []
    for by_scenario in runs:
        per = {s: functools.reduce(worse, r) for s, r in by_scenario.items()}
        if any(v is None for v in per.values()):
            out.append((math.inf, math.inf, per))
            continue
        worst = max(max(e / c for e, c in zip(per[s]["errors"], per[s]["claims"]))
                    for s in SCENARIOS)
        out.append((worst, max(per[s]["total"] for s in SCENARIOS), per))
    return out


def evaluate(pool, points):
    return summarise(run_points(pool, points))


def describe(worst, total, per):
    parts = [f"worst error/claim {worst:.2f}, max triggers {total}"]
    for s, r in per.items():
        if r:
            parts.append(f"  {s}: {r['total']} ({100 * r['total'] / samples(s):.1f} %) "
                         f"errors {[round(e, 4) for e in r['errors']]} "
                         f"per channel {list(r['triggers'].values())}")
    return "\n".join(parts)


def cost(worst, total, margin):
    return total + (0 if worst <= margin else 2000 + 5000 * (worst - margin))


# The gain rates of a point (everything but the trigger's entries).
RATES = ("Kl_t", "Kl_r", "el_t", "el_r", "a1l_t", "a1l_r", "Ks_t", "Ks_r", "es_t", "es_r",
         "a1s_t", "a1s_r")


def perturb_point(rng, p, keys, width, max_changes, sigma_steps):
    """A copy of point p with 1..max_changes of `keys` changed: a rate or an xi group
    (xi_uv: surge and sway; xi_w ... xi_r: one channel; xi_t / xi_rot: all translational /
    rotational) times exp(N(0, width)); "Kl_r@q": one axis of a rate (the rate becomes a
    list of three); sigma moved by one of sigma_steps (within [0, 0.2]; sigma_r is not
    moved); "coupling": the next coupling reading; "policy": a rule drawn with its
    parameter."""
    q = json.loads(json.dumps(p))
    for _ in range(rng.randint(1, max_changes)):
        k = rng.choice(keys)
        f = math.exp(rng.gauss(0, width))
        if k in ("xi_t", "xi_rot"):
            for i in (range(3) if k == "xi_t" else range(3, 6)):
                q["xi"][i] *= f
        elif k == "xi_uv":
            q["xi"][0] *= f
            q["xi"][1] *= f
        elif k.startswith("xi_"):
            q["xi"]["wpqr".index(k[3]) + 2] *= f
        elif k == "sigma":
            q["sigma"] = min(0.2, max(0.0, q["sigma"] + rng.choice(sigma_steps)))
        elif "@" in k:
            # One axis of a rate: k = "Kl_r@q" (p, q or r) or "Ks_t@w" (u, v or w).
            name, axis = k.split("@")
            v = three(q[name])
            v[("uvw" if name.endswith("_t") else "pqr").index(axis)] *= f
            q[name] = v
        elif k == "coupling":
            # The next reading in COUPLINGS' cycle (no random draw: earlier seeds keep their
            # streams).
            c = COUPLINGS.index(q.get("coupling") or library_defaults()["coupling"])
            q["coupling"] = COUPLINGS[(c + 1) % len(COUPLINGS)]
        elif k == "policy":
            pol = q.setdefault("policy", {})
            kind = rng.choice(policy_choices())
            pol["kind"] = kind
            if kind in POLICY_DRAWS:
                POLICY_DRAWS[kind](rng, pol)
        else:
            q[k] = times(q[k], f)
    return q


def search(args):
    rng = random.Random(args.seed)

    def log_uniform(lo, hi):
        return math.exp(rng.uniform(math.log(lo), math.log(hi)))

    def sample():
        p = library_defaults()
        p.update(Kl_t=log_uniform(0.2, 2), Kl_r=log_uniform(0.3, 5), el_t=log_uniform(0.1, 2),
                 el_r=log_uniform(0.2, 5), a1l_t=log_uniform(0.3, 5), a1l_r=log_uniform(1, 30),
                 Ks_t=log_uniform(1, 15), Ks_r=log_uniform(5, 50), es_t=log_uniform(0.5, 20),
                 es_r=log_uniform(1, 50), a1s_t=log_uniform(0.5, 20), a1s_r=log_uniform(0.5, 20),
                 sigma=rng.choice([0.0, 0.01, 0.02, 0.05]))
        p["xi"] = [log_uniform(3, 25)] * 2 + [log_uniform(2, 25)] + [log_uniform(0.5, 5)] * 3
        return p

    keys = list(RATES) + ["xi_uv", "xi_w", "xi_p", "xi_q", "xi_r", "sigma", "coupling"]

    def perturb(p):
        return perturb_point(rng, p, keys, 0.25, 3, [-0.01, 0.01, 0.02])

    with Pool(2) as pool:
        best = json.load(open(args.start)) if args.start else library_defaults()
        bw, bt, bper = evaluate(pool, [best])[0]
        if args.random:
            points = [sample() for _ in range(args.random)]
            for p, (w, t, per) in zip(points, evaluate(pool, points)):
                if cost(w, t, args.margin) < cost(bw, bt, args.margin):
                    best, bw, bt, bper = p, w, t, per
            print("after random search:\n" + describe(bw, bt, bper), flush=True)
        for it in range(args.local):
            cands = [perturb(best) for _ in range(4)]
            for q, (w, t, per) in zip(cands, evaluate(pool, cands)):
                if cost(w, t, args.margin) < cost(bw, bt, args.margin):
                    best, bw, bt, bper = q, w, t, per
                    print(f"local step {it}:\n" + describe(w, t, per), flush=True)
    print(json.dumps(best))
    if args.out:
        json.dump(best, open(args.out, "w"), indent=1)


def run_mc(scn, p, runs, seed):
    """Monte-Carlo of EDLISMC and DLISMC (the point's gains) on one scenario, docs/results.md's
    perturbation set (uuvtrack.sim.montecarlo's defaults, those of `uuvsim montecarlo`):
    success rates, EDLISMC's median trigger total and its misses per claim (runs whose
    final_max exceeds the claim, or that failed; the library's error figures' order), or None
    when the study fails."""
    tuned, reference = controller_kind(TUNED), controller_kind(REFERENCE)
    try:
        doc = uuvtrack_module().sim.montecarlo(scenario_with(scn, p), runs=runs, seed=seed,
                                               controllers=[tuned, reference], jobs=2)
    except (ValueError, RuntimeError) as e:
        sys.stderr.write(f"{e}\n")
        return None
    recs, claims = doc["records"], summary_claims(doc["config"], error_keys())
    res = {}
    for kind in (tuned, reference):
        mine = [x for x in recs if x["controller"] == kind]
        res[kind] = sum(1 for x in mine if x["success"]) / len(mine)
    res["median"] = statistics.median(x["triggers"] for x in recs if x["controller"] == tuned)
    res["misses"] = claim_misses([x for x in recs if x["controller"] == tuned], claims)
    return res


def claim_misses(records, claims):
    """Per claim (the library's error figures' order), how many of the Monte-Carlo records miss it: a failed
    run, or a final_max above the claim (NaN, written as null, misses too); None without
    claims. Exits when the count disagrees with the simulator's own success flag (a run succeeds
    when it meets every claim), so that the script and the simulator read the claims alike."""
    if not claims:
        return None
    per_run = [(True,) * len(claims) if not x["ok"]
               else claims_missed([x["final_max"][k] for k in error_keys()], claims) for x in records]
    missing = sum(1 for m in per_run if any(m))
    failed = sum(1 for x in records if not x["success"])
    if missing != failed:
        sys.exit(f"tune.py: the per-claim misses disagree with the simulator's success flag "
                 f"({missing} runs miss a claim, {failed} did not succeed)")
    return tuple(map(sum, zip(*per_run)))


def robust_cost(nominal, mc, args):
    """The objective of `robust`: the larger of the two scenarios' EDLISMC median updates
    (fraction of the scenario's samples) under Monte-Carlo, plus penalties: EDLISMC's success more than
    --gap below DLISMC's, DLISMC's success below --floor, a median above --median-max, a
    nominal total above --nominal-max, a nominal claim missed at --margin."""
    worst, total, per = nominal
    if math.isinf(worst) or any(m is None for m in mc.values()):
        return math.inf
    median = max(m["median"] / samples(s) for s, m in mc.items())
    c = median + 10 * max(0.0, median - args.median_max)
    for m in mc.values():
        c += 5 * max(0.0, m[REFERENCE] - m[TUNED] - args.gap)
        c += 2 * max(0.0, args.floor - m[REFERENCE])
    c += args.nominal_weight * max(0.0, nominal_fraction(per) - args.nominal_max)
    if worst > args.margin:
        c += 1 + 5 * (worst - args.margin)
    return c


def describe_robust(cst, nominal, mc):
    worst, total, per = nominal
    fraction = nominal_fraction(per) if all(per.get(s) for s in SCENARIOS) else math.nan
    parts = [f"cost {cst:.4f}: nominal worst error/claim {worst:.2f}, max triggers {total} "
             f"({100 * fraction:.1f} %)"]
    for s in SCENARIOS:
        m = mc.get(s)
        if m:
            parts.append(f"  {s}: nominal {per[s]['total'] if per.get(s) else '-'}; Monte-Carlo "
                         f"EDLISMC {100 * m[TUNED]:.1f} % (median {m['median']:.0f}, "
                         f"{100 * m['median'] / samples(s):.1f} %), DLISMC {100 * m[REFERENCE]:.1f} %")
            if m.get("misses"):
                parts.append("    EDLISMC misses per claim: " + ", ".join(
                    f"{name} {n}" for (_, name, _), n in zip(report_figures(), m["misses"])))
    return "\n".join(parts)


def robust(args):
    """Gains and trigger parameters against the Monte-Carlo set (issue 14): a local search
    from the start point (steps twice as wide in the first --explore iterations), each
    candidate run nominally (both scenarios) and by Monte-Carlo (--mc-runs per scenario,
    seed --mc-seed); a step is kept when it lowers robust_cost."""
    rng = random.Random(args.seed)
    start = json.load(open(args.start)) if args.start else library_defaults()
    keys = list(RATES) + ["xi_uv", "xi_w", "xi_p", "xi_q", "xi_r", "xi_t", "xi_rot", "sigma",
                          "policy", "coupling"] + \
        [f"{name}@{axis}" for name in RATES for axis in ("pqr" if name.endswith("_r") else "uvw")]

    def perturb(p, width):
        return perturb_point(rng, p, keys, width, 4, [-0.02, -0.01, 0.01, 0.02])

    def evaluate_point(pool, p):
        nominal = evaluate(pool, [p])[0]
        mc = {}
        if not math.isinf(nominal[0]) and nominal[0] <= args.margin * 1.3:
            mc = {s: run_mc(s, p, args.mc_runs, args.mc_seed) for s in SCENARIOS}
        return (robust_cost(nominal, mc, args) if mc else math.inf), nominal, mc

    with Pool(2) as pool:
        best = start
        bc, bn, bm = evaluate_point(pool, best)
        print("start:\n" + describe_robust(bc, bn, bm), flush=True)
        for it in range(args.iterations):
            q = perturb(best, args.width if it >= args.explore else 2 * args.width)
            c, n, m = evaluate_point(pool, q)
            print(f"iteration {it}: cost {c:.4f} (best {bc:.4f})", file=sys.stderr, flush=True)
            if c < bc:
                best, bc, bn, bm = q, c, n, m
                print(f"step {it}:\n" + describe_robust(c, n, m), flush=True)
                if args.out:
                    json.dump(best, open(args.out, "w"), indent=1)
    print(json.dumps(best))
    if args.out:
        json.dump(best, open(args.out, "w"), indent=1)


def tradeoff(args):
    base = json.load(open(args.point)) if args.point else library_defaults()
    scales = [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0]
    points = []
    for f in scales:
        q = json.loads(json.dumps(base))
        q["xi"] = [x * f for x in q["xi"]]
        points.append(q)
    with Pool(2) as pool:
        res = evaluate(pool, points)
    figures = report_figures()
    rows = [f"| xi scale | xi (u v w p q r) [N, N m] | scenario | EDLISMC triggers (of {of_samples()}) | " +
            " | ".join(error_heading(f) for f in figures) + " | claims met |",
            "|---|---|---|---|" + "---|" * len(figures) + "---|"]
    claims_of = {}
    for f, q, (_, _, per) in zip(scales, points, res):
        for s in SCENARIOS:
            r = per[s]
            xi = " ".join(f"{x:.3g}" for x in q["xi"])
            if r is None:
                rows.append(f"| {f} | {xi} | {s} | failed |" + " |" * len(figures) + " no |")
                continue
            ok = not any(claims_missed(r["errors"], r["claims"]))
            claims_of[s] = r["claims"]
            errors = " | ".join(f"{e:.4f}" for e in r["errors"])
            rows.append(f"| {f}{' (default)' if f == 1.0 else ''} | {xi} | {s} | {r['total']} "
                        f"({100 * r['total'] / samples(s):.1f} %) | {errors} | {'yes' if ok else 'no'} |")
    claims = ("Claims (final_max): scenario 1 " + ", ".join(map(str, claims_of["scenario1"])) +
              "; scenario 2 " + ", ".join(map(str, claims_of["scenario2"])) +
              " (position m, angle rad, linear m/s, angular rad/s).")
    table = "\n".join(rows) + "\n\n" + claims + "\n"
    print(table)
    if args.doc:
        cmd = "Generated by `python3 scripts/tune.py tradeoff --doc docs/lab/tuning.md`."
        try:
            replace_block(args.doc, "tradeoff", cmd + "\n\n" + table)
        except MissingBlock as e:
            sys.exit(f"tune.py: {e}")


def spread_copies(base, key, step, copies):
    """copies points: base with rate `key` (a number or a list of three) multiplied by
    1 + j step, j = -(copies // 2) ... copies - 1 - copies // 2 (j = 0 is base itself)."""
    out = []
    for j in range(-(copies // 2), copies - copies // 2):
        q = json.loads(json.dumps(base))
        f = 1 + j * step
        q[key] = [x * f for x in q[key]] if isinstance(q[key], list) else q[key] * f
        out.append(q)
    return out


def copies_count(text):
    """--copies: an integer of at least 2 (a standard deviation needs two copies)."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not an integer") from None
    if n < 2:
        raise argparse.ArgumentTypeError(f"{n} is below 2 (a standard deviation needs two copies)")
    return n


def spread(args):
    """The event sequence of the trigger is chaotic: a change of a gain in its third digit
    moves a scenario's nominal total by several per cent (docs/lab/tuning.md, "The third
    round"). This reports the totals of --copies points that differ from the point only in
    rate --key by a factor 1 + j --step, per scenario: their mean, the sample standard
    deviation of one copy (how far a single point may land from the mean), the standard
    error of the mean (sd / sqrt(copies): two spreads' means differ for real when they are
    several of these apart), the range, and the mean updates per channel. With --check it
    exits non-zero unless every copy ran and, at --step 0, every copy gave the same
    triggers and errors with each integrator of --solver (the simulator is deterministic)."""
    base = json.load(open(args.point)) if args.point else library_defaults()
    half = args.copies // 2
    if args.step != 0 and abs(args.step) < 1e-5:
        sys.exit("tune.py spread: --step must be 0 or at least 1e-5 in size (the scenario copies "
                 "carry six significant digits)")
    if half * abs(args.step) >= 1:
        sys.exit(f"tune.py spread: --copies {args.copies} with --step {args.step:g} makes a "
                 f"factor 1 + j step <= 0")
    points = spread_copies(base, args.key, args.step, args.copies)
    with Pool(2) as pool:
        runs = run_points(pool, points)
    if args.check and args.step == 0:
        # Each integrator alone: summarise()'s worse-of-two could hide a difference in one.
        for j, solver in enumerate(SOLVERS):
            for i, by_scenario in enumerate(runs):
                per = {s: r[j] for s, r in by_scenario.items()}
                if any(v is None for v in per.values()):
                    sys.exit(f"tune.py spread: copy {i} failed with --solver {solver}")
                if i == 0:
                    first = per
                elif per != first:
                    sys.exit(f"tune.py spread: identical copies 0 and {i} differ with "
                             f"--solver {solver}: {first} against {per}")
    res = summarise(runs)
    ok = [r for r in res if not math.isinf(r[0])]
    if len(ok) < len(res):
        print(f"tune.py spread: {len(res) - len(ok)} of {len(res)} copies failed", file=sys.stderr)
        if args.check or not ok:
            sys.exit(1)
    print(f"{len(ok)} copies, {args.key} x (1 + j {args.step:g}); worst error/claim "
          f"{max(r[0] for r in ok):.2f}")
    for s in SCENARIOS:
        totals = [r[2][s]["total"] for r in ok]
        mean = statistics.mean(totals)
        if len(totals) > 1:
            sd = statistics.stdev(totals)
            dev = f"sd {sd:.1f}, standard error {sd / math.sqrt(len(totals)):.1f}"
        else:
            dev = "sd - (one copy)"
        channels = list(ok[0][2][s]["triggers"])
        per_channel = " ".join(f"{c} {statistics.mean(r[2][s]['triggers'][c] for r in ok):.0f}"
                               for c in channels)
        print(f"  {s}: mean {mean:.0f} ({100 * mean / samples(s):.1f} %), {dev}, range "
              f"{min(totals)}-{max(totals)}; per channel {per_channel}; totals {totals}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--solver", choices=["fast", "scenario", "both"], default="fast",
                    help="plant integrator of the nominal runs (uuvsim run --solver; both: the worse "
                         "of the two; the Monte-Carlo runs always use the scenario's, as uuvsim "
                         "montecarlo)")
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("show")
    a.add_argument("point", nargs="?")
    a = sub.add_parser("search")
    a.add_argument("--seed", type=int, default=1)
    a.add_argument("--random", type=int, default=60)
    a.add_argument("--local", type=int, default=40)
    a.add_argument("--margin", type=float, default=0.8)
    a.add_argument("--start")
    a.add_argument("--out")
    a = sub.add_parser("tradeoff")
    a.add_argument("point", nargs="?")
    a.add_argument("--doc")
    a = sub.add_parser("robust")
    a.add_argument("--seed", type=int, default=1)
    a.add_argument("--iterations", type=int, default=100)
    a.add_argument("--explore", type=int, default=20, help="first steps with twice the width")
    a.add_argument("--width", type=float, default=0.2, help="log-normal step of a rate or xi")
    a.add_argument("--mc-runs", type=int, default=100)
    a.add_argument("--mc-seed", type=int, default=1)
    a.add_argument("--gap", type=float, default=0.02, help="allowed success gap to DLISMC")
    a.add_argument("--floor", type=float, default=0.88, help="DLISMC success wanted at least")
    a.add_argument("--median-max", type=float, default=1.0,
                   help="Monte-Carlo median updates (fraction) above which the excess counts 11 times")
    a.add_argument("--nominal-max", type=float, default=0.095, help="nominal updates (fraction)")
    a.add_argument("--nominal-weight", type=float, default=2.0,
                   help="cost per unit fraction of nominal updates above --nominal-max")
    a.add_argument("--margin", type=float, default=0.8)
    a.add_argument("--start")
    a.add_argument("--out")
    sub.add_parser("defaults")
    a = sub.add_parser("spread")
    a.add_argument("point", nargs="?")
    a.add_argument("--copies", type=copies_count, default=13,
                   help="how many copies (j = -(copies // 2) ... copies - 1 - copies // 2)")
    a.add_argument("--step", type=float, default=0.003, help="relative step of the rate per copy")
    a.add_argument("--key", default="Kl_t", choices=RATES, help="the rate that is moved")
    a.add_argument("--check", action="store_true",
                   help="exit non-zero when a copy fails, or when --step 0 gives copies that "
                        "differ (each integrator of --solver alone)")
    args = ap.parse_args()
    global SOLVERS
    SOLVERS = ("fast", "scenario") if args.solver == "both" else (args.solver,)
    uuvtrack_module()  # or an exit naming how to find the module
    if args.cmd == "defaults":
        print(json.dumps(library_defaults(), indent=1))
    elif args.cmd == "show":
        p = json.load(open(args.point)) if args.point else library_defaults()
        with Pool(2) as pool:
            print(describe(*evaluate(pool, [p])[0]))
    elif args.cmd == "search":
        search(args)
    elif args.cmd == "robust":
        robust(args)
    elif args.cmd == "spread":
        spread(args)
    else:
        tradeoff(args)


if __name__ == "__main__":
    main()
