#!/usr/bin/env python3
"""A uuvtrack controller inside a plain Python simulation loop.

The plant is the bound paper model (uuvtrack.Model, Table 1 of Ju et al. 2025) integrated
with forward Euler, the way PythonVehicleSimulator-style scripts step a vehicle; the
controller (EDLISMC with its event-trigger gate by default) is sampled every control period
and its thrust held in between. The reference is the helix of paper scenario 1, written here
in numpy with its derivatives.

    cmake --preset default && cmake --build --preset default -j2
    PYTHONPATH=build/default/python python3 examples/python/euler_loop.py [--no-show]

Options: --controller edlismc|dlismc|pid|dlpid, --policy static|dynamic|filtered|confirmed
(default: the library's, confirmed),
--duration SECONDS, --out FILE.png, --no-show (headless: the Agg backend, the figure only
written).
"""
import argparse
import pathlib
import sys

import numpy as np

try:
    import uuvtrack
except ImportError:  # run from a checkout without PYTHONPATH: the default build folder
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "build/default/python"))
    import uuvtrack


def helix(t, radius=10.0, omega=0.025 * np.pi, z0=1.0, climb=0.25,
          theta=0.30816907111598496):
    """eta_d(t) of paper scenario 1 and its first two derivatives."""
    s, c = np.sin(omega * t), np.cos(omega * t)
    eta = np.array([radius * s, radius * c, z0 + climb * t, 0.0, theta, omega * t])
    eta_dot = np.array([radius * omega * c, -radius * omega * s, climb, 0.0, 0.0, omega])
    eta_ddot = np.array([-radius * omega**2 * s, -radius * omega**2 * c, 0, 0, 0, 0])
    return uuvtrack.Reference(eta, eta_dot, eta_ddot)


def simulate(kind="edlismc", policy=None, duration=100.0, h=0.005):
    params = uuvtrack.default_params(kind)
    if "trigger" in params and policy:
        params["trigger"]["policy"]["kind"] = policy
    ctrl = uuvtrack.Controller(params)
    model = uuvtrack.Model()
    T = params["control_period"]
    limit = params["thrust_limit"]
    substeps = int(round(T / h))
    eta = np.array([10.0, 5.0, 10.0, 0.1, 0.0, 0.1])  # scenario 1's initial state
    nu = np.zeros(6)
    log = {"t": [], "eta": [], "eta_d": [], "tau": [], "triggered": []}
    for k in range(int(round(duration / T))):
        t = k * T
        ref = helix(t)
        tau = ctrl.update(t, eta, nu, ref)  # measured state in, thrust out (numpy)
        log["t"].append(t)
        log["eta"].append(eta.copy())
        log["eta_d"].append(ref.eta_d)
        log["tau"].append(tau)
        log["triggered"].append(ctrl.status["triggered"])
        tau = np.clip(tau, -limit, limit)  # the actuators' limit
        for _ in range(substeps):  # forward Euler with the thrust held
            nu_dot = model.accelerations(eta, nu, tau)
            eta = eta + h * (model.J(eta) @ nu)
            nu = nu + h * nu_dot
    return {k: np.array(v) for k, v in log.items()}


def plot(log, out, show):
    import matplotlib
    if not show:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    t = log["t"]
    for i, name in enumerate("xyz"):
        axes[0].plot(t, log["eta"][:, i], label=name)
        axes[0].plot(t, log["eta_d"][:, i], "k--", linewidth=0.8)
    axes[0].set_ylabel("position [m]")
    axes[0].legend(loc="upper left")
    axes[1].plot(t, np.linalg.norm(log["eta"][:, :3] - log["eta_d"][:, :3], axis=1))
    axes[1].set_yscale("log")
    axes[1].set_ylabel("|position error| [m]")
    for i, name in enumerate(["u", "v", "w", "p", "q", "r"]):
        axes[2].step(t, log["tau"][:, i], where="post", label=name)
    axes[2].set_ylabel("tau [N, N m]")
    axes[2].set_xlabel("t [s]")
    axes[2].legend(loc="upper right", ncol=6)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    if show:
        plt.show()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="edlismc", choices=uuvtrack.controller_kinds())
    ap.add_argument("--policy", default=None, choices=["static", "dynamic", "filtered", "confirmed"],
                    help="trigger rule (default: the library's default)")
    ap.add_argument("--duration", type=float, default=100.0, help="[s]")
    ap.add_argument("--out", default="euler_loop.png")
    ap.add_argument("--no-show", action="store_true", help="write the figure only (headless)")
    args = ap.parse_args()

    log = simulate(args.controller, args.policy, args.duration)
    error = np.linalg.norm(log["eta"][-1, :3] - log["eta_d"][-1, :3])
    print(f"{args.controller}: final position error {error:.4g} m, "
          f"updates sent {int(log['triggered'].sum())} of {log['triggered'].size}")
    plot(log, args.out, show=not args.no_show)
    print(f"written {args.out}")


if __name__ == "__main__":
    main()
