"""Fuzz suite for bad input (issue 19): every mutated file or option ends in one clean line.

``make test`` runs a few hundred derandomised examples (``VEHDYN_FUZZ_EXAMPLES`` unset);
``make fuzz`` runs ``tests/fuzz/profile.py`` (>= 10 000 cases, the result in docs/fuzz.md).
See ``tests/fuzz/cases.py`` for the mutations and the checked contract: exit code 2, one line,
no traceback, the offending key or option named, nothing written.
"""

from __future__ import annotations

import os
import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.fuzz.cases import check, cli_case, yaml_case

_N = int(os.environ.get("VEHDYN_FUZZ_EXAMPLES", "0"))


def _fuzz(n: int) -> settings:
    return settings(
        max_examples=n,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.too_slow],
    )


@_fuzz(_N or 200)
@given(st.randoms(use_true_random=False))
def test_mutated_yaml_files_fail_cleanly(rng: random.Random) -> None:
    case = yaml_case(rng)
    why = check(case)
    assert why is None, f"{case.describe()}: {why}"


@_fuzz(_N or 120)
@given(st.randoms(use_true_random=False))
def test_mutated_cli_options_fail_cleanly(rng: random.Random) -> None:
    case = cli_case(rng)
    why = check(case)
    assert why is None, f"{case.describe()}: {why}"


def test_an_empty_optional_list_is_not_drawn_as_bad_input() -> None:
    # ``plot: []`` means the default channels (a valid file): drawn as "bad", case 91 of the
    # profile became a full 10 s chassis run and a false failure
    from tests.fuzz.cases import _bad_value

    assert [] not in [_bad_value(random.Random(i), ["v_x"], "plot") for i in range(100)]
    # for a required list an empty one stays a bad value
    assert [] in [_bad_value(random.Random(i), [0.0, 1.0], "t") for i in range(100)]


def _busy(seconds: float) -> None:
    import time

    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        pass


def test_a_case_over_its_time_limit_is_a_runaway_not_an_internal_error(monkeypatch) -> None:
    # the alarm's exception must pass the CLI's catch-all for bugs (exit 1, "internal error");
    # the limit is CPU time: 1.5 s of work over a limit of 1 s
    import vehdyn.cli.commands.list as list_command
    from tests.fuzz import cases

    monkeypatch.setattr(cases, "CASE_TIMEOUT_S", 1)
    monkeypatch.setattr(list_command, "run", lambda args: _busy(1.5))
    why = check(cases.Case("slow", ["list"]))
    assert why is not None
    assert why.startswith("runaway"), why


def test_the_time_limit_is_cpu_time_with_a_wall_clock_backstop(monkeypatch) -> None:
    # a starved case (waiting, no CPU used) is no runaway below WALL_FACTOR x the limit ...
    import time

    import vehdyn.cli.commands.list as list_command
    from tests.fuzz import cases

    monkeypatch.setattr(cases, "CASE_TIMEOUT_S", 1)
    monkeypatch.setattr(cases, "WALL_FACTOR", 3)
    monkeypatch.setattr(list_command, "run", lambda args: time.sleep(1.5))
    why = check(cases.Case("idle", ["list"]))
    assert why is None or not why.startswith("runaway"), why
    # ... and one beyond it is
    monkeypatch.setattr(list_command, "run", lambda args: time.sleep(3.5))
    why = check(cases.Case("stuck", ["list"]))
    assert why is not None
    assert why.startswith("runaway"), why
