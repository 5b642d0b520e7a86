#!/usr/bin/env python3
"""docs/results.md: the tables and figures users read, assembled whole from stored data.

    python3 scripts/results.py               nominal runs (about 1 s), figures, then docs/results.md
    python3 scripts/results.py --montecarlo  also the 1000-run Monte-Carlo of both paper scenarios
    python3 scripts/results.py --pareto      also the trigger-policy sweep (trigger_pareto.py, through
                                             the Python module of uuvsim's build: run with
                                             /usr/bin/python3, the module's interpreter)
    python3 scripts/results.py --assemble    docs/results.md from the stored data alone
    python3 scripts/results.py --check       the ctest docs_results_fresh: nothing is written

The data lives in docs/results/, each file with the command that made it and the machine:
  nominal.json                  the nominal runs (`uuvsim run`) of the paper and BlueROV2 scenarios
  montecarlo_scenarioN.json     `uuvsim montecarlo scenarios/scenarioN.yaml --runs 1000 --seed 1`
                                (its summary, and the per-run records of shard 1/20)
  trigger_pareto.json           `scripts/trigger_pareto.py --runs 200` (and trigger_pareto.png)
  trigger_pareto_bluerov2.json  `scripts/vehicle_pareto.py`, nominal runs of the trigger rules on
                                the BlueROV2 Heavy (and its .png); re-run with the nominal runs
  performance.json              `scripts/bench.sh` figures (benchmarks; not re-run here)
  firmware.json                 `FW_RECORD=1 scripts/firmware-ci.sh` writes it (through
                                --record-firmware; the Cortex-M4F lane, not re-run here)
and the figures beside them (scenario1_*.png, drawn by scripts/plot.py from the nominal run).

--check fails (exit 1) when docs/results.md is stale: (a) assembling it from the stored data
gives another file; (b) the nominal runs (and the BlueROV2 trigger sweep), re-run, give other tables; (c) the shard of
each Monte-Carlo document whose per-run records are stored (`--shard 1/20`: run i draws from
generators seeded by (seed, i) alone), re-run, gives other records or another
configuration. The uuvsim binary: --uuvsim, else $UUVSIM, else build/release/apps/uuvsim.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import montecarlo_table  # noqa: E402
import results_table  # noqa: E402
import trigger_pareto  # noqa: E402
import vehicle_pareto  # noqa: E402
from uuvtrack_results import ERROR_FIGURES, claims_missed, error_heading, label, machine, read_json, \
    sort_controllers, summary_claims, summary_final_max, write_json, write_whole  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "results.md")
DATA = os.path.join(ROOT, "docs", "results")

PAPER_SCENARIOS = ("scenario1", "scenario2")
# The BlueROV2 Heavy (8 thrusters; bluerov2_fault loses one at 50 s, told or not; the *_nav
# files run the navigation filter) and the standard BlueROV2
# (6 thrusters, pitch passive). Each table takes a run's thruster count from its summary.
THRUSTER_SCENARIOS = ("bluerov2_helix", "bluerov2_sine", "bluerov2_station", "bluerov2_fault",
                      "bluerov2_fault_untold", "bluerov2_helix_nav", "bluerov2_sine_nav",
                      "bluerov2_station_nav", "bluerov2_std_helix", "bluerov2_std_station")
MC_SCENARIOS = PAPER_SCENARIOS
MC_ARGS = ["--runs", "1000", "--seed", "1"]
# The shard whose per-run records the stored documents keep and --check re-runs.
MC_KEPT_SHARD = (1, 20)
# Per-run record fields that measure the machine, not the run; not compared by --check.
MC_TIMING_KEYS = ("wall_s", "cpu_s", "time_s")
# The per-run figures the Monte-Carlo table summarises: --check needs them on both sides.
MC_RECORD_KEYS = ("success", "final_max", "triggers")
# Figures that plot.py draws from the nominal runs and this script copies beside the data.
# scenario1_held_command.png is the README's figure.
FIGURES = (("scenario1", "trajectory_3d.png"), ("scenario1", "triggers_cumulative.png"),
           ("scenario1", "position_error.png"), ("scenario1", "held_command.png"),
           ("bluerov2_helix", "thrusters.png"))
# The summary.json keys the tables read; the rest (solver statistics, wall times) is left out.
SUMMARY_KEYS = ("scenario", "controller", "status", "duration_s", "samples", "final_window_s", "triggers",
                "trigger_interval_s", "errors", "claims", "claims_met", "claims_all_met", "thrusters")


class DataError(Exception):
    """A stored data file is missing or does not hold what the tables need."""


def rel(path):
    return os.path.relpath(path, ROOT)


# ------------------------------------------------------------------ running uuvsim

def uuvsim_path(arg):
    sim = arg or os.environ.get("UUVSIM") or os.path.join(ROOT, "build", "release", "apps", "uuvsim")
    if not (os.path.isfile(sim) and os.access(sim, os.X_OK)):
        raise DataError(f"uuvsim not found or not executable at {sim} "
                        "(build the release preset, or give --uuvsim or $UUVSIM)")
    return sim


def run_uuvsim(sim, args):
    p = subprocess.run([sim] + args, cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        raise DataError(f"uuvsim {' '.join(args)} failed (exit {p.returncode}):\n{p.stderr.strip()}")
    return p


def reduce_summary(s):
    return {k: s[k] for k in SUMMARY_KEYS if k in s}


def nominal_runs(sim, out):
    """{scenario: {controller: reduced summary}} of `uuvsim run` of every scenario into out."""
    files = [os.path.join("scenarios", s + ".yaml") for s in PAPER_SCENARIOS + THRUSTER_SCENARIOS]
    run_uuvsim(sim, ["run"] + files + ["--controller", "all", "--out", out])
    runs = {}
    for s in PAPER_SCENARIOS + THRUSTER_SCENARIOS:
        runs[s] = {}
        for c in sort_controllers(os.listdir(os.path.join(out, s))):
            path = os.path.join(out, s, c, "summary.json")
            if os.path.isfile(path):
                runs[s][c] = reduce_summary(read_json(path))
    return runs


def nominal_command(files):
    return ("uuvsim run " + " ".join(os.path.join("scenarios", s + ".yaml") for s in files) +
            " --controller all")


def make_nominal(sim):
    work = tempfile.mkdtemp(prefix="uuvresults-")
    try:
        runs = nominal_runs(sim, work)
        doc = {"command": nominal_command(PAPER_SCENARIOS + THRUSTER_SCENARIOS), "machine": machine(),
               "runs": runs}
        write_json(os.path.join(DATA, "nominal.json"), doc)
        p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot.py"), work],
                           capture_output=True, text=True)
        if p.returncode != 0:
            print(f"results.py: plot.py failed, figures not updated:\n{p.stderr.strip()}", file=sys.stderr)
        else:
            for scenario, name in FIGURES:
                dst = os.path.join(DATA, f"{scenario}_{name}")
                shutil.copyfile(os.path.join(work, scenario, name), dst + ".tmp")
                os.replace(dst + ".tmp", dst)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    work = tempfile.mkdtemp(prefix="uuvresults-pareto-")
    try:
        doc = vehicle_pareto.sweep(sim, work)
        write_json(vehicle_pareto.DATA_FILE, doc)
        try:
            vehicle_pareto.plot(doc, vehicle_pareto.PNG_FILE)
        except ImportError:
            print("results.py: no matplotlib, trigger_pareto_bluerov2.png not updated", file=sys.stderr)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def mc_path(scenario):
    return os.path.join(DATA, f"montecarlo_{scenario}.json")


def store_montecarlo(scenario, args, jobs, document):
    """docs/results/montecarlo_SCENARIO.json: the uuvsim document with its command and machine,
    and of its per-run records those of the runs that --check re-runs (shard MC_KEPT_SHARD,
    run i % N == K-1), so that the file stays small; the summary covers every run."""
    k, n = MC_KEPT_SHARD
    doc = dict(document, records=[r for r in document["records"] if r["run"] % n == k - 1])
    wrapper = {"command": "uuvsim " + " ".join(args), "args": args, "jobs": jobs,
               "wall_s": round(document["info"]["wall_s"], 1), "machine": machine(),
               "records_kept": f"the runs of --shard {k}/{n}", "document": doc}
    # One record a line: diffs of a regenerated file name the runs that changed.
    text = json.dumps(dict(wrapper, document=dict(doc, records="@RECORDS@")), indent=1)
    records = ",\n".join("   " + json.dumps(r) for r in doc["records"])
    write_whole(mc_path(scenario), text.replace('"@RECORDS@"', "[\n" + records + "\n  ]") + "\n")


def make_montecarlo(sim, jobs):
    for s in MC_SCENARIOS:
        work = tempfile.mkdtemp(prefix="uuvresults-mc-")
        try:
            out = os.path.join(work, s + ".json")
            args = ["montecarlo", os.path.join("scenarios", s + ".yaml")] + MC_ARGS
            run_uuvsim(sim, args + ["--jobs", str(jobs), "--out", out])
            store_montecarlo(s, args, jobs, read_json(out))
            print(f"{rel(mc_path(s))} written", flush=True)
        finally:
            shutil.rmtree(work, ignore_errors=True)


def make_pareto(sim, runs):
    """trigger_pareto.py --runs RUNS, which runs in-process through the Python module: the
    module of the build that holds `sim` (<build>/python), when there is one, goes first on
    PYTHONPATH; this interpreter runs it (the one the module was built for, /usr/bin/python3
    by default)."""
    env = dict(os.environ, UUVSIM=sim)
    module_dir = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(sim))), "python")
    if os.path.isdir(module_dir):
        env["PYTHONPATH"] = os.pathsep.join(p for p in (module_dir, os.environ.get("PYTHONPATH")) if p)
    p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "trigger_pareto.py"), "--runs", str(runs)],
                       cwd=ROOT, env=env)
    if p.returncode != 0:
        raise DataError("trigger_pareto.py failed; docs/results/trigger_pareto.json is unchanged")


# ------------------------------------------------------------------ stored data

def load(name, *keys):
    """The stored data file docs/results/NAME, checked to hold the top-level keys."""
    path = os.path.join(DATA, name)
    try:
        doc = read_json(path)
    except OSError as e:
        raise DataError(f"{rel(path)}: cannot read ({e.strerror}); see `python3 scripts/results.py --help`")
    except ValueError as e:
        raise DataError(f"{rel(path)}: not JSON ({e})")
    if not isinstance(doc, dict):
        raise DataError(f"{rel(path)}: not a JSON object")
    missing = [k for k in keys if k not in doc]
    if missing:
        raise DataError(f"{rel(path)}: missing {', '.join(missing)}")
    return doc


def load_all():
    data = {"nominal": load("nominal.json", "command", "runs"),
            "montecarlo": [load(os.path.basename(mc_path(s)), "command", "args", "machine", "document")
                           for s in MC_SCENARIOS],
            "pareto": load("trigger_pareto.json", "command", "machine", "runs", "dlismc", "points"),
            "vehicle_pareto": load(os.path.basename(vehicle_pareto.DATA_FILE), "command", "machine",
                                   "scenarios", "claims", "dlismc", "points"),
            "performance": load("performance.json", "command", "machine", "tables"),
            "firmware": load("firmware.json", "command", "machine", "tables")}
    runs = data["nominal"]["runs"]
    for s in PAPER_SCENARIOS + THRUSTER_SCENARIOS:
        if not runs.get(s):
            raise DataError(f"docs/results/nominal.json: no runs of {s}")
    return data


# ------------------------------------------------------------------ rendering

def fmt_table(columns, rows):
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def paper_section(nominal):
    runs = {s: nominal["runs"][s] for s in PAPER_SCENARIOS}
    longest = []
    for s in PAPER_SCENARIOS:
        iv = runs[s]["edlismc"]["trigger_interval_s"]
        longest.append([s] + [f"{iv[ch]['max']:.1f}" for ch in results_table.CHANNELS])
    return (f"## Paper scenarios, nominal runs\n\n`{nominal_command(PAPER_SCENARIOS)}` (CVODE, the scenario "
            "files' solver; deterministic).\n\n" +
            results_table.render(runs) +
            "\nLongest interval between two EDLISMC transmissions per channel [s] (the paper reports 24 s, "
            "tau_p):\n\n" + fmt_table(["scenario"] + [f"tau_{c}" for c in results_table.CHANNELS], longest) +
            "\n\n![scenario 1: trajectories](results/scenario1_trajectory_3d.png)\n\n"
            "![scenario 1: position errors, the whole run and the final window against the claim]"
            "(results/scenario1_position_error.png)\n\n"
            "![scenario 1: EDLISMC force computed against held](results/scenario1_held_command.png)\n\n"
            "![scenario 1: cumulative transmissions](results/scenario1_triggers_cumulative.png)\n")


def fault_phrase(fault):
    """What a summary.json `thrusters.faults` entry did, for the thruster's cell: 'dead from 50 s'."""
    kind = fault["kind"]
    what = f"at {fault['fraction']:g} of its thrust" if kind == "fraction" else kind
    told = "" if fault.get("told", True) else ", controller not told"
    return f"{what} from {fault['from_s']:g} s{told}"


