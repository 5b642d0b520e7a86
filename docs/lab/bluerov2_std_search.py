#!/usr/bin/env python3
"""The gain search of the standard BlueROV2 (vehicles/bluerov2.yaml), docs/lab/bluerov2-gains.md.

Runs in-process (uuvtrack.sim.run) on copies of scenarios/bluerov2_std_helix.yaml and
bluerov2_std_station.yaml (as dicts) whose controllers sections, and for EDLISMC the
vehicle's thruster gate (sigma, xi), are replaced by the candidate's. Prints every
improvement and writes the best point (JSON) to OUT.

    export PYTHONPATH=build/default/python
    /usr/bin/python3 docs/lab/bluerov2_std_search.py ismc --seed 1 --wide 300 --local 500 OUT
    /usr/bin/python3 docs/lab/bluerov2_std_search.py pid --seed 3 --random 300 --local 100 OUT
    /usr/bin/python3 docs/lab/bluerov2_std_search.py dlpid --seed 3 --random 300 --local 100 OUT
    /usr/bin/python3 docs/lab/bluerov2_std_search.py show-ismc POINT.json

The objectives are the Heavy's, on the axes the thrusters reach (pitch is passive here):
- ismc (EDLISMC and DLISMC share the gains): the larger EDLISMC thrusters.command_fraction
  of the two scenarios, subject to roll and yaw errors <= 0.05 rad (both laws), p and r
  rate errors <= 0.3 rad/s (EDLISMC), position and linear-velocity figures <= 0.04 m and
  0.04 m/s (both laws; without them the search trades tracking for commands), and
  EDLISMC's within 1.8 x DLISMC's (the claims are 2 x DLISMC's). Start: the Heavy's set;
  steps change 1-6 (wide) or 1-3 (local) entries by exp(N(0, 0.5)) or exp(N(0, 0.15)).
- pid, dlpid: the largest final error (max |axis| over the last 20 s) of the two scenarios
  relative to 2 cm / 0.02 rad / 2 cm/s / 0.05 rad/s, over x y z, roll, yaw and u v w, p, r.
  One gain for the translational and one for the rotational channels, drawn log-uniform
  within 1/4-4 x the Heavy's, then local steps exp(N(0, 0.15)); a candidate must keep
  k T / M <= 1.2 for the derivative (PID kd) or speed (DLPID kp_speed) gain and
  k T^2 / M <= 1 for the stiffness (PID kp, DLPID ki_speed), on the smallest translational
  mass with added mass (15.5 kg) and the rotational inertia with added inertia (0.28 kg m^2).
"""
import argparse
import json
import math
import os
import random
import sys
# Threads: uuvtrack.sim.run releases the GIL while it simulates.
from multiprocessing.pool import ThreadPool

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import uuvtrack_results as ur  # noqa: E402

SCN = ("bluerov2_std_helix", "bluerov2_std_station")
BASE = {s: ur.scenario_dict(s) for s in SCN}
AXES = ("x", "y", "z", "phi", "theta", "psi")
T = 0.1  # [s] the scenarios' control period


def sig(x, n=4):
    return float(f"{x:.{n}g}")


def axis_errors(result):
    """Largest |error| per axis over the final 20 s: pose (angles wrapped) and e_u ... e_r."""
    ts = result.timeseries
    t = np.asarray(ts["t"])
    w = t >= t[-1] - 20 + 1e-9
    out = {}
    for a in AXES:
        e = np.asarray(ts[a]) - np.asarray(ts[a + "_d"])
        if a in ("phi", "theta", "psi"):
            e = (e + math.pi) % (2 * math.pi) - math.pi
        out[a] = float(np.max(np.abs(e[w])))
    for a in "uvwpqr":
        out["e_" + a] = float(np.max(np.abs(np.asarray(ts["e_" + a])[w])))
    return out


def simulate(scn, kind, sections, gate=None):
    """(summary, axis errors) of one run with the controllers sections (and the thruster
    gate {sigma, xi}) replaced, or None when it fails."""
    d = json.loads(json.dumps(BASE[scn]))
    for k, sec in sections.items():
        d["controllers"][k].update(sec)
    if gate:
        d["thrusters"].update(gate)
    try:
        r = ur.uuvtrack_module().sim.run(d, kind)
    except (ValueError, RuntimeError):
        return None
    if r.summary.get("status") != "ok":
        return None
    return r.summary, axis_errors(r)


# --- EDLISMC and DLISMC -------------------------------------------------------------------

HEAVY_ISMC = {"la1": [1.9, 1.9, 1.9, 13, 13, 13],
              "lK": [0.456 / 1.9] * 3 + [10.304 / 13, 3.904 / 13, 4.647 / 13],
              "le": [1.5, 1.5, 1.5, 1.561, 2.225, 1.108],
              "sK": [2.963, 3.135, 3.565, 4.256, 2.318, 2.817],
              "se": [1.088, 1.398, 1.331, 6.349, 6.519, 5.998],
              "tf": 0.034, "sigma": 0.02, "xi": 0.731}
