"""Characteristic tables: Hermite lookup accuracy, continuity, file round trip, errors."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from tests.kinematics.conftest import TRAVEL, builtin, builtin_sweep
from vehdyn.core.errors import ConfigError, ParameterError
from vehdyn.core.params import stack_params
from vehdyn.kinematics import (
    KinematicTable,
    load_table,
    lookup,
    lookup_channel,
    save_table,
    sweep_travel,
    table_from_sweep,
)


def _cubic_table() -> KinematicTable:
    x = np.linspace(-0.1, 0.1, 11)
    f = 0.3 + 2.0 * x - 5.0 * x**2 + 40.0 * x**3
    df = 2.0 - 10.0 * x + 120.0 * x**2
    return KinematicTable(
        x0=-0.1,
        dx=0.02,
        values=np.stack([f, -f]),
        slopes=np.stack([df, -df]),
        channels="a, b",
        units="m, m",
        variable="travel",
        mechanism="test",
    )


def test_hermite_is_exact_for_cubics_and_linear_outside() -> None:
    t = _cubic_table()
    look = jax.jit(jax.vmap(lambda x: lookup(t, x)))
    x = np.linspace(-0.1, 0.1, 57)
    f = 0.3 + 2.0 * x - 5.0 * x**2 + 40.0 * x**3
    np.testing.assert_allclose(np.asarray(look(x))[:, 0], f, atol=1e-14)
    np.testing.assert_allclose(np.asarray(look(x))[:, 1], -f, atol=1e-14)
    # beyond the grid: the end value continued with the end slope
    xo = np.array([0.13, -0.15])
    x_end = np.array([0.1, -0.1])
    f_end = 0.3 + 2.0 * x_end - 5.0 * x_end**2 + 40.0 * x_end**3
    df_end = 2.0 - 10.0 * x_end + 120.0 * x_end**2
    np.testing.assert_allclose(
        np.asarray(look(xo))[:, 0], f_end + df_end * (xo - x_end), atol=1e-14
    )


def test_lookup_is_c1_at_nodes() -> None:
    t = _cubic_table()
    d = jax.jit(jax.grad(lambda x: lookup(t, x)[0]))
    for node in (-0.04, 0.06, 0.1, -0.1):
        left, right = float(d(node - 1e-12)), float(d(node + 1e-12))
        assert left == pytest.approx(right, abs=1e-9)


def test_lookup_matches_solver_between_nodes() -> None:
    """Table on the 5-mm test grid vs loops closed half-way between the nodes.

    Hermite error ~ h^4 max|f''''| / 384 with spline slopes (O(h^3)); for toe and camber curves
    of these axles that is below 1e-7 rad, for positions below 1e-8 m.
    """
    name = "midsize_front_double_wishbone"
    table = table_from_sweep(builtin_sweep(name))
    mid = TRAVEL + 0.5 * (TRAVEL[1] - TRAVEL[0])
    mid[-1] = TRAVEL[-1] - 0.25 * (TRAVEL[1] - TRAVEL[0])
    mid = np.sort(mid)
    exact = sweep_travel(builtin(name), mid)
    look = jax.jit(jax.vmap(lambda x: lookup(table, x)))(jnp.asarray(mid))
    for ch, tol in (("toe", 1e-7), ("camber", 1e-7), ("wc_y", 1e-8), ("spring_length", 1e-8)):
        got = np.asarray(look)[:, table.index(ch)]
        np.testing.assert_allclose(got, exact[ch], atol=tol, err_msg=ch)


def test_lookup_vmapped_over_corners_and_jitted() -> None:
    """Stacked tables of four corners inside one jitted function (the vehicle-model use)."""
    t = table_from_sweep(builtin_sweep("midsize_front_double_wishbone"), ("toe", "camber"))
    tables = stack_params([t, t, t, t])
    travel = jnp.array([-0.03, 0.0, 0.02, 0.05])
    got = jax.jit(jax.vmap(lookup))(tables, travel)
    for i in range(4):
        np.testing.assert_allclose(got[i], lookup(t, travel[i]), atol=1e-15)
    assert float(lookup_channel(t, "camber", 0.0)) == pytest.approx(-0.0087, abs=1e-12)


def test_file_round_trip(tmp_path) -> None:
    table = table_from_sweep(builtin_sweep("compact_front_mcpherson"))
    _csv_path, json_path = save_table(table, tmp_path / "front", source="test")
    back = load_table(tmp_path / "front.csv")
    assert back.names == table.names
    assert back.mechanism == "mcpherson"
    np.testing.assert_array_equal(back.values, table.values)
    np.testing.assert_array_equal(back.slopes, table.slopes)
    assert float(back.x0) == float(table.x0)
    assert float(back.dx) == pytest.approx(float(table.dx), rel=1e-12)
    # a broken header or format is reported with the file name
    json_path.write_text(json_path.read_text().replace("vehdyn-kinematics/1", "other/2"))
    with pytest.raises(ConfigError, match=r"front\.json: format = 'other/2'"):
        load_table(tmp_path / "front")


def test_table_validation() -> None:
    t = _cubic_table()
    with pytest.raises(ParameterError, match=r"KinematicTable\.channels"):
        t.replace(channels="a")
    with pytest.raises(ParameterError, match="not in table"):
        t.index("toe")
    with pytest.raises(ParameterError, match=r"KinematicTable\.dx = -0\.02"):
        t.replace(dx=-0.02)
