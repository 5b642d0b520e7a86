"""What the report scripts (results.py, plot.py, results_table.py, montecarlo_table.py,
trigger_pareto.py, tune.py, tune_baselines.py) share: the controllers' order and labels, the
error figures' names, reading uuvsim's summaries, writing a file whole and rewriting the
generated block of a Markdown file; for the scripts that run the simulator in-process
(tune.py, tune_baselines.py, trigger_pareto.py), the Python module `uuvtrack` and the
library's names from it.

Standard library only at import: plot.py may re-run itself with /usr/bin/python3 (Debian's
matplotlib), the others run with whatever python3 is first on PATH. uuvtrack_module() imports
the module when a script needs it: PYTHONPATH at the build's python folder
(`PYTHONPATH=build/default/python /usr/bin/python3 scripts/tune.py ...`, docs/python.md), as
python/tests and ctest run it.
"""
import functools
import glob
import json
import os
import platform
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The controllers in the order of the paper's tables, and their labels.
CONTROLLERS = ("edlismc", "dlismc", "pid", "dlpid")
LABEL = {"edlismc": "EDLISMC", "dlismc": "DLISMC", "pid": "PID", "dlpid": "DLPID"}

# The error figures, in the order of every table: (summary.json key, name, unit). The keys are
# those of summary.json `errors` and `claims`, and of the Monte-Carlo `final_max`. The one
# source is kErrorFigureNames in src/config/error_figures.hpp (uuvtrack.sim.error_figures()): this
# copy, with the longer names of the report tables, serves the scripts that run without the
# module, and python/tests/test_scripts.py checks its keys and units against the module's.
ERROR_FIGURES = (
    ("position_m", "position", "m"),
    ("angle_rad", "angle", "rad"),
    ("linear_velocity_mps", "lin. velocity", "m/s"),
    ("angular_velocity_radps", "ang. velocity", "rad/s"),
)
ERROR_KEYS = tuple(key for key, _, _ in ERROR_FIGURES)


def label(controller):
    """The controller's label in tables and legends (the name itself when unknown)."""
    return LABEL.get(controller, controller)


def sort_controllers(names):
    """The names in the paper's order; unknown names after them, alphabetically."""
    return sorted(names, key=lambda c: (CONTROLLERS.index(c) if c in CONTROLLERS else len(CONTROLLERS), c))


def error_heading(figure):
    """'position [m]' for ("position_m", "position", "m")."""
    _, name, unit = figure
    return f"{name} [{unit}]"


def read_json(path):
    with open(path) as f:
        return json.load(f)


def load_summaries(root):
    """{scenario: {controller: summary}} of every ROOT/<scenario>/<controller>/summary.json."""
    runs = {}
    for path in glob.glob(os.path.join(root, "*", "*", "summary.json")):
        s = read_json(path)
        runs.setdefault(s["scenario"], {})[s["controller"]] = s
    return runs


def summary_final_max(summary, keys=ERROR_KEYS):
    """The final_max figures of one summary.json, in the order of keys (ERROR_FIGURES')."""
    return tuple(summary["errors"][k]["final_max"] for k in keys)


def summary_claims(summary, keys=ERROR_KEYS):
    """The scenario's claims copied into one summary.json, in the order of keys (None without)."""
    c = summary.get("claims")
    return None if c is None else tuple(c[k] for k in keys)


def claims_missed(final_max, claims):
    """Per figure (ERROR_FIGURES order), whether a final_max misses its claim: above it, or NaN
    (written as null in JSON, read as None), as the simulator's withinClaims counts it."""
    return tuple(not (v is not None and v <= c) for v, c in zip(final_max, claims))


def machine():
    """The machine a measurement ran on, as the data files name it: the CPU model of
    /proc/cpuinfo (the architecture where there is none), the number of CPUs, the system."""
    model = platform.machine() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} CPUs, {platform.system()}"


