"""Helper shared by the input tests: a call refused with a ValueError, and at once."""

import time

import pytest


def refused(call, limit_s):
    """Run ``call`` expecting a ValueError; return it, checking it came within ``limit_s`` seconds."""
    t0 = time.perf_counter()
    with pytest.raises(ValueError) as info:
        call()
    assert time.perf_counter() - t0 < limit_s
    return info.value