def thruster_commands_tables(runs):
    """Commands sent per thruster (summary.json `thrusters.triggers`), one table per thruster
    count (`thrusters.count`) in the order the counts first appear. runs: {scenario: summary}.
    A thruster that a fault took out of service is marked in its cell (its commands stop)."""
    groups = {}
    for s, r in runs.items():
        groups.setdefault(r["thrusters"]["count"], []).append(s)
    tables = []
    for n, scenarios in groups.items():
        rows = []
        for s in scenarios:
            t = runs[s]["thrusters"]
            notes = {f["thruster"]: fault_phrase(f) for f in t.get("faults", [])}
            tr = t["triggers"]
            if len(tr) != n:
                raise DataError(f"{s}: thrusters.triggers has {len(tr)} entries, thrusters.count {n}")
            cells = [f"{x} ({notes[i]})" if i in notes else str(x) for i, x in enumerate(tr, start=1)]
            rows.append([s] + cells + [f"{sum(tr)} of {n * runs[s]['samples']}"])
        tables.append((n, fmt_table(["scenario"] + [f"t{i}" for i in range(1, n + 1)] + ["total"], rows)))
    return tables


def thruster_section(nominal):
    rows = []
    for s in THRUSTER_SCENARIOS:
        for c in sort_controllers(nominal["runs"][s]):
            r = nominal["runs"][s][c]
            fm = summary_final_max(r)
            met = "yes" if not any(claims_missed(fm, summary_claims(r))) else "**no**"
            rows.append([s, r["thrusters"]["count"], label(c)] + [f"{v:.4f}" for v in fm] +
                        [f"{r['thrusters']['command_fraction']:.3f}", met, r["status"]])
    counts = thruster_commands_tables({s: nominal["runs"][s]["edlismc"] for s in THRUSTER_SCENARIOS})
    cmd = nominal_command(THRUSTER_SCENARIOS)
    return ("## BlueROV2 Heavy and standard BlueROV2, nominal runs\n\n"
            f"`{cmd}`. The Heavy (vehicles/bluerov2_heavy.yaml) has 8 thrusters, the standard "
            "BlueROV2 (vehicles/bluerov2.yaml) 6 with pitch passive (bluerov2_std_*); bluerov2_fault "
            "is bluerov2_helix with one thruster dead from 50 s (`faults:`, the controller told), "
            "bluerov2_fault_untold the same fault with the controller not told; the *_nav files "
            "feed the controllers the navigation filter's estimate from the bluerov2_nav sensor "
            "suite (`estimator:`) instead of the true state. "
            "Errors are final_max (the largest single-axis error over the last 20 s); "
            "command_fraction is the share of the thrusters x samples thruster commands sent (a dead "
            "thruster's included); \"claims met\" compares the errors with the scenario's `claims:` "
            "block (docs/vehicles.md).\n\n" +
            fmt_table(["scenario", "thrusters", "controller"] + [error_heading(f) for f in ERROR_FIGURES] +
                      ["command_fraction", "claims met", "status"], rows) +
            "\n\nEDLISMC thruster commands sent (summary.json `thrusters.triggers`); t1-t4 are the "
            "horizontal thrusters on both vehicles, the others vertical. A thruster taken out of "
            "service by a fault is sent no command from then on.\n\n" +
            "\n\n".join(f"{n} thrusters:\n\n{t}" for n, t in counts) +
            "\n\n![bluerov2_helix: EDLISMC thruster commands held and thrust given, commands marked]"
            "(results/bluerov2_helix_thrusters.png)\n")


