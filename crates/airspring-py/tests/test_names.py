"""The prose list of configurations in `sweep`'s docstring names every name of the
native module's list (issue 20: `law2-relative` and `law2-accel` were missing)."""

from __future__ import annotations

import airspring


def test_sweep_names_every_configuration():
    doc = airspring.sweep.__doc__
    for name in airspring.CONFIGURATIONS:
        assert f'``"{name}"``' in doc, name
