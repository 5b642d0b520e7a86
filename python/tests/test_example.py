"""examples/python/euler_loop.py runs headless and tracks its reference."""
import os
import re
import subprocess
import sys


def test_euler_loop_example(source_dir, tmp_path):
    png = tmp_path / "euler_loop.png"
    out = subprocess.run([sys.executable, str(source_dir / "examples/python/euler_loop.py"),
                          "--no-show", "--duration", "100", "--out", str(png)],
                         capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"),
                         check=True).stdout
    assert png.stat().st_size > 10000
    match = re.search(r"final position error ([0-9.eE+-]+) m", out)
    assert match, out
    # Scenario 1's helix over its 100 s: every axis within the paper's position level at the
    # end (Sec. 5.2.1: 0.05 m), so the norm of the three is within sqrt(3) times that.
    assert float(match.group(1)) <= 0.05 * 3**0.5
    sent = re.search(r"updates sent (\d+) of (\d+)", out)
    assert sent, out
    assert 6 <= int(sent.group(1)) < int(sent.group(2))  # the gate holds some samples