def montecarlo_section(mcs):
    docs = [m["document"] for m in mcs]
    try:
        table = montecarlo_table.table(docs)
    except (KeyError, TypeError, IndexError, montecarlo_table.IncompleteSummary) as e:
        raise DataError(f"docs/results/montecarlo_*.json: {e!r}")
    walls = "; ".join(f"`{m['command']}`: {m['wall_s']:g} s with --jobs {m['jobs']}" for m in mcs)
    return ("## Robustness: Monte-Carlo\n\n"
            "`uuvsim montecarlo` perturbs the plant against the controllers' model, scales the "
            "disturbances, adds measurement noise and initial offsets (docs/reliability.md); the "
            "plant integrator is the fast ERK default.\n\n" + table +
            f"\nWall time of the 1000 x 4 runs, {mcs[0]['machine']}: {walls}.\n")


def pareto_section(p):
    return ("## Trigger policies: updates against robustness\n\n"
            f"`{p['command']}` (docs/equations.md C-5a: the rules; {p['machine']}).\n\n" +
            trigger_pareto.table(p) + "\n![trigger policies](results/trigger_pareto.png)\n")


def vehicle_pareto_section(p):
    return ("## Trigger rules on the BlueROV2 Heavy: commands against errors\n\n"
            f"`{p['command']}` (nominal runs; docs/lab/trigger-limit-cycle.md: what the figure "
            "shows and what was tried).\n\n" + vehicle_pareto.table(p) +
            "\n![trigger rules on the BlueROV2 Heavy](results/trigger_pareto_bluerov2.png)\n")


