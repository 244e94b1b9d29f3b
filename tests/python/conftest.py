"""Shared fixtures of the Python binding tests: the C++ reference output and common objects."""
import glob
import os
import subprocess

import numpy as np
import pytest

import conga

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _reference_program():
    """The C++ reference program built beside the extension (python/CMakeLists.txt)."""
    explicit = os.environ.get("CONGA_PYTHON_REFERENCE")
    if explicit:
        return explicit
    paths = sorted(glob.glob(os.path.join(REPO, "build", "python", "*", "reference_path.txt")))
    if not paths:
        raise RuntimeError(
            "conga_python_reference not found: build the package with `pip install .` from the "
            "repository (build/python/<tag>/) or set CONGA_PYTHON_REFERENCE")
    with open(paths[-1]) as f:
        return f.read().strip()


@pytest.fixture(scope="session")
def ref():
    """name -> float64 array, every bit as the C++ program computed it."""
    out = subprocess.run([_reference_program()], check=True, capture_output=True, text=True)
    values = {}
    for line in out.stdout.splitlines():
        name, *numbers = line.split()
        values[name] = np.array([float.fromhex(x) for x in numbers])
    assert len(values) > 50
    return values


@pytest.fixture(scope="session")
def ref_sim():
    """The iLQR and experiment-D part of the C++ reference (`--ilqr`), as `ref`."""
    out = subprocess.run([_reference_program(), "--ilqr"], check=True, capture_output=True,
                         text=True)
    values = {}
    for line in out.stdout.splitlines():
        name, *numbers = line.split()
        values[name] = np.array([float.fromhex(x) for x in numbers])
    return values


@pytest.fixture(scope="session")
def reference_program():
    return _reference_program()


@pytest.fixture
def panda():
    return conga.franka_panda()


@pytest.fixture
def rig():
    return conga.dual_panda_rig()


def same_bits(actual, expected):
    """True when both arrays hold the same float64 values bit for bit (shape-independent)."""
    a = np.ascontiguousarray(actual, dtype=np.float64).ravel()
    e = np.ascontiguousarray(expected, dtype=np.float64).ravel()
    return a.shape == e.shape and np.array_equal(a.view(np.uint64), e.view(np.uint64))
