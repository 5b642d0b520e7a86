#!/usr/bin/env python3
"""Compare the trace of the firmware example on the host with the one under QEMU.

Usage: compare_traces.py HOST_TRACE M4_TRACE          the six-channel example (uuvtrack_fw)
                                                      and the 6-thruster one (uuvtrack_fw_std6)
       compare_traces.py --thr8 HOST_TRACE M4_TRACE   the 8-thruster examples (uuvtrack_fw_thr8,
                                                      uuvtrack_fw_nav8)
       compare_traces.py --c HOST_TRACE M4_TRACE      the C facade demos (uuvtrack_fw_c,
                                                      uuvtrack_fw_c_thr8)

Both programs are the same source (src/main.cpp) built with the same Eigen configuration
and -ffp-contract=off; they differ only in the compiler back end and in libm (glibc vs
newlib, whose sinf/cosf differ in the last bit for most arguments). Tolerances:

  D (DLISMC, time-triggered): no trigger decisions, so the runs stay within float rounding
    of each other: |eta_host - eta_m4| <= 1e-3 (m, rad) at every 1 s line, event counts
    identical, summary rms errors within 1e-3.
  E (EDLISMC): the runs agree to rounding until a last-bit difference decides one trigger
    comparison differently (about 14 s into the run); from then on they are two different
    but equally valid event sequences, held to |eta_host - eta_m4| <= 0.1 (m, rad: the
    closed loop's own error band), total events within 10 %, summary rms errors within
    0.01. (The first differing second is printed for information.)
The 8-thruster example (--thr8) has 8 command counts per trace line instead of 6 and the
same tolerances (its D run is time-triggered too); the 6-thruster example (uuvtrack_fw_std6)
has 6, one per thruster, and the same tolerances.
For the C demos: the first command ("C tau", or "C u" of the thruster demo) within 1e-3, the final pose of the hold loop
("C eta") within 0.01, its total events ("C loop") within 10 %.
Prints what it measured; exits 1 when a tolerance is exceeded.
"""
import sys

TIGHT = 1e-3
E_ETA = 0.1
E_EVENTS_REL = 0.10
E_RMS = 0.01


def load(path, channels=6):
    trace, summary = {}, {}
    with open(path) as f:
        for line in f:
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "T" and len(fields) == 9 + channels:
                tag, t = fields[1], float(fields[2])
                trace.setdefault(tag, []).append(
                    (t, [float(x) for x in fields[3:9]], [int(x) for x in fields[9:]]))
            elif fields[0] == "S" and len(fields) >= 2:
                summary[fields[1]] = dict(kv.split("=", 1) for kv in fields[2:] if "=" in kv)
    return trace, summary


def load_c(path):
    out = {}
    with open(path) as f:
        for line in f:
            fields = line.split()
            if len(fields) >= 3 and fields[0] == "C" and fields[1] in ("tau", "u", "eta", "loop"):
                out[fields[1]] = [float(x) for x in fields[2:]]
    return out


def main_c(host_path, m4_path):
    a, b = load_c(host_path), load_c(m4_path)
    ok = True
    first = "u" if "u" in a else "tau"  # the thruster demo prints "C u"
    for key in (first, "eta", "loop"):
        if key not in a or key not in b:
            print(f"compare-c: FAIL line 'C {key}' missing")
            ok = False
    if not ok:
        return 1
    d_tau = max(abs(x - y) for x, y in zip(a[first], b[first]))
    d_eta = max(abs(x - y) for x, y in zip(a["eta"], b["eta"]))
    ev_a, ev_b = sum(a["loop"]), sum(b["loop"])
    print(f"compare-c: max |d {first}| = {d_tau:.4f}, max |d eta| = {d_eta:.4f}, "
          f"events host {ev_a:.0f} / m4 {ev_b:.0f}")
    ok = d_tau <= TIGHT and d_eta <= 0.01 and abs(ev_a - ev_b) <= E_EVENTS_REL * ev_a
    print("compare-c: " + ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--c":
        return main_c(sys.argv[2], sys.argv[3])
    channels = 6
    args = sys.argv[1:]
    if args and args[0] == "--thr8":
        channels, args = 8, args[1:]
    if len(args) != 2:
        print(__doc__)
        return 2
    host, host_s = load(args[0], channels)
    m4, m4_s = load(args[1], channels)
    ok = True

    def fail(msg):
        nonlocal ok
        ok = False
        print("compare: FAIL " + msg)

    for tag in ("E", "D"):
        a, b = host.get(tag, []), m4.get(tag, [])
        if len(a) != 101 or len(b) != 101:
            fail(f"{tag}: expected 101 trace lines, host {len(a)}, m4 {len(b)}")
            continue
        max_eta, first_eta_diff, first_count_diff, max_count_diff = 0.0, None, None, 0
        for (ta, ea, ca), (tb, eb, cb) in zip(a, b):
            if ta != tb:
                fail(f"{tag}: time mismatch {ta} vs {tb}")
                break
            d = max(abs(x - y) for x, y in zip(ea, eb))
            max_eta = max(max_eta, d)
            cd = max(abs(x - y) for x, y in zip(ca, cb))
            max_count_diff = max(max_count_diff, cd)
            if cd and first_count_diff is None:
                first_count_diff = ta
            if d > TIGHT and first_eta_diff is None:
                first_eta_diff = ta
        ev_a, ev_b = sum(a[-1][2]), sum(b[-1][2])
        print(f"compare: {tag}: max |d eta| = {max_eta:.4f} (first > {TIGHT} at "
              f"{first_eta_diff} s), event counts first differ at {first_count_diff} s "
              f"(max |d count| {max_count_diff}), events host {ev_a} / m4 {ev_b}")
        if tag == "D":
            if max_eta > TIGHT:
                fail(f"D: |d eta| {max_eta} > {TIGHT}")
            if max_count_diff:
                fail("D: event counts differ")
        else:
            if max_eta > E_ETA:
                fail(f"E: |d eta| {max_eta} > {E_ETA}")
            if abs(ev_a - ev_b) > E_EVENTS_REL * ev_a:
                fail(f"E: events {ev_a} vs {ev_b} differ by more than {E_EVENTS_REL:.0%}")
        tol = TIGHT if tag == "D" else E_RMS
        for key in ("rms_pos", "rms_ang"):
            try:
                va, vb = float(host_s[tag][key]), float(m4_s[tag][key])
            except (KeyError, ValueError):
                fail(f"{tag}: summary {key} missing")
                continue
            print(f"compare: {tag}: {key} host {va:.4f} / m4 {vb:.4f}")
            if abs(va - vb) > tol:
                fail(f"{tag}: {key} differs by more than {tol}")
    print("compare: " + ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