def measured_section(title, d):
    parts = [f"## {title}\n", f"`{d['command']}`; {d['machine']}" + (f", {d['date']}" if d.get("date") else "") +
             "." + (" " + d["source"] if d.get("source") else "") + "\n"]
    for t in d["tables"]:
        if t.get("caption"):
            parts.append(t["caption"] + "\n")
        parts.append(fmt_table(t["columns"], t["rows"]) + "\n")
    for n in d.get("notes", []):
        parts.append(n + "\n")
    return "\n".join(parts)


def assemble(data):
    try:
        sections = [
            "# Results\n\n"
            "Generated by `python3 scripts/results.py` from the data in `docs/results/`: do not edit "
            "by hand. The ctest `docs_results_fresh` fails when this file is stale. Each section names "
            "the command that made its data; the measured ones name the machine.\n",
            paper_section(data["nominal"]),
            thruster_section(data["nominal"]),
            montecarlo_section(data["montecarlo"]),
            pareto_section(data["pareto"]),
            vehicle_pareto_section(data["vehicle_pareto"]),
            measured_section("Performance (host)", data["performance"]),
            measured_section("Firmware (Cortex-M4F under QEMU)", data["firmware"]),
        ]
    except (KeyError, TypeError, IndexError, ValueError) as e:
        raise DataError(f"docs/results/: a data file lacks what the tables need ({e!r})")
    return "\n".join(sections)


