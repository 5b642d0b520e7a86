#!/usr/bin/env python3
"""Plots of uuvsim results, after the figures of Ju et al. 2025 (Figs. 5-18), and an animation.

Usage: python3 scripts/plot.py OUT_DIR
       python3 scripts/plot.py --animate OUT_DIR/SCENARIO [--controller edlismc] [--out FILE.gif]
                               [--frames 200] [--fps 15]

For every OUT_DIR/<scenario>/ that holds <controller>/timeseries.csv it writes, into
OUT_DIR/<scenario>/ (EDLISMC, the method, is drawn on top in every figure):
  trajectory_3d.png            3-D paths of every controller against the reference (Figs. 5, 12);
                               a constant-depth mission keeps a z range of its own scale
  top_view.png                 north-east view, for missions at one depth (planar)
  position_error.png           x, y, z errors eta - eta_d (Figs. 6, 13), the whole run and the
                               final window with the scenario's claim drawn in
  angle_error.png              phi, theta, psi errors, wrapped (Figs. 7, 14), the same
  linear_velocity_error.png    u, v, w errors nu - J^-1 eta_d_dot (Figs. 8, 15), the same
  angular_velocity_error.png   p, q, r errors (Figs. 9, 16), the same
  held_command.png             EDLISMC: the force the law computes (its candidate) against the
                               force held between events, events marked, the whole run and 10 s
  thrusters.png                vehicles with thrusters: each thruster's held command and thrust,
                               its commands marked
  triggers_cumulative.png      cumulative transmissions per thrust channel (Figs. 10, 17); per
                               thruster (the commands sent) for vehicles with thrusters
  trigger_intervals.png        interval since the previous transmission, event-triggered
                               controllers (Figs. 11, 18); per thruster likewise

--animate writes SCENARIO/animation.gif (or --out): the vehicle's body with its axes moving
along its path against the reference, the thrusters (or, without thrusters, the body-frame
force) as arrows scaled by thrust that flash (yellow) when the frame's sample sends a new
command. Frames are every k-th control sample (--frames in all); the GIF is written with matplotlib's PillowWriter
(Debian: python3-pil). Thruster positions come from `uuvsim dump --json` of the run's scenario
file (uuvsim: --uuvsim, $UUVSIM, build/release or build/default); without it the body-frame
force is drawn instead.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

try:
    import matplotlib
except ModuleNotFoundError:
    # Debian's python3-matplotlib lives in /usr/bin/python3's dist-packages; a python3 first
    # on PATH from elsewhere (pyenv, a venv) does not see it. Re-run with the system one.
    if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from uuvtrack_results import ROOT, label, read_json, sort_controllers  # noqa: E402

# Line styles: EDLISMC solid, wide and last (on top); the others thinner, dashed or dotted, so
# that a line under EDLISMC's still shows.
STYLE = {
    "edlismc": dict(color="tab:red", lw=1.8, ls="-", zorder=5),
    "dlismc": dict(color="tab:blue", lw=1.1, ls="--", zorder=3),
    "pid": dict(color="tab:green", lw=1.0, ls="-.", zorder=2),
    "dlpid": dict(color="tab:orange", lw=1.0, ls=":", zorder=2),
}
CHANNELS = ["u", "v", "w", "p", "q", "r"]
DOF_UNIT = ["N", "N", "N", "N m", "N m", "N m"]
METHOD = "edlismc"
ZOOM_S = 10.0  # the zoomed window of the held-command figures [s]


def style(c):
    return STYLE.get(c, dict(lw=1.0, zorder=1))


def draw_order(ctrls):
    """The controllers in the order they are drawn: the method last, so it lies on top."""
    return [c for c in ctrls if c != METHOD] + [c for c in ctrls if c == METHOD]


def read_csv(path):
    """Columns of a timeseries.csv keyed by the name before the unit bracket."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = [[] for _ in header]
        for row in reader:
            for i, cell in enumerate(row):
                cols[i].append(float(cell))
    return {h.split("[")[0]: c for h, c in zip(header, cols)}


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def controllers_in(scenario_dir):
    found = [c for c in os.listdir(scenario_dir)
             if not c.startswith(".") and os.path.isfile(os.path.join(scenario_dir, c, "timeseries.csv"))]
    return sort_controllers(found)


