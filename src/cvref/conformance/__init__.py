"""The conformance layer: registry, tiers, runner, reports and benchmarks.

Only this layer imports the oracles, lazily. Entries live in
``cvref/conformance/entries/<topic>.py``; ``cvref conform`` runs them and writes the
report, ``cvref bench`` times them, and ``tests/oracle`` asserts them.
"""

from cvref.conformance._compare import Comparison, compare
from cvref.conformance._registry import (
    Bench,
    Case,
    Entry,
    OracleMissing,
    register,
    registered,
    resolve,
)
from cvref.conformance._runner import PROFILES, EntryResult, check_entry
from cvref.conformance._tiers import Close, Divergent, Exact, Lsb, Tier

__all__ = [
    "PROFILES",
    "Bench",
    "Case",
    "Close",
    "Comparison",
    "Divergent",
    "Entry",
    "EntryResult",
    "Exact",
    "Lsb",
    "OracleMissing",
    "Tier",
    "check_entry",
    "compare",
    "register",
    "registered",
    "resolve",
]