# The entries a step changes: roll (3) and yaw (5) of both loops, the translational speed
# loop (u v w together), the rotational location alpha1, the gate's xi and sigma, the filter
# time constant. The translational location loop stays the Heavy's (the repository
# default, as in the Heavy's search); pitch (4) stays the Heavy's: no thruster acts on it.
KEYS = [("lK", 3), ("lK", 5), ("le", 3), ("le", 5),
        ("sK", "t"), ("sK", 3), ("sK", 5), ("se", "t"), ("se", 3), ("se", 5),
        ("la1", "r"), ("xi", None), ("sigma", None), ("tf", None)]


def ismc_sections(p):
    """The edlismc and dlismc sections of point p (location alpha2 = alpha1 K, speed
    alpha1 = 1, alpha2 = K)."""
    loc = {"alpha1": [sig(x) for x in p["la1"]],
           "alpha2": [sig(a * k) for a, k in zip(p["la1"], p["lK"])],
           "eps": [sig(x) for x in p["le"]]}
    spd = {"alpha1": [1.0] * 6, "alpha2": [sig(x) for x in p["sK"]], "eps": [sig(x) for x in p["se"]]}
    g = {"location": loc, "speed": spd, "coupling": "measured"}
    e = json.loads(json.dumps(g))
    e["trigger"] = {"min_interval": 0, "policy": {"kind": "filtered", "filter_time_constant": sig(p["tf"])}}
    return {"edlismc": e, "dlismc": g}


def eval_ismc(p):
    sec = ismc_sections(p)
    gate = {"sigma": sig(p["sigma"]), "xi": sig(p["xi"])}
    res = {}
    for scn in SCN:
        e = simulate(scn, "edlismc", sec, gate)
        d = simulate(scn, "dlismc", sec, gate)
        if e is None or d is None:
            return None
        res[scn] = {"frac": e[0]["thrusters"]["command_fraction"],
                    "e": {k: v["final_max"] for k, v in e[0]["errors"].items()},
                    "d": {k: v["final_max"] for k, v in d[0]["errors"].items()},
                    "eax": e[1], "dax": d[1]}
    return res


def ismc_score(res, att=0.05, rate=0.3, pos=0.04, lin=0.04):
    """(cost, largest command fraction, constraint violation)."""
    if res is None:
        return math.inf, math.inf, math.inf
    frac = max(r["frac"] for r in res.values())
    viol = 0.0
    for r in res.values():
        for a in ("phi", "psi"):
            viol += max(0, r["eax"][a] / att - 1) + max(0, r["dax"][a] / att - 1)
        for a in ("e_p", "e_r"):
            viol += max(0, r["eax"][a] / rate - 1)
        for k, bound in (("position_m", pos), ("linear_velocity_mps", lin)):
            viol += max(0, r["e"][k] / (1.8 * r["d"][k]) - 1)
            viol += max(0, r["e"][k] / bound - 1) + max(0, r["d"][k] / bound - 1)
    return frac + (0 if viol == 0 else 1 + viol), frac, viol


def search_ismc(args):
    rng = random.Random(args.seed)
    start = json.load(open(args.start)) if args.start else HEAVY_ISMC

    def perturb(p, width, nmax):
        q = json.loads(json.dumps(p))
        for _ in range(rng.randint(1, nmax)):
            k, ch = rng.choice(KEYS)
            f = math.exp(rng.gauss(0, width))
            if ch is None:
                if k == "sigma":
                    q[k] = min(0.1, max(0.0, q[k] + rng.choice([-0.01, 0.01])))
                elif k == "tf":
                    q[k] = min(0.1, max(0.0, q[k] * f))
                else:
                    q[k] *= f
            elif ch == "t":
                for i in range(3):
                    q[k][i] *= f
            elif ch == "r":
                for i in (3, 4, 5):
                    q[k][i] *= f
            else:
                q[k][ch] *= f
        return q

    with ThreadPool(2) as pool:
        def evaluate(pts):
            return pool.map(lambda p: ismc_score(eval_ismc(p)), pts)
        best = start
        bc = evaluate([best])[0]
        print("start", bc, flush=True)
        for phase, (n, width, nmax) in enumerate(((args.wide, 0.5, 6), (args.local, 0.15, 3))):
            for it in range(0, n, 4):
                cands = [perturb(best, width, nmax) for _ in range(4)]
                for q, c in zip(cands, evaluate(cands)):
                    if c[0] < bc[0]:
                        best, bc = q, c
                        print(f"phase {phase} candidate {it}: {c}", flush=True)
                        json.dump(best, open(args.out, "w"), indent=1)
    print("best", bc)
    json.dump(best, open(args.out, "w"), indent=1)