def thruster_count(d):
    """Thrusters logged in one timeseries (columns trig_t1..trig_tN); 0 for six channels."""
    n = 0
    while f"trig_t{n + 1}" in d:
        n += 1
    return n


def trigger_columns(d):
    """(column, title) of what goes on the bus: per thruster with thrusters, else per channel."""
    n = thruster_count(d)
    if n:
        return [(f"trig_t{i}", f"thruster {i}") for i in range(1, n + 1)]
    return [(f"trig_{ch}", f"tau_{ch}") for ch in CHANNELS]


def event_times(d):
    """Sample times at which a new command went out: any thruster, or any channel."""
    cols = [c for c, _ in trigger_columns(d)]
    return [t for i, t in enumerate(d["t"]) if any(d[c][i] for c in cols)]


def is_planar(d):
    """The reference keeps one depth (z_d constant)."""
    return max(d["z_d"]) - min(d["z_d"]) < 1e-6


def save(fig, path):
    """The figure as a PNG of at most 256 colours (a third of the size for line plots; Pillow
    is matplotlib's own PNG writer)."""
    fig.savefig(path, dpi=110)
    plt.close(fig)
    try:
        from PIL import Image
    except ImportError:
        return
    with Image.open(path) as im:
        method = getattr(getattr(Image, "Quantize", Image), "MEDIANCUT", 0)  # Pillow < 9.1: Image.MEDIANCUT
        small = im.convert("RGB").quantize(colors=256, method=method)
    small.save(path, optimize=True)


# ------------------------------------------------------------------ paths

def legend_handles(ax, ctrls):
    """The axes' handles with the controllers in the paper's order (the method first), the
    other entries (reference, markers) before them in the order drawn."""
    by_label = dict(zip(*ax.get_legend_handles_labels()[::-1]))
    names = {label(c) for c in ctrls}
    return [h for lab, h in by_label.items() if lab not in names] + \
        [by_label[label(c)] for c in ctrls if label(c) in by_label]


def end_legend_handles():
    return [Line2D([], [], color="k", marker="o", ls="", ms=7, label="start (every run)"),
            Line2D([], [], color="0.4", marker="*", ls="", ms=10, label="end of each run (its colour)")]


def trajectory_3d(name, data, ctrls, path):
    fig = plt.figure(figsize=(7.5, 6.5))
    ax = fig.add_subplot(projection="3d")
    ax.computed_zorder = False  # draw by zorder: the method on top, not by depth
    ref = data[ctrls[0]]
    ax.plot(ref["x_d"], ref["y_d"], ref["z_d"], "k--", lw=1.2, label="reference", zorder=1)
    for c in draw_order(ctrls):
        d = data[c]
        ax.plot(d["x"], d["y"], d["z"], label=label(c), **style(c))
    ax.scatter([ref["x"][0]], [ref["y"][0]], [ref["z"][0]], marker="o", s=40, color="k", zorder=7)
    for c in draw_order(ctrls):
        d = data[c]
        ax.scatter([d["x"][-1]], [d["y"][-1]], [d["z"][-1]], marker="*", s=110,
                   color=style(c).get("color", "0.4"), edgecolor="k", linewidth=0.4, zorder=8)
    if is_planar(ref):
        # One depth: a z axis of the mission's horizontal scale, not autoscaled to centimetres.
        zs = [z for c in ctrls for z in data[c]["z"]] + ref["z_d"]
        xs = [x for c in ctrls for x in data[c]["x"]]
        ys = [y for c in ctrls for y in data[c]["y"]]
        span = max(max(xs) - min(xs), max(ys) - min(ys), 1.0)
        mid = 0.5 * (max(zs) + min(zs))
        half = max(0.5 * (max(zs) - min(zs)) * 1.1, 0.15 * span)
        ax.set_zlim(mid - half, mid + half)
    ax.set_xlabel("x (north) [m]")
    ax.set_ylabel("y (east) [m]")
    ax.set_zlabel("z (down) [m]")
    ax.invert_zaxis()
    ax.set_title(f"{name}: trajectories")
    ax.legend(handles=legend_handles(ax, ctrls) + end_legend_handles(), fontsize=8, loc="upper left")
    fig.tight_layout()
    save(fig, path)