# ------------------------------------------------------------------ --check

def first_difference(a, b):
    la, lb = a.splitlines(), b.splitlines()
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {i + 1}:\n  stored:   {x}\n  computed: {y}"
    return f"line {min(len(la), len(lb)) + 1}: one ends before the other"


def check(sim):
    problems = []
    data = load_all()
    assembled = assemble(data)
    try:
        with open(DOC) as f:
            on_disk = f.read()
    except OSError as e:
        raise DataError(f"{rel(DOC)}: cannot read ({e.strerror})")
    if assembled != on_disk:
        problems.append(f"(a) docs/results.md is not what the stored data assembles to, "
                        f"{first_difference(on_disk, assembled)}")
    else:
        print("(a) docs/results.md is what docs/results/ assembles to")

    work = tempfile.mkdtemp(prefix="uuvresults-check-")
    try:
        fresh = dict(data["nominal"], runs=nominal_runs(sim, work))
        for name, render in (("paper", paper_section), ("BlueROV2", thruster_section)):
            a, b = render(data["nominal"]), render(fresh)
            if a != b:
                problems.append(f"(b) the {name} nominal runs give other tables, {first_difference(a, b)}")
            else:
                print(f"(b) the {name} nominal runs give the stored tables")

        a = vehicle_pareto_section(data["vehicle_pareto"])
        b = vehicle_pareto_section(dict(data["vehicle_pareto"],
                                        **vehicle_pareto.sweep(sim, os.path.join(work, "pareto"))))
        if a != b:
            problems.append(f"(b) the BlueROV2 trigger sweep gives another table, {first_difference(a, b)}")
        else:
            print("(b) the BlueROV2 trigger sweep gives the stored table")

        k, n = MC_KEPT_SHARD
        for m in data["montecarlo"]:
            out = os.path.join(work, f"mc-{k}of{n}.json")
            run_uuvsim(sim, m["args"] + ["--shard", f"{k}/{n}", "--jobs", "1", "--out", out])
            problems += compare_records(m, read_json(out), k, n)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if problems:
        print("\n".join(problems), file=sys.stderr)
        print("docs/results.md is stale: regenerate it with `python3 scripts/results.py` (and "
              "--montecarlo when (c) failed), see the file's header", file=sys.stderr)
        return 1
    print("docs/results.md is fresh")
    return 0


