#!/usr/bin/env python3
"""Prints the figures of a uuvtrack_bench JSON result (--benchmark_out) as tables: the
median of the repetitions, the operation count behind each figure, the lower bound that
count implies on this machine and the ratio measured / bound.

Bound of a step: trig calls x (median ns of one sin+cos pair / 2) + flop / (4 flop per
cycle x clock), i.e. every trigonometric value at libm's cost and every other operation
at two 2-wide SSE2 pipes. Bound of a run: RHS evaluations x (median ns of one RHS) +
samples x (median ns of the controller step).

usage: bench/report.py RESULT.json [--markdown]
"""
import json
import sys


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    data = json.load(open(sys.argv[1]))
    md = "--markdown" in sys.argv
    ctx = data["context"]
    mhz = ctx.get("mhz_per_cpu", 2000)
    med = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "iteration" and name in med:
            continue  # keep the median when aggregates exist
        med[name] = b

    def ns(b, key="cpu_time"):
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        return b[key] * scale

    trig_ns = ns(med["BM_SinCos<double>"]) / 2 if "BM_SinCos<double>" in med else 5.0
    trig_ns_f = ns(med["BM_SinCos<float>"]) / 2 if "BM_SinCos<float>" in med else trig_ns
    flop_ns = 1.0 / (4.0 * mhz * 1e-3)

    sep = " | " if md else "  "
    def row(cells, widths):
        if md:
            return "| " + " | ".join(str(c) for c in cells) + " |"
        return sep.join(str(c).rjust(w) if i else str(c).ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))

    print(f"# machine: {ctx.get('num_cpus')} x {mhz:.0f} MHz, load average {ctx.get('load_avg')}; "
          f"median of {data['benchmarks'][0].get('repetitions', 1)} repetitions")
    print(f"# one trig value: {trig_ns:.2f} ns double, {trig_ns_f:.2f} ns float (sin+cos pair / 2); "
          f"one flop at 4 flop/cycle: {flop_ns:.3f} ns")
    print()
    head = ["step", "cpu ns", "wall ns", "allocs", "flop", "trig", "bound ns", "cpu/bound"]
    w = [34, 8, 8, 6, 5, 4, 8, 9]
    print(row(head, w))
    if md:
        print("|" + "---|" * len(head))
    for name, b in med.items():
        c = b.get("flop")
        if c is None or "BM_Scenario" in name:
            continue
        t = trig_ns_f if "<float>" in name else trig_ns
        bound = b["trig"] * t + b["flop"] * flop_ns
        print(row([name, f"{ns(b):.1f}", f"{ns(b, 'real_time'):.1f}", f"{b.get('allocs_per_iter', 0):.0f}",
                   f"{b['flop']:.0f}", f"{b['trig']:.0f}", f"{bound:.0f}", f"{ns(b) / bound:.2f}"], w))
    print()
    rhs = ns(med["BM_PlantRhs"]) if "BM_PlantRhs" in med else None
    head = ["run (100 s)", "cpu ms", "wall ms", "steps", "RHS", "RHS bound ms", "cpu/bound"]
    w = [40, 7, 7, 7, 7, 12, 9]
    print(row(head, w))
    if md:
        print("|" + "---|" * len(head))
    for name, b in med.items():
        if not any(k in name for k in ("BM_Scenario/", "BM_Replay", "BM_ClosedLoop")):
            continue
        nrhs = b.get("rhs_evals", 0)
        steps = b.get("cvode_steps", b.get("steps", 0))
        ctrl = 0.0
        if "BM_Scenario/" in name or "BM_ClosedLoop" in name:
            kind = name.split("_")[-1]
            key = f"BM_ControllerStep<double>/{kind}"
            ctrl = 1000 * ns(med[key]) if key in med else 0.0
        per_rhs = rhs
        if "Shared" in name and "BM_PlantRhsSharedTrig" in med:
            per_rhs = ns(med["BM_PlantRhsSharedTrig"])
        bound = (nrhs * (per_rhs or 0) + ctrl) * 1e-6
        extra = ""
        if "error" in b:
            extra = f"  error {b['error']:.2g}"
        print(row([name, f"{ns(b) * 1e-6:.2f}", f"{ns(b, 'real_time') * 1e-6:.2f}", f"{steps:.0f}",
                   f"{nrhs:.0f}", f"{bound:.2f}", f"{ns(b) * 1e-6 / bound:.2f}" if bound else "-"], w) + extra)
    print()
    for name, b in med.items():
        if "Batch" in name:
            threads = b.get("threads", 1)
            wall = ns(b, "real_time") * 1e-9
            print(f"{name}: {threads / wall:.1f} runs/s over {threads} thread(s) "
                  f"({wall * 1e3:.1f} ms wall per run and thread)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