def top_view(name, data, ctrls, path):
    """North up, east right (NED seen from above)."""
    fig, ax = plt.subplots(figsize=(7, 6.5))
    ref = data[ctrls[0]]
    ax.plot(ref["y_d"], ref["x_d"], "k--", lw=1.2, label="reference", zorder=1)
    for c in draw_order(ctrls):
        d = data[c]
        ax.plot(d["y"], d["x"], label=label(c), **style(c))
    ax.plot([ref["y"][0]], [ref["x"][0]], "ko", ms=7)
    for c in draw_order(ctrls):
        d = data[c]
        ax.plot([d["y"][-1]], [d["x"][-1]], marker="*", ms=12, ls="", color=style(c).get("color", "0.4"),
                mec="k", mew=0.4, zorder=6)
    ax.set_xlabel("y (east) [m]")
    ax.set_ylabel("x (north) [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.set_title(f"{name}: top view (reference at z = {ref['z_d'][0]:g} m)")
    ax.legend(handles=legend_handles(ax, ctrls) + end_legend_handles(), fontsize=8, loc="best")
    fig.tight_layout()
    save(fig, path)


# ------------------------------------------------------------------ errors

def error_figure(data, ctrls, names, fn, ylabels, title, claim, window, path):
    """Whole run (left) and the final window with +-claim (right), one row per axis."""
    fig, axes = plt.subplots(len(names), 2, figsize=(11, 2.3 * len(names) + 0.6), sharex="col",
                             gridspec_kw={"width_ratios": [3, 2]})
    t_end = max(data[c]["t"][-1] for c in ctrls)
    t0 = t_end + (data[ctrls[0]]["t"][1] - data[ctrls[0]]["t"][0]) - window
    for row, (name, ylabel) in enumerate(zip(names, ylabels)):
        full, last = axes[row]
        peak = 0.0
        for c in draw_order(ctrls):
            d = data[c]
            e = fn(d, name)
            full.plot(d["t"], e, label=label(c), **style(c))
            tw = [(t, v) for t, v in zip(d["t"], e) if t >= t0]
            last.plot([t for t, _ in tw], [v for _, v in tw], **style(c))
            peak = max([peak] + [abs(v) for _, v in tw if math.isfinite(v)])
        full.axvspan(t0, t_end, color="0.85", zorder=0)
        if claim is not None:
            for s in (1, -1):
                last.axhline(s * claim, color="k", ls="--", lw=1.0)
            last.axhspan(-claim, claim, color="tab:green", alpha=0.08, zorder=0)
        top = max(peak, claim or 0.0) * 1.15 or 1.0
        last.set_ylim(-top, top)
        full.set_ylabel(ylabel)
        for ax in (full, last):
            ax.grid(True, alpha=0.3)
    axes[0][0].set_title("whole run")
    axes[0][1].set_title(f"last {window:g} s" + (f": claim |e| <= {claim:g}" if claim is not None else
                                                 " (no claim in the scenario)"))
    axes[-1][0].set_xlabel("t [s]")
    axes[-1][1].set_xlabel("t [s]")
    handles = legend_handles(axes[0][0], ctrls)
    handles.append(Patch(color="0.85", label=f"final window ({window:g} s, where claims are judged)"))
    if claim is not None:
        handles.append(Line2D([], [], color="k", ls="--", lw=1.0, label="claim (max |single axis|)"))
    fig.legend(handles=handles, loc="upper center", ncol=min(len(handles), 4), fontsize=8,
               bbox_to_anchor=(0.5, 1.0))
    fig.suptitle(title, y=0.995 - 0.045 * (1 + (len(handles) > 4)), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96 - 0.03 * (len(handles) > 4)))
    save(fig, path)