def write_whole(path, text):
    """Writes text to PATH.tmp, then renames it over PATH: a reader sees the old file or the
    new one, never half of one."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def write_json(path, doc):
    """doc as indented JSON (one trailing newline), written whole."""
    write_whole(path, json.dumps(doc, indent=1) + "\n")


class MissingBlock(Exception):
    """The Markdown file has no <!-- NAME:begin --> ... <!-- NAME:end --> block."""


def replace_block(path, name, body):
    """Replaces what lies between `<!-- NAME:begin -->` and `<!-- NAME:end -->` in the file by
    a newline and `body` (written to PATH.tmp, then renamed over PATH). Raises MissingBlock."""
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    with open(path) as f:
        doc = f.read()
    b = doc.find(begin)
    e = doc.find(end, b + len(begin)) if b >= 0 else -1
    if e < 0:
        raise MissingBlock(f"{path} has no {begin} ... {end} block")
    write_whole(path, doc[: b + len(begin)] + "\n" + body + doc[e:])


# The in-process scripts: the module, the library's names and the paper scenarios.

# The paper's two scenarios (files scenarios/NAME.yaml), on which the tuning scripts run.
PAPER_SCENARIOS = ("scenario1", "scenario2")


@functools.lru_cache(maxsize=1)
def uuvtrack_module():
    """The Python module uuvtrack (with uuvtrack.sim), or an exit naming how to find it."""
    try:
        import uuvtrack
        import uuvtrack.sim  # noqa: F401
    except ImportError as e:
        script = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "this script"
        sys.exit(f"{script}: cannot import the Python module uuvtrack ({e}). Build it "
                 "(cmake --preset default && cmake --build --preset default) and run "
                 "PYTHONPATH=build/default/python /usr/bin/python3 scripts/" + script + " ...")
    return uuvtrack


def controller_kind(name):
    """name when it is one of the library's controller kinds (uuvtrack.controller_kinds()),
    else ValueError: a script's choice of controller, checked against the library."""
    kinds = uuvtrack_module().controller_kinds()
    if name not in kinds:
        raise ValueError(f"'{name}' is not a controller kind of the library ({', '.join(kinds)})")
    return name


def error_keys():
    """The error figures' keys, in the library's order (uuvtrack.sim.error_figures())."""
    return tuple(f["key"] for f in uuvtrack_module().sim.error_figures())


def report_figures():
    """The library's error figures (keys and order of uuvtrack.sim.error_figures()) as
    ERROR_FIGURES' (key, name, unit) with the report tables' names; KeyError for a figure the
    report copy lacks."""
    names = {key: (name, unit) for key, name, unit in ERROR_FIGURES}
    return tuple((key, *names[key]) for key in error_keys())


def scenario_file(name):
    """scenarios/NAME.yaml of the repository."""
    return os.path.join(ROOT, "scenarios", name + ".yaml")


@functools.lru_cache(maxsize=None)
def _scenario_text(name):
    return json.dumps(uuvtrack_module().sim.load(scenario_file(name)).to_dict())


def scenario_dict(name):
    """A fresh copy of scenarios/NAME.yaml as a dict (Scenario.to_dict(): every value, the
    library's defaults filled in), to be changed and run: uuvtrack.sim.run and montecarlo
    take it as they take the file (read once, copied per call)."""
    return json.loads(_scenario_text(name))


@functools.lru_cache(maxsize=None)
def scenario_channel_samples(name):
    """The updates a time-triggered six-channel controller sends on scenarios/NAME.yaml: its
    control samples (Scenario.samples, duration / period) times its channels, one per degree
    of freedom (len(Scenario.eta0)); the denominator of an update fraction."""
    sc = uuvtrack_module().sim.load(scenario_file(name))
    return sc.samples * len(sc.eta0)


def run_summary(scenario, controller, fast_solver=False):
    """summary.json of one in-process run (uuvtrack.sim.run) as a dict, or None when the
    scenario or parameters are refused or the run fails (the reason on stderr)."""
    sim = uuvtrack_module().sim
    try:
        r = sim.run(scenario, controller, fast_solver=fast_solver)
    except (ValueError, RuntimeError) as e:
        sys.stderr.write(f"{e}\n")
        return None
    s = r.summary
    if s.get("status") != "ok":
        sys.stderr.write(f"run failed: {r.failure_message}\n")
        return None
    return s


def montecarlo_keywords(options):
    """`uuvsim montecarlo` command-line options (["--param-spread", "0.2", ...]) as the
    keywords of uuvtrack.sim.montecarlo, through the module's option table
    (uuvtrack.sim.montecarlo_options()). ValueError for an option it does not list."""
    sim = uuvtrack_module().sim
    table = {o["option"]: o for o in sim.montecarlo_options()}
    defaults = sim.montecarlo_defaults()
    out, i = {}, 0
    while i < len(options):
        arg = options[i]
        name, _, value = arg.partition("=")
        o = table.get(name)
        if o is None:
            raise ValueError(f"unknown Monte-Carlo option '{name}' (the options: {', '.join(table)})")
        default = defaults[o["name"]]
        if isinstance(default, bool):
            out[o["name"]] = value.lower() not in ("0", "false", "off", "no") if value else True
            i += 1
            continue
        count = len(default) if isinstance(default, list) and o["type"] != "controller names" else 1
        if value:
            values = value.split(",") if count > 1 else [value]
            i += 1
        else:
            values = options[i + 1:i + 1 + count]
            i += 1 + count
        if len(values) != count:
            raise ValueError(f"{name} takes {count} value(s)")
        if o["type"] == "controller names":
            out[o["name"]] = values[0].split(",")
        elif isinstance(default, list):
            out[o["name"]] = [float(v) for v in values]
        else:
            out[o["name"]] = type(default)(values[0])
    return out
