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