def show_ismc(args):
    p = json.load(open(args.point))
    res = eval_ismc(p)
    print(json.dumps(ismc_sections(p)), json.dumps({"sigma": sig(p["sigma"]), "xi": sig(p["xi"])}))
    for s, r in res.items():
        print(s, f"EDLISMC command_fraction {r['frac']:.4f}")
        for who in ("eax", "dax"):
            print(f"  {'EDLISMC' if who == 'eax' else 'DLISMC '}", {k: round(v, 4) for k, v in r[who].items()})
    print(ismc_score(res))


# --- PID and DLPID -------------------------------------------------------------------------

HEAVY_BASELINES = {"pid": {"kp": [325, 23.7], "ki": [103, 93.1], "kd": [105, 3.35]},
                   "dlpid": {"kp_location": [1.25, 3.37], "ki_location": [0.0883, 0.743],
                             "kp_speed": [105, 1.92], "ki_speed": [252, 9.61]}}
REF = {"x": .02, "y": .02, "z": .02, "phi": .02, "psi": .02,
       "e_u": .02, "e_v": .02, "e_w": .02, "e_p": .05, "e_r": .05}
MASS_T, INERTIA_R = 15.5, 0.28  # [kg, kg m^2] with added mass


def search_baseline(args):
    kind = args.cmd
    heavy = HEAVY_BASELINES[kind]
    rng = random.Random(args.seed)

    def section(p):
        return {g: [sig(p[g][0])] * 3 + [sig(p[g][1])] * 3 for g in p}

    def evaluate_one(p):
        worst, per = 0.0, {}
        for scn in SCN:
            r = simulate(scn, kind, {kind: section(p)})
            if r is None:
                return math.inf, None
            w = max(r[1][k] / v for k, v in REF.items())
            per[scn] = {"worst": w, "axes": {k: round(r[1][k], 4) for k in REF}}
            worst = max(worst, w)
        return worst, per

    def ok(p):
        g = "kd" if kind == "pid" else "kp_speed"
        k = "kp" if kind == "pid" else "ki_speed"
        return (p[g][0] * T / MASS_T <= 1.2 and p[g][1] * T / INERTIA_R <= 1.2 and
                p[k][0] * T * T / MASS_T <= 1.0 and p[k][1] * T * T / INERTIA_R <= 1.0)

    def draw():
        return {g: [v[0] * math.exp(rng.uniform(-math.log(4), math.log(4))),
                    v[1] * math.exp(rng.uniform(-math.log(4), math.log(4)))] for g, v in heavy.items()}

    def local(p):
        return {g: [v[0] * math.exp(rng.gauss(0, 0.15)), v[1] * math.exp(rng.gauss(0, 0.15))]
                for g, v in p.items()}

    with ThreadPool(2) as pool:
        best = heavy
        bw, bper = evaluate_one(best)
        print("the Heavy's gains:", bw, json.dumps(bper), flush=True)
        pts = []
        while len(pts) < args.random:
            q = draw()
            if ok(q):
                pts.append(q)
        for p, (w, per) in zip(pts, pool.map(evaluate_one, pts)):
            if w < bw:
                best, bw, bper = p, w, per
        print("after random:", bw, flush=True)
        for it in range(0, args.local, 2):
            cands = [q for q in (local(best) for _ in range(2)) if ok(q)]
            for p, (w, per) in zip(cands, pool.map(evaluate_one, cands)):
                if w < bw:
                    best, bw, bper = p, w, per
        print("after local:", bw, flush=True)
    rounded = {g: [float(f"{v[0]:.3g}"), float(f"{v[1]:.3g}")] for g, v in best.items()}
    print(json.dumps({"kind": kind, "worst": bw, "point": rounded, "per": bper}, indent=1))
    json.dump(rounded, open(args.out, "w"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("ismc")
    a.add_argument("--seed", type=int, default=1)
    a.add_argument("--wide", type=int, default=300)
    a.add_argument("--local", type=int, default=500)
    a.add_argument("--start")
    a.add_argument("out")
    for kind in HEAVY_BASELINES:
        a = sub.add_parser(kind)
        a.add_argument("--seed", type=int, default=3)
        a.add_argument("--random", type=int, default=300)
        a.add_argument("--local", type=int, default=100)
        a.add_argument("out")
    a = sub.add_parser("show-ismc")
    a.add_argument("point")
    args = ap.parse_args()
    if args.cmd == "ismc":
        search_ismc(args)
    elif args.cmd == "show-ismc":
        show_ismc(args)
    else:
        search_baseline(args)


if __name__ == "__main__":
    main()