def records_by_run(doc):
    """{(controller, run index): record without its timing} of a Monte-Carlo document."""
    out = {}
    for r in doc["records"]:
        out[(r["controller"], r["run"])] = {key: v for key, v in r.items() if key not in MC_TIMING_KEYS}
    return out


def compare_records(stored, fresh, k, n):
    """Problems of shard k/n re-run against the stored Monte-Carlo document."""
    name = stored["command"]
    try:
        want = records_by_run(stored["document"])
        got = records_by_run(fresh)
    except (KeyError, TypeError) as e:
        return [f"(c) {name}: per-run records unreadable ({e!r})"]
    if not got:
        return [f"(c) {name}: shard {k}/{n} has no runs"]
    problems = []
    # Keys that one side has and the other not (a field added to the configuration or the
    # records) do not make the tables stale; a value that differs does.
    config, was = fresh.get("config", {}), stored["document"].get("config", {})
    diff = sorted(f for f in set(config) & set(was) if config[f] != was[f])
    if diff:
        problems.append(f"(c) {name}: the configuration differs in {', '.join(diff)}")
    for key in sorted(got):
        if key not in want:
            problems.append(f"(c) {name}: run {key[1]} of {key[0]} is not in the stored document")
            continue
        missing = [f for f in MC_RECORD_KEYS if f not in got[key] or f not in want[key]]
        diff = sorted(f for f in set(got[key]) & set(want[key]) if got[key][f] != want[key][f])
        if missing:
            problems.append(f"(c) {name}: run {key[1]} of {key[0]} has no {', '.join(missing)}")
        elif diff:
            problems.append(f"(c) {name}: run {key[1]} of {key[0]} differs in {', '.join(diff)}")
        if len(problems) >= 5:
            problems.append(f"(c) {name}: ... (first 5 shown)")
            break
    if not problems:
        print(f"(c) {name}: shard {k}/{n}, {len(got)} records as stored")
    return problems