# ------------------------------------------------------------------ commands

def zoom_window(d):
    """A ZOOM_S window a quarter into the run: after the start-up, before convergence hides
    the steps."""
    t_end = d["t"][-1]
    start = max(d["t"][0], 0.25 * t_end)
    return start, min(t_end, start + ZOOM_S)


def held_panels(axes_row, t, candidate, held, events, window, cand_label, held_label, ev_label):
    for k, ax in enumerate(axes_row):
        if k == 1:
            sel = [i for i, x in enumerate(t) if window[0] <= x <= window[1]]
        else:
            sel = range(len(t))
        tt = [t[i] for i in sel]
        if candidate is not None:
            ax.plot(tt, [candidate[i] for i in sel], color="0.45", lw=0.8, label=cand_label, zorder=2)
        ax.step(tt, [held[i] for i in sel], where="post", color="tab:red", lw=1.3, label=held_label, zorder=3)
        ev = [i for i in sel if events[i]]
        ax.plot([t[i] for i in ev], [held[i] for i in ev], "o", ms=2.8 if k else 1.8, color="k",
                ls="", label=ev_label, zorder=4)
        ax.grid(True, alpha=0.3)
    axes_row[0].axvspan(*window, color="0.85", zorder=0)


def held_command_figure(name, d, thrusters, path):
    """The law's force (its candidate each sample) against the force held between events."""
    window = zoom_window(d)
    fig, axes = plt.subplots(6, 2, figsize=(12, 12), sharex="col", gridspec_kw={"width_ratios": [3, 2]})
    if thrusters:
        cols = [c for c, _ in trigger_columns(d)]
        any_cmd = [any(d[c][i] for c in cols) for i in range(len(d["t"]))]
    for row, ch in enumerate(CHANNELS):
        events = any_cmd if thrusters else d["trig_" + ch]
        held_panels(axes[row], d["t"], d["tau_" + ch], d["sent_" + ch], events, window,
                    "computed by the law (candidate)",
                    "sent, held between events" if not thrusters else "given by the held thruster commands",
                    "event: new command sent" if not thrusters else "a thruster command sent")
        axes[row][0].set_ylabel(f"tau_{ch} [{DOF_UNIT[row]}]")
    what = "per-DoF force from the thrusters" if thrusters else "per-channel force"
    finish_held_figure(fig, axes, window, f"{name}: EDLISMC {what}, computed vs held", 0.965, path)


def finish_held_figure(fig, axes, window, title, title_y, path):
    """Titles, time labels and the shared legend of a two-column held-command figure, saved."""
    axes[0][0].set_title("whole run")
    axes[0][1].set_title(f"{window[0]:.0f}-{window[1]:.0f} s")
    axes[-1][0].set_xlabel("t [s]")
    axes[-1][1].set_xlabel("t [s]")
    handles, _ = axes[0][1].get_legend_handles_labels()
    handles.append(Patch(color="0.85", label="zoomed window (right)"))
    fig.legend(handles=handles, loc="upper center", ncol=4, fontsize=8, bbox_to_anchor=(0.5, 1.0))
    fig.suptitle(title, y=title_y, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, title_y - 0.01))
    save(fig, path)


def thrusters_figure(name, d, path):
    n = thruster_count(d)
    window = zoom_window(d)
    fig, axes = plt.subplots(n, 2, figsize=(12, 1.6 * n + 1.2), sharex="col", gridspec_kw={"width_ratios": [3, 2]})
    for row in range(n):
        i = row + 1
        held_panels(axes[row], d["t"], d[f"thrust{i}"], d[f"u{i}"], d[f"trig_t{i}"], window,
                    "thrust given (spin-up, dead band)", "command held [N]", "command sent")
        axes[row][0].set_ylabel(f"t{i} [N]")
    finish_held_figure(fig, axes, window, f"{name}: EDLISMC thruster commands and thrust", 0.972, path)


