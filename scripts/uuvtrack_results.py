"""What the report scripts (results.py, plot.py, results_table.py, montecarlo_table.py,
trigger_pareto.py, tune.py) share: the controllers' order and labels, the error figures'
names, reading uuvsim's summaries, writing a file whole and rewriting the generated block of
a Markdown file.

Standard library only: plot.py may re-run itself with /usr/bin/python3 (Debian's matplotlib),
the others run with whatever python3 is first on PATH.
"""
import glob
import json
import os
import platform

# The controllers in the order of the paper's tables, and their labels.
CONTROLLERS = ("edlismc", "dlismc", "pid", "dlpid")
LABEL = {"edlismc": "EDLISMC", "dlismc": "DLISMC", "pid": "PID", "dlpid": "DLPID"}

# The error figures, in the order of every table: (summary.json key, name, unit). The keys are
# those of summary.json `errors` and `claims`, and of the Monte-Carlo `final_max`; the C++ copy
# of this table is kErrorFigureNames in src/config/error_figures.hpp.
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


def summary_final_max(summary):
    """The four final_max figures of one summary.json, in ERROR_FIGURES order."""
    return tuple(summary["errors"][k]["final_max"] for k in ERROR_KEYS)


def summary_claims(summary):
    """The scenario's claims copied into one summary.json, in ERROR_FIGURES order (None without)."""
    c = summary.get("claims")
    return None if c is None else tuple(c[k] for k in ERROR_KEYS)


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