# ------------------------------------------------------------------ firmware figures

FIRMWARE_KEYS = ("step_max", "step_mean", "stack", "thr8_max", "thr8_mean", "thr8_stack",
                 "thr8_step_stack", "text_fw", "text_fw_c", "text_thr8", "text_c_thr8",
                 "nav8_max", "nav8_mean", "nav8_filter_max", "nav8_filter_mean", "nav8_stack",
                 "nav8_filter_stack", "text_nav8",
                 "std6_max", "std6_mean", "std6_stack", "std6_step_stack", "text_std6",
                 "budget_text", "budget_step", "budget_stack", "report_text")


def record_firmware(pairs):
    """docs/results/firmware.json from the figures of scripts/firmware-ci.sh (KEY=VALUE)."""
    f = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or key not in FIRMWARE_KEYS:
            raise DataError(f"--record-firmware: '{pair}' is not KEY=VALUE with KEY one of {', '.join(FIRMWARE_KEYS)}")
        try:
            f[key] = int(value)
        except ValueError:
            raise DataError(f"--record-firmware: {key}: '{value}' is not a whole number")
    missing = [k for k in FIRMWARE_KEYS if k not in f]
    if missing:
        raise DataError(f"--record-firmware: missing {', '.join(missing)}")

    def n(x):
        return f"{x:,}"

    rows = [
        ["six channels: float EDLISMC step (location loop + speed loop + gate), instructions",
         n(f["budget_step"]), f"{n(f['step_max'])} max, {n(f['step_mean'])} mean"],
        ["six channels: image text", f"{f['budget_text'] // 1024} KiB",
         f"{n(f['text_fw'])} B ({'within' if f['text_fw'] <= f['report_text'] else 'above'} "
         f"{f['report_text'] // 1024} KiB; C-facade image {n(f['text_fw_c'])} B)"],
        ["six channels: stack high-water mark, whole program", f"{f['budget_stack'] // 1024} KiB",
         f"{n(f['stack'])} B"],
        ["8 thrusters: float EDLISMC step (loops, allocation, gate), instructions",
         n(f["budget_step"]), f"{n(f['thr8_max'])} max, {n(f['thr8_mean'])} mean"],
        ["8 thrusters: image text", f"{f['budget_text'] // 1024} KiB",
         f"{n(f['text_thr8'])} B (C-facade image {n(f['text_c_thr8'])} B)"],
        ["8 thrusters: stack high-water mark, whole program", f"{f['budget_stack'] // 1024} KiB",
         f"{n(f['thr8_stack'])} B (one controller step {n(f['thr8_step_stack'])} B)"],
        ["8 thrusters + navigation filter: filter + EDLISMC step, instructions",
         n(f["budget_step"]), f"{n(f['nav8_max'])} max, {n(f['nav8_mean'])} mean (filter alone "
         f"{n(f['nav8_filter_max'])} max, {n(f['nav8_filter_mean'])} mean)"],
        ["8 thrusters + navigation filter: image text", f"{f['budget_text'] // 1024} KiB",
         f"{n(f['text_nav8'])} B"],
        ["8 thrusters + navigation filter: stack high-water mark, whole program",
         f"{f['budget_stack'] // 1024} KiB",
         f"{n(f['nav8_stack'])} B (one filter step {n(f['nav8_filter_stack'])} B)"],
        ["6 thrusters, pitch passive: float EDLISMC step (loops, allocation, gate), instructions",
         n(f["budget_step"]), f"{n(f['std6_max'])} max, {n(f['std6_mean'])} mean"],
        ["6 thrusters, pitch passive: image text", f"{f['budget_text'] // 1024} KiB",
         f"{n(f['text_std6'])} B"],
        ["6 thrusters, pitch passive: stack high-water mark, whole program",
         f"{f['budget_stack'] // 1024} KiB",
         f"{n(f['std6_stack'])} B (one controller step {n(f['std6_step_stack'])} B)"],
    ]
    doc = {"command": "FW_RECORD=1 scripts/firmware-ci.sh",
           "machine": "GCC 12.2 arm-none-eabi -O2 -ffp-contract=off, newlib nano, QEMU 7.2 "
                      "`-M mps2-an386 -cpu cortex-m4 -icount` (instruction counts, not cycles)",
           "source": "Written by the lane itself; docs/firmware.md explains each budget and how it "
                     "is measured.",
           "tables": [{"caption": "Six-channel image (`uuvtrack_fw`, `StaticController<float, "
                                  "ControllerKind::kEdlismc>`, scenario 1, 1,000 steps); the "
                                  "8-thruster BlueROV2 Heavy image (`uuvtrack_fw_thr8`, per-thruster "
                                  "trigger, the helix of scenarios/bluerov2_helix.yaml) and the same "
                                  "with the navigation filter in the loop (`uuvtrack_fw_nav8`); the "
                                  "standard 6-thruster BlueROV2 image (`uuvtrack_fw_std6`, pitch "
                                  "passive, the helix of scenarios/bluerov2_std_helix.yaml).",
                       "columns": ["budget", "limit", "measured"], "rows": rows}]}
    write_json(os.path.join(DATA, "firmware.json"), doc)


