"""One test per registry entry: the candidate stays within its tier against the oracle.

Generated from :func:`cvref.conformance.entries`; nothing about an op is declared here.
Every entry runs in CI (the oracles are installed there); a missing oracle is an error.
"""

from __future__ import annotations

import pytest

from cvref.conformance import check_entry, registered
from tests.conftest import PROFILE

ENTRIES = registered()


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.name for e in ENTRIES])
def test_entry_within_tier(entry):
    result = check_entry(entry, profile=PROFILE)
    assert result.n_cases > 0
    assert result.passed, f"{entry.name} [{entry.tier}] {result.status}: {result.message}"


def test_every_compat_function_is_registered():
    import cvref.compat.colour as co
    import cvref.compat.opencv as cv
    import cvref.compat.skimage as sk

    registered = {(e.oracle, e.compat) for e in ENTRIES if e.compat}
    for oracle, module in (("opencv", cv), ("skimage", sk), ("colour", co)):
        missing = [
            n
            for n in module.__all__
            # classes (CLAHE) are checked through their factory (createCLAHE)
            if callable(getattr(module, n))
            and not isinstance(getattr(module, n), type)
            and (oracle, n) not in registered
        ]
        assert not missing, f"compat {oracle} functions without a registry entry: {missing}"


def test_non_exact_tiers_explain_themselves():
    for e in ENTRIES:
        if str(e.tier) != "exact":
            assert len(e.reason) > 20, e.name