# ------------------------------------------------------------------ transmissions

def grid_for(n):
    return (2, 3) if n == 6 else (2, (n + 1) // 2)


def triggers_cumulative(name, data, ctrls, path):
    cols = trigger_columns(data[ctrls[0]])
    rows, ncol = grid_for(len(cols))
    fig, axes = plt.subplots(rows, ncol, figsize=(3.7 * ncol, 6), sharex=True, squeeze=False)
    for ax, (col, title) in zip(axes.flat, cols):
        for c in draw_order(ctrls):
            d = data[c]
            acc, total = [], 0
            for f in d[col]:
                total += int(f)
                acc.append(total)
            ax.step(d["t"], acc, where="post", label=f"{label(c)} ({total})", **style(c))
        ax.set_title(title)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("commands sent" if col.startswith("trig_t") else "transmissions")
        ax.grid(True, alpha=0.3)
        h, lab = ax.get_legend_handles_labels()
        order = [draw_order(ctrls).index(c) for c in ctrls]  # the paper's, the method first
        ax.legend([h[i] for i in order], [lab[i] for i in order], fontsize=7)
    what = "thruster commands sent" if cols[0][0].startswith("trig_t") else "thrust transmissions"
    fig.suptitle(f"{name}: cumulative {what} (total in brackets)")
    fig.tight_layout()
    save(fig, path)


def trigger_intervals(name, data, ctrls, path):
    cols = trigger_columns(data[ctrls[0]])
    event = [c for c in draw_order(ctrls) if any(f == 0 for col, _ in cols for f in data[c][col])]
    rows, ncol = grid_for(len(cols))
    fig, axes = plt.subplots(rows, ncol, figsize=(3.7 * ncol, 6), sharex=True, squeeze=False)
    for ax, (col, title) in zip(axes.flat, cols):
        for c in event:
            d = data[c]
            times = [t for t, f in zip(d["t"], d[col]) if f]
            iv = [b - a for a, b in zip(times, times[1:])]
            if iv:
                ax.vlines(times[1:], 0, iv, color=style(c).get("color"), lw=0.8, label=label(c),
                          zorder=style(c).get("zorder", 1))
                if c == METHOD:
                    ax.text(0.02, 0.92, f"max {max(iv):.1f} s", transform=ax.transAxes, fontsize=8)
        ax.set_title(title)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("interval [s]")
        ax.grid(True, alpha=0.3)
        if event:
            ax.legend(fontsize=7, loc="upper right")
    what = "command of each thruster" if cols[0][0].startswith("trig_t") else "transmission"
    fig.suptitle(f"{name}: interval since the previous {what}"
                 + ("" if event else " (no event-triggered run)"))
    fig.tight_layout()
    save(fig, path)


# ------------------------------------------------------------------ one scenario

def claims_of(summaries):
    """The scenario's claims (summary.json `claims`), or None."""
    return next((s["claims"] for s in summaries.values() if s.get("claims")), None)


def plot_scenario(scenario_dir):
    name = os.path.basename(os.path.normpath(scenario_dir))
    ctrls = controllers_in(scenario_dir)
    if not ctrls:
        return []
    data = {c: read_csv(os.path.join(scenario_dir, c, "timeseries.csv")) for c in ctrls}
    summaries = {}
    for c in ctrls:
        p = os.path.join(scenario_dir, c, "summary.json")
        summaries[c] = read_json(p) if os.path.isfile(p) else {}
    claims = claims_of(summaries) or {}
    window = next((s["final_window_s"] for s in summaries.values() if "final_window_s" in s), 20.0)
    written = []

    def out(fname):
        p = os.path.join(scenario_dir, fname)
        written.append(p)
        return p

    ref = data[ctrls[0]]
    trajectory_3d(name, data, ctrls, out("trajectory_3d.png"))
    if is_planar(ref):
        top_view(name, data, ctrls, out("top_view.png"))

    def diff(d, k):
        return [a - b for a, b in zip(d[k], d[k + "_d"])]

    def wrapped(d, k):
        return [wrap(a - b) for a, b in zip(d[k], d[k + "_d"])]

    error_figure(data, ctrls, ["x", "y", "z"], diff, ["x_e [m]", "y_e [m]", "z_e [m]"],
                 f"{name}: position error", claims.get("position_m"), window, out("position_error.png"))
    error_figure(data, ctrls, ["phi", "theta", "psi"], wrapped, ["phi_e [rad]", "theta_e [rad]", "psi_e [rad]"],
                 f"{name}: angle error", claims.get("angle_rad"), window, out("angle_error.png"))
    error_figure(data, ctrls, ["e_u", "e_v", "e_w"], lambda d, k: d[k], ["u_e [m/s]", "v_e [m/s]", "w_e [m/s]"],
                 f"{name}: linear velocity error (nu - J^-1 eta_d_dot)", claims.get("linear_velocity_mps"),
                 window, out("linear_velocity_error.png"))
    error_figure(data, ctrls, ["e_p", "e_q", "e_r"], lambda d, k: d[k], ["p_e [rad/s]", "q_e [rad/s]", "r_e [rad/s]"],
                 f"{name}: angular velocity error", claims.get("angular_velocity_radps"), window,
                 out("angular_velocity_error.png"))
    thrusters = thruster_count(ref) > 0
    if METHOD in data:
        held_command_figure(name, data[METHOD], thrusters, out("held_command.png"))
        if thrusters:
            thrusters_figure(name, data[METHOD], out("thrusters.png"))
    triggers_cumulative(name, data, ctrls, out("triggers_cumulative.png"))
    trigger_intervals(name, data, ctrls, out("trigger_intervals.png"))
    return written


# ------------------------------------------------------------------ animation

def rzyx(phi, theta, psi):
    """R_nb = Rz(psi) Ry(theta) Rx(phi), rows of a 3x3 list."""
    cf, sf, ct, st, cp, sp = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta), math.cos(psi), math.sin(psi)
    return [[cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st],
            [sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf],
            [-st, ct * sf, ct * cf]]


