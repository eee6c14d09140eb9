"""No registered op modifies its inputs: every candidate is called on the drawn
arguments themselves (not copies) and the arguments are compared afterwards."""

from __future__ import annotations

import copy
import warnings

import pytest
from hypothesis import given, settings

from cvref.conformance import registered, resolve
from cvref.conformance._registry import bound
from cvref.conformance._runner import same_inputs

ENTRIES = registered()


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.name for e in ENTRIES])
def test_candidate_leaves_inputs_untouched(entry):
    candidate = bound(entry, resolve(entry.candidate))

    @settings(max_examples=10)
    @given(entry.cases())
    def check(case):
        inputs = {k: v for k, v in case.kwargs.items() if k not in entry.outputs}
        before = copy.deepcopy((case.args, inputs))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            candidate(*case.args, **case.kwargs)
        assert same_inputs((case.args, inputs), before), f"{entry.name} modified {case.describe()}"

    check()


def test_same_inputs_sees_a_change():
    import numpy as np

    a = np.zeros((2, 2))
    b = a.copy()
    assert same_inputs((a,), (b,))
    b[0, 0] = np.nan
    assert not same_inputs((a,), (b,))
    assert same_inputs((b,), (b.copy(),))
    assert not same_inputs({"k": 1}, {"k": 2})
