"""The Python examples' claims (each script exits 0 only when its claims hold)."""
import os
import subprocess
import sys

import pytest

from conftest import REPO

EXAMPLES = ["reach_point.py", "reach_circle.py", "reach_plane.py", "align_axes.py"]


@pytest.mark.parametrize("script", EXAMPLES)
def test_example_claims_hold(script):
    path = os.path.join(REPO, "examples", "python", script)
    run = subprocess.run([sys.executable, path], capture_output=True, text=True, timeout=120,
                         cwd=os.path.dirname(os.path.abspath(__file__)))
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Claim holds." in run.stdout


def test_balance_plate_claims_hold():
    """Experiment D from Python over 4.6 s (the duration of the C++ program's test): lift, hold
    and the push at 3 s with its recovery second are all judged."""
    path = os.path.join(REPO, "examples", "python", "balance_plate.py")
    run = subprocess.run([sys.executable, path, "--duration", "4.6"], capture_output=True,
                         text=True, timeout=300, cwd=os.path.dirname(os.path.abspath(__file__)))
    assert run.returncode == 0, run.stdout + run.stderr
    assert "claims: hold" in run.stdout and "not judged" not in run.stdout, run.stdout
    # An absurd push or plate ends with failed claims and a status, not a crash or a NaN.
    for args in (["--push", "1", "1e6", "0", "0", "0.5", "0.2", "--duration", "1.5"],
                 ["--plate-mass", "300", "--duration", "2"]):
        run = subprocess.run([sys.executable, path] + args, capture_output=True, text=True,
                             timeout=120)
        assert run.returncode == 1, args + [run.stdout, run.stderr]
        assert "claims: FAIL" in run.stdout and "nan" not in run.stdout, run.stdout
    for bad in (["--duration", "-1"], ["--plant", "bogus"], ["--push", "3", "1", "0", "0", "1", "1"],
                ["--push", "1", "1", "0"], ["--plate-mass", "0"], ["--duration", "nan"]):
        run = subprocess.run([sys.executable, path] + bad, capture_output=True, text=True,
                             timeout=60)
        assert run.returncode == 2, run.stdout + run.stderr