def rot(R, v):
    return [sum(R[i][j] * v[j] for j in range(3)) for i in range(3)]


def find_uuvsim(arg):
    for p in (arg, os.environ.get("UUVSIM"), os.path.join(ROOT, "build", "release", "apps", "uuvsim"),
              os.path.join(ROOT, "build", "default", "apps", "uuvsim"), shutil.which("uuvsim")):
        if p and os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    return None


def thruster_geometry(summary, uuvsim):
    """[(position, direction)] in the body frame from `uuvsim dump --json` of the run's
    scenario file, or None."""
    sim, sc = find_uuvsim(uuvsim), summary.get("scenario_file")
    if not sim or not sc:
        return None
    p = subprocess.run([sim, "dump", "--json", sc], cwd=ROOT if not os.path.isabs(sc) and
                       not os.path.exists(sc) else None, capture_output=True, text=True)
    if p.returncode != 0:
        return None
    try:
        geo = json.loads(p.stdout)["thrusters"]["geometry"]
        return [([g["x"], g["y"], g["z"]], [g["dx"], g["dy"], g["dz"]])
                for _, g in sorted(geo.items(), key=lambda kv: int(kv[0].lstrip("t")))]
    except (KeyError, ValueError, TypeError, AttributeError):
        return None


def animate(scenario_dir, controller, out, frames, fps, uuvsim):
    from matplotlib.animation import PillowWriter

    name = os.path.basename(os.path.normpath(scenario_dir))
    run_dir = os.path.join(scenario_dir, controller)
    d = read_csv(os.path.join(run_dir, "timeseries.csv"))
    sp = os.path.join(run_dir, "summary.json")
    summary = read_json(sp) if os.path.isfile(sp) else {}
    n_thr = thruster_count(d)
    geometry = thruster_geometry(summary, uuvsim) if n_thr else None
    if geometry is not None and len(geometry) != n_thr:
        geometry = None

    xs, ys, zs = d["x"] + d["x_d"], d["y"] + d["y_d"], d["z"] + d["z_d"]
    span = max(max(xs) - min(xs), max(ys) - min(ys), max(zs) - min(zs), 1.0)
    body = 0.15 * span  # body length drawn [m]: to the scale of the path, not of the vehicle
    half = [0.5 * body, 0.2 * body, 0.15 * body]
    corners = [[sx * half[0], sy * half[1], sz * half[2]] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    edges = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]

    if geometry:
        # Thruster positions scaled onto the drawn body (the real frame is about 0.5 m).
        extent = max(max(abs(c) for c in pos) for pos, _ in geometry) or 1.0
        pos_b = [[0.5 * body * c / extent for c in pos] for pos, _ in geometry]
        dirs = [dr for _, dr in geometry]
        force = [[d[f"thrust{i + 1}"][k] for i in range(n_thr)] for k in range(len(d["t"]))]
        flags = [[d[f"trig_t{i + 1}"][k] for i in range(n_thr)] for k in range(len(d["t"]))]
        what = "thrusters: arrows scaled by thrust, yellow when a new command is sent"
    else:
        pos_b = [[0.0, 0.0, 0.0]] * 3
        dirs = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
        force = [[d[f"sent_{ch}"][k] for ch in "uvw"] for k in range(len(d["t"]))]
        flags = [[d[f"trig_{ch}"][k] for ch in "uvw"] for k in range(len(d["t"]))]
        what = "body-frame force X, Y, Z sent: arrows, yellow when a new command is sent"
    fmax = max((abs(f) for row in force for f in row), default=1.0) or 1.0
    arrow = 0.9 * body / fmax

    n = len(d["t"])
    stride = max(1, math.ceil(n / max(1, frames)))
    ks = list(range(0, n, stride))
    if ks[-1] != n - 1:
        ks.append(n - 1)

    fig = plt.figure(figsize=(6.4, 5.6))
    ax = fig.add_subplot(projection="3d")
    ax.computed_zorder = False
    ax.plot(d["x_d"], d["y_d"], d["z_d"], "k--", lw=0.9, label="reference")
    trail, = ax.plot([], [], [], color=style(controller).get("color", "tab:red"), lw=1.4,
                     label=f"{label(controller)} path")
    ref_pt, = ax.plot([], [], [], "kx", ms=7, label="reference now")
    hull, = ax.plot([], [], [], color="0.2", lw=0.9)
    axis_lines = [ax.plot([], [], [], color=col, lw=2.0, label=lab)[0]
                  for col, lab in (("darkorange", "body x"), ("g", "body y"), ("b", "body z"))]
    arrows = [ax.plot([], [], [], color="k", lw=2.0)[0] for _ in pos_b]
    ax.plot([], [], [], color="k", lw=2.0, label="thrust" if geometry else "force sent")
    ax.plot([], [], [], color="gold", lw=3.0, label="new command sent (body and arrow)")
    pad = 0.6 * body
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)
    zmid, zhalf = 0.5 * (max(zs) + min(zs)), max(0.5 * (max(zs) - min(zs)) + pad, 0.15 * span)
    ax.set_zlim(zmid + zhalf, zmid - zhalf)  # z down
    ax.set_xlabel("x (north) [m]")
    ax.set_ylabel("y (east) [m]")
    ax.set_zlabel("z (down) [m]")
    ax.legend(fontsize=7, loc="upper left", ncol=2)
    fig.text(0.5, 0.01, what + "; body not to scale", ha="center", fontsize=7)
    title = ax.set_title("")

    def draw(j):
        k = ks[j]
        R = rzyx(d["phi"][k], d["theta"][k], d["psi"][k])
        o = [d["x"][k], d["y"][k], d["z"][k]]

        def world(v):
            w = rot(R, v)
            return [o[0] + w[0], o[1] + w[1], o[2] + w[2]]

        trail.set_data_3d(d["x"][:k + 1], d["y"][:k + 1], d["z"][:k + 1])
        ref_pt.set_data_3d([d["x_d"][k]], [d["y_d"][k]], [d["z_d"][k]])
        hx, hy, hz = [], [], []
        for a, b in edges:
            pa, pb = world(corners[a]), world(corners[b])
            hx += [pa[0], pb[0], float("nan")]
            hy += [pa[1], pb[1], float("nan")]
            hz += [pa[2], pb[2], float("nan")]
        hull.set_data_3d(hx, hy, hz)
        for i, line in enumerate(axis_lines):
            tip = world([0.8 * body if m == i else 0.0 for m in range(3)])
            line.set_data_3d([o[0], tip[0]], [o[1], tip[1]], [o[2], tip[2]])
        sent_any = False
        for i, line in enumerate(arrows):
            base = world(pos_b[i])
            v = rot(R, [arrow * force[k][i] * c for c in dirs[i]])
            line.set_data_3d([base[0], base[0] + v[0]], [base[1], base[1] + v[1]], [base[2], base[2] + v[2]])
            sent = bool(flags[k][i])  # a command sent at this frame's sample
            sent_any = sent_any or sent
            line.set_color("gold" if sent else "k")
            line.set_linewidth(3.5 if sent else 2.0)
        hull.set_color("goldenrod" if sent_any else "0.2")
        hull.set_linewidth(2.0 if sent_any else 0.9)
        title.set_text(f"{name}, {label(controller)}: t = {d['t'][k]:5.1f} s" + ("  (event)" if sent_any else ""))
        return [trail, ref_pt, hull, *axis_lines, *arrows, title]

    writer = PillowWriter(fps=fps)
    with writer.saving(fig, out, dpi=100):
        for j in range(len(ks)):
            draw(j)
            writer.grab_frame()
    plt.close(fig)
    return len(ks)


