"""Hypothesis profiles: ``ci`` (the default, quick) and ``thorough`` (on demand).

Select with ``CVREF_PROFILE=thorough python -m pytest``. The oracle tests read the
same profile names for the number of generated cases per registry entry.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

settings.register_profile(
    "ci",
    max_examples=30,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("thorough", max_examples=400, deadline=None)
PROFILE = os.environ.get("CVREF_PROFILE", "ci")
settings.load_profile(PROFILE)
