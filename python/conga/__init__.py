"""conga: conformal geometric algebra for robotics and the cooperative dual-task space.

The C++ library compiled as one extension (``conga._core``, nanobind); see docs/python.md.
"""
from ._core import *  # noqa: F401,F403
