"""Parameter pytrees: validation, immutability, JAX registration, batches."""

from __future__ import annotations

import dataclasses

import jax
import numpy as np
import pytest

from tests.core.models import OscParams
from vehdyn import ParameterError, param, parameters, stack_params, vary
from vehdyn.core.params import describe


@parameters
class Nested:
    osc: OscParams = param("", "a nested sub-system")
    gain: float = param("-", "gain", ge=0, le=1)
    mode: str = param("", "a static option", static=True)


@parameters
class Ordered:
    lo: float = param("m", "lower", gt=0)
    hi: float = param("m", "upper", gt=0)

    def _validate(self) -> None:
        if not np.all(self.lo < self.hi):
            self._fail("hi", f"> lo = {float(np.min(self.lo)):g}")


def test_valid_construction_and_units() -> None:
    p = OscParams(m=2.0, c=3.0, d=0.0)
    assert float(p.m) == 2.0
    rows = {r["name"]: r for r in describe(OscParams)}
    assert rows["c"]["unit"] == "N/m"
    assert rows["m"]["bounds"] == {"gt": 0}


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"m": -1.0, "c": 1.0, "d": 0.0}, "OscParams.m = -1 [kg]: expected > 0"),
        ({"m": 1.0, "c": 0.0, "d": 0.0}, "OscParams.c = 0 [N/m]: expected > 0"),
        ({"m": 1.0, "c": 1.0, "d": -0.5}, "OscParams.d = -0.5 [N s/m]: expected >= 0"),
        (
            {"m": float("nan"), "c": 1.0, "d": 0.0},
            "OscParams.m = nan [kg]: expected a finite number",
        ),
        (
            {"m": "heavy", "c": 1.0, "d": 0.0},
            "OscParams.m = 'heavy' [kg]: expected a number or array of numbers, got a string",
        ),
    ],
)
def test_bad_values_name_field_value_and_expectation(kwargs: dict, message: str) -> None:
    with pytest.raises(ParameterError) as err:
        OscParams(**kwargs)
    assert str(err.value) == message


def test_no_defaults_missing_field_is_an_error() -> None:
    with pytest.raises(TypeError, match="d"):
        OscParams(m=1.0, c=1.0)  # type: ignore[call-arg]


def test_defaults_are_refused_at_class_definition() -> None:
    with pytest.raises(TypeError, match="may not have defaults"):

        @parameters
        class Bad:
            a: float = dataclasses.field(default=1.0)


def test_cross_field_validation() -> None:
    Ordered(lo=1.0, hi=2.0)
    with pytest.raises(ParameterError, match=r"Ordered.hi = 0.5 \[m\]: expected > lo = 1"):
        Ordered(lo=1.0, hi=0.5)


def test_frozen_and_replace_revalidates() -> None:
    p = OscParams(m=1.0, c=1.0, d=0.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.m = 2.0  # type: ignore[misc]
    assert float(p.replace(m=5.0).m) == 5.0
    with pytest.raises(ParameterError):
        p.replace(m=0.0)


def test_pytree_roundtrip_nested_and_static() -> None:
    p = Nested(osc=OscParams(m=1.0, c=2.0, d=3.0), gain=0.5, mode="fast")
    leaves, tree = jax.tree_util.tree_flatten(p)
    assert len(leaves) == 4  # m, c, d, gain; mode is metadata
    q = jax.tree_util.tree_unflatten(tree, [leaf * 2 for leaf in leaves])
    assert isinstance(q, Nested)
    assert q.mode == "fast"
    assert float(q.osc.c) == 4.0


def test_jit_and_grad_through_params() -> None:
    p = OscParams(m=2.0, c=3.0, d=0.0)

    @jax.jit
    def energy(q: OscParams) -> jax.Array:
        return 0.5 * q.c * q.m**2

    g = jax.grad(energy)(p)
    assert isinstance(g, OscParams)
    np.testing.assert_allclose(g.c, 0.5 * 4.0)
    np.testing.assert_allclose(g.m, 3.0 * 2.0)
    # replace with a tracer works inside transformations (validation is skipped there)
    assert jax.grad(lambda c: p.replace(c=c).c * 2.0)(1.0) == 2.0


def test_stack_and_vary_validate_every_variant() -> None:
    p = OscParams(m=1.0, c=1.0, d=0.0)
    b = vary(p, c=[1.0, 2.0, 3.0])
    assert b.c.shape == (3,)
    assert b.m.shape == (3,)
    with pytest.raises(ParameterError, match=r"OscParams\.c = -2"):
        vary(p, c=[1.0, -2.0])
    s = stack_params([p, p.replace(d=1.0)])
    np.testing.assert_array_equal(s.d, [0.0, 1.0])
    with pytest.raises(ParameterError, match="variant 1"):
        stack_params([p, Ordered(lo=1.0, hi=2.0)])


def test_array_fields_validated_elementwise() -> None:
    with pytest.raises(ParameterError, match=r"OscParams.c\[1\] = -1 \[N/m\]"):
        OscParams(m=1.0, c=np.array([1.0, -1.0]), d=0.0)


def test_check_choice_names_the_option_and_refuses_any_other_value() -> None:
    from vehdyn.core.errors import ConfigError
    from vehdyn.core.params import check_choice

    check_choice("X.mode", "a", ("a", "b"))  # an allowed value: no error
    for bad in ("c", True, 1, None, ["a"], np.array(["a", "b"]), "a\x1b"):
        with pytest.raises(ParameterError, match=r"^X\.mode = .*: expected one of a, b$") as info:
            check_choice("X.mode", bad, ("a", "b"))
        assert "\x1b" not in str(info.value)  # control characters escaped
    # a value matches only its own type: True is not the allowed 1, 1.0 not the allowed 1
    check_choice("n", 1, (1, 2))
    for bad in (True, 1.0):
        with pytest.raises(ParameterError, match=r"^n = .*: expected one of 1, 2$"):
            check_choice("n", bad, (1, 2))
    with pytest.raises(ConfigError, match=r"^--x = 'z': expected one of a$"):
        check_choice("--x", "z", ("a",), error=ConfigError)