# ------------------------------------------------------------------ main

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--assemble", action="store_true", help="docs/results.md from the stored data alone")
    mode.add_argument("--check", action="store_true", help="fail when docs/results.md is stale; writes nothing")
    mode.add_argument("--record-firmware", nargs="+", metavar="KEY=VALUE",
                      help="write docs/results/firmware.json from scripts/firmware-ci.sh's figures, "
                           "then assemble")
    ap.add_argument("--montecarlo", action="store_true", help="re-run the 1000-run Monte-Carlo documents")
    ap.add_argument("--pareto", action="store_true", help="re-run the trigger-policy sweep")
    ap.add_argument("--pareto-runs", type=int, default=200)
    ap.add_argument("--jobs", type=int, default=1, help="threads of the Monte-Carlo runs (default 1)")
    ap.add_argument("--uuvsim", help="the uuvsim binary")
    args = ap.parse_args()
    if (args.assemble or args.check) and (args.montecarlo or args.pareto):
        ap.error("--montecarlo and --pareto write data; not with --assemble or --check")
    if args.jobs < 1 or args.pareto_runs < 1:
        ap.error("--jobs and --pareto-runs must be at least 1")
    try:
        if args.check:
            return check(uuvsim_path(args.uuvsim))
        if args.record_firmware:
            record_firmware(args.record_firmware)
        elif not args.assemble:
            sim = uuvsim_path(args.uuvsim)
            make_nominal(sim)
            if args.montecarlo:
                make_montecarlo(sim, args.jobs)
            if args.pareto:
                make_pareto(sim, args.pareto_runs)
        write_whole(DOC, assemble(load_all()))
        print(f"{rel(DOC)} written")
        return 0
    except DataError as e:
        print(f"results.py: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