# ------------------------------------------------------------------ main

def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("path", help="OUT_DIR (figures of every scenario), or OUT_DIR/SCENARIO with --animate")
    ap.add_argument("--animate", action="store_true", help="write an animated GIF of one run")
    ap.add_argument("--controller", default=METHOD, help="the run to animate (default edlismc)")
    ap.add_argument("--out", help="the GIF (default PATH/animation.gif)")
    ap.add_argument("--frames", type=int, default=200, help="frames of the animation (default 200)")
    ap.add_argument("--fps", type=int, default=15, help="frames per second (default 15)")
    ap.add_argument("--uuvsim", help="uuvsim binary for the thruster positions (uuvsim dump --json)")
    args = ap.parse_args(argv[1:])
    root = args.path
    if not os.path.isdir(root):
        print(f"plot.py: {root} is not a directory", file=sys.stderr)
        return 2
    if args.animate:
        csv_path = os.path.join(root, args.controller, "timeseries.csv")
        if not os.path.isfile(csv_path):
            print(f"plot.py: no {csv_path} (--animate takes OUT_DIR/SCENARIO)", file=sys.stderr)
            return 2
        out = args.out or os.path.join(root, "animation.gif")
        count = animate(root, args.controller, out, args.frames, args.fps, args.uuvsim)
        print(f"{out}: {count} frames")
        return 0
    count = 0
    for s in sorted(os.listdir(root)):
        sdir = os.path.join(root, s)
        if os.path.isdir(sdir) and not s.startswith("."):
            files = plot_scenario(sdir)
            count += len(files)
            if files:
                print(f"{sdir}: {len(files)} figures")
    if count == 0:
        print(f"plot.py: no <scenario>/<controller>/timeseries.csv under {root}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
