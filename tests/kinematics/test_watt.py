"""Solid axle with Watt-linkage lateral guidance (an extra body eliminated in closed form)."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.optimize import brentq

from tests.kinematics.conftest import TRAVEL, builtin, builtin_sweep
from vehdyn.core.errors import ParameterError
from vehdyn.kinematics import KinematicsError, sweep_travel
from vehdyn.kinematics.suspensions import watt_angle, watt_points

NAME = "coach_rear_watt_axle"
A, L = 0.15, 0.50  # half centre-link length, rod length [m] of the built-in layout


@pytest.fixture(scope="module")
def sweep():
    return builtin_sweep(NAME)


def test_closure_and_rod_lengths(sweep) -> None:
    assert np.abs(sweep.residual).max() < 1e-10  # acceptance limit [m]
    hp = builtin(NAME)
    pts = jax.vmap(lambda q: watt_points(q, hp))(jnp.asarray(sweep.pose))
    body = np.asarray(hp.watt_body)
    # both rods keep their design length (rod 1 closed by the closed-form ψ, rod 2 by Newton)
    for k, end in ((0, pts[1]), (1, pts[2])):
        np.testing.assert_allclose(np.linalg.norm(np.asarray(end) - body[k], axis=1), L, atol=1e-12)
    # the centre link keeps its length (rigid body turning about its pivot)
    np.testing.assert_allclose(
        np.linalg.norm(np.asarray(pts[1]) - np.asarray(pts[2]), axis=1), 2 * A, atol=1e-12
    )


def test_watt_guides_the_axle_on_a_straight_line(sweep) -> None:
    """Parallel travel: the axle moves laterally by far less than behind a Panhard rod of the
    rods' length (s²/2L = 6.4 mm at 80 mm); the centre link turns by ψ from the planar closure
    (L − a sin|ψ|)² + (a cos ψ + s − a)² = L² of the upper rod (s: the
    pivot's rise)."""
    dy = sweep["wc_y"] - sweep["wc_y"][TRAVEL.size // 2]
    panhard = TRAVEL**2 / (2 * L)
    assert np.max(np.abs(dy)) < 0.01 * panhard.max()
    hp = builtin(NAME)
    psi = np.asarray(jax.vmap(lambda q: watt_angle(q, hp))(jnp.asarray(sweep.pose)))
    pivot = np.asarray(jax.vmap(lambda q: watt_points(q, hp)[0])(jnp.asarray(sweep.pose)))
    for k in (0, 8, 24, 32):
        s = pivot[k, 2] - float(hp.watt_pivot[2])  # the pivot's rise (axle pitch included)

        def f(p: float, s: float = s) -> float:
            return (L - A * np.sin(p)) ** 2 + (A * np.cos(p) + s - A) ** 2 - L**2

        exp = brentq(f, 1e-6, 0.3)
        # the axle's pitch also tilts the centre link's axis out of the y-z plane, a
        # second-order change of ψ: 1 % allowed
        assert abs(psi[k]) == pytest.approx(exp, rel=0.01)


def test_watt_errors() -> None:
    hp = builtin(NAME)
    with pytest.raises(ParameterError, match=r"WattAxleHardpoints\.watt_end"):
        hp.replace(watt_end=[[0.0, 0.0, 0.7]])
    with pytest.raises(ParameterError, match=r"WattAxleHardpoints\.link_names"):
        hp.replace(link_names="a, b, c")
    # beyond the rods' reach: 0.35 m of parallel travel with 0.5 m rods and a 0.3 m centre link
    with pytest.raises(KinematicsError, match=r"solid_axle_watt: loop closure failed"):
        sweep_travel(hp, np.linspace(-0.35, 0.35, TRAVEL.size))
