"""Analytic roads: heights, unit normals against closed forms, obstacles, friction patches."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn.core.errors import ParameterError
from vehdyn.road import (
    Bump,
    Cleat,
    FlatRoad,
    InclinedPlane,
    MuFunction,
    MuSplit,
    MuZone,
    Pothole,
    Ramp,
    SineRoad,
    Step,
    TrackView,
)
from vehdyn.road.analytic import smooth_ramp, smooth_step

PLANE = InclinedPlane(z0=0.3, grade=0.08, cross_slope=-0.03, mu=1.0)
SINE = SineRoad(amplitude=0.02, wavelength=3.0, heading=0.4, phase=0.3, mu=1.0)
XS = np.linspace(-5.0, 5.0, 41)
YS = np.linspace(-2.0, 2.0, 41)

coords = st.floats(-50.0, 50.0, allow_nan=False)

# compiled once per road type (the road is a pytree argument): keeps the examples cheap
NORMAL = jax.jit(lambda road, x, y: road.normal(x, y))


def test_inclined_plane_height_and_normal():
    np.testing.assert_allclose(PLANE.height(XS, YS), 0.3 + 0.08 * XS - 0.03 * YS, rtol=1e-14)
    n_ref = np.array([-0.08, 0.03, 1.0]) / np.sqrt(1 + 0.08**2 + 0.03**2)
    np.testing.assert_allclose(PLANE.normal(XS, YS), np.broadcast_to(n_ref, (41, 3)), rtol=1e-14)


def test_sine_normal_matches_closed_form():
    k = 2 * np.pi / 3.0
    arg = k * (np.cos(0.4) * XS + np.sin(0.4) * YS) + 0.3
    zx = 0.02 * k * np.cos(arg) * np.cos(0.4)
    zy = 0.02 * k * np.cos(arg) * np.sin(0.4)
    n_ref = np.stack([-zx, -zy, np.ones_like(zx)], -1) / np.sqrt(1 + zx**2 + zy**2)[:, None]
    np.testing.assert_allclose(SINE.normal(XS, YS), n_ref, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(SINE.height(XS, YS), 0.02 * np.sin(arg), rtol=1e-13, atol=1e-16)
    # the analytic gradient equals automatic differentiation of the height
    gx = jax.vmap(jax.grad(SINE.height, argnums=0))(jnp.asarray(XS), jnp.asarray(YS))
    np.testing.assert_allclose(gx, zx, rtol=1e-12, atol=1e-16)


ROADS = {
    "flat": FlatRoad(mu=1.0),
    "plane": PLANE,
    "sine": SINE,
    "bump": Bump(x0=1.0, length=0.5, bump_height=0.05, mu=1.0),
    "step": Step(x0=0.0, step_height=0.04, edge=0.1, mu=1.0),
    "ramp": Ramp(x0=0.0, length=2.0, ramp_height=0.1, edge=0.2, mu=1.0),
    "cleat": Cleat(x0=0.0, length=0.1, cleat_height=0.02, edge=0.02, mu=1.0),
    "pothole": Pothole(x0=0.0, length=0.6, y_center=0.0, width=0.5, depth=0.05, edge=0.1, mu=1.0),
}


@pytest.mark.parametrize("name", list(ROADS))
@settings(max_examples=25, deadline=None)
@given(x=coords, y=coords)
def test_normals_unit_length_and_upward(name, x, y):
    n = np.asarray(NORMAL(ROADS[name], x, y))
    assert n.shape == (3,)
    assert np.linalg.norm(n) == pytest.approx(1.0, abs=1e-12)
    assert n[2] > 0


@pytest.mark.parametrize("name", list(ROADS))
def test_vectorised_jittable_and_differentiable(name):
    road = ROADS[name]
    x = jnp.linspace(-1.0, 3.0, 17)
    h = jax.jit(lambda r, a, b: r.height(a, b))(road, x, 0.1)
    assert h.shape == (17,)
    n = jax.jit(lambda r, a, b: r.normal(a, b))(road, x, jnp.zeros((17,)))
    assert n.shape == (17, 3)
    mu = road.friction(x[:, None], jnp.zeros((1, 5)))
    assert mu.shape == (17, 5)
    g = jax.jit(jax.vmap(jax.grad(lambda a: road.height(a, 0.1))))(x)
    assert np.all(np.isfinite(np.asarray(g)))
    h_b, _n_b = road.height_and_normal(x, 0.1)
    np.testing.assert_allclose(h_b, h, rtol=1e-14)


def test_obstacle_shapes():
    bump = ROADS["bump"]
    assert float(bump.z(1.25)) == pytest.approx(0.05)
    assert float(bump.z(0.99)) == 0.0
    assert float(bump.z(1.51)) == 0.0
    step = ROADS["step"]
    assert float(step.z(-0.051)) == 0.0
    assert float(step.z(0.051)) == pytest.approx(0.04)
    assert float(step.z(0.0)) == pytest.approx(0.02)
    sharp = Step(x0=0.0, step_height=0.04, edge=0.0, mu=1.0)
    assert float(sharp.z(-1e-9)) == 0.0
    assert float(sharp.z(0.0)) == pytest.approx(0.04)
    ramp = ROADS["ramp"]
    assert float(ramp.z(1.0)) == pytest.approx(0.05, rel=1e-12)  # middle: linear part
    assert float(ramp.dz_ds(1.0)) == pytest.approx(0.05, rel=1e-12)  # slope h/L
    assert float(ramp.z(5.0)) == pytest.approx(0.1, rel=1e-12)  # level after the ramp
    cleat = ROADS["cleat"]
    assert float(cleat.z(0.05)) == pytest.approx(0.02)
    assert float(cleat.z(0.2)) == 0.0
    pot = ROADS["pothole"]
    assert float(pot.height(0.3, 0.0)) == pytest.approx(-0.05)
    assert float(pot.height(0.3, 0.5)) == 0.0
    # Track view: z(s) = height(s, y0) and Eq. (5.4) ż = dz/ds · v
    tv = TrackView(surface=SINE, y0=0.5)
    assert float(tv.z(1.3)) == pytest.approx(float(SINE.height(1.3, 0.5)))
    assert float(tv.z_dot(1.3, 20.0)) == pytest.approx(20.0 * float(SINE.gradient(1.3, 0.5)[0]))


def test_smoothed_edges_are_c1():
    u = jnp.linspace(-0.2, 0.2, 4001)
    e = 0.1
    s = np.asarray(smooth_step(u, e))
    ds = np.asarray(jax.jit(jax.vmap(jax.grad(lambda a: smooth_step(a, e))))(u))
    assert np.all(np.diff(s) >= 0)
    assert ds.max() == pytest.approx(np.pi / (2 * e), rel=1e-6)  # peak slope of the half sine
    assert np.max(np.abs(np.diff(ds))) < 0.02 * ds.max()  # no jump in the slope
    # smooth_ramp is the integral of smooth_step
    r = np.asarray(smooth_ramp(u, e))
    np.testing.assert_allclose(np.gradient(r, u), s, atol=2e-4)


def test_friction_patches():
    split = MuSplit(base=PLANE, y_split=0.0, mu_left=1.0, mu_right=0.3, edge=0.2)
    np.testing.assert_allclose(split.friction(0.0, jnp.array([1.0, -1.0, 0.0])), [1.0, 0.3, 0.65])
    assert float(split.height(1.0, 2.0)) == float(PLANE.height(1.0, 2.0))
    zone = MuZone(base=split, x_min=10.0, x_max=20.0, y_min=-5.0, y_max=5.0, mu_zone=0.1, edge=0.0)
    np.testing.assert_allclose(
        zone.friction(jnp.array([15.0, 25.0, 25.0]), jnp.array([1.0, 1.0, -1.0])), [0.1, 1.0, 0.3]
    )
    fn = MuFunction(base=PLANE, mu_fn=_mu_wet)
    np.testing.assert_allclose(fn.friction(jnp.array([0.0, 100.0]), 0.0), [1.0, 0.5])


def _mu_wet(x, y):
    return 1.0 - 0.5 * jnp.clip(x / 100.0, 0.0, 1.0) + 0.0 * y


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (
            lambda: Step(x0=0.0, step_height=0.1, edge=-0.1, mu=1.0),
            r"Step.edge = -0.1 \[m\]: expected >= 0",
        ),
        (
            lambda: Ramp(x0=0.0, length=1.0, ramp_height=0.1, edge=2.0, mu=1.0),
            r"Ramp.edge = 2 \[m\]: expected <= length",
        ),
        (lambda: FlatRoad(mu=0.0), r"FlatRoad.mu = 0 \[-\]: expected > 0"),
        (
            lambda: MuZone(
                base=PLANE, x_min=1.0, x_max=0.0, y_min=0.0, y_max=1.0, mu_zone=0.1, edge=0.0
            ),
            r"MuZone.x_max = 0 \[m\]: expected > x_min",
        ),
        (
            lambda: SineRoad(
                amplitude=0.01, wavelength=float("nan"), heading=0.0, phase=0.0, mu=1.0
            ),
            r"SineRoad.wavelength = nan",
        ),
    ],
)
def test_invalid_parameters(make, match):
    with pytest.raises(ParameterError, match=match):
        make()


def test_track_plane_normal_eq_2_23():
    from vehdyn.road.contact import track_plane_normal, track_point

    # wheel at x = 3, y = 0.2; contact-patch half length 0.1 m, tire width 0.2 m (Eq. (2.21))
    c = jnp.array([3.0, 0.2, 0.0])
    left, right, front = (
        c + jnp.array([0, 0.1, 0]),
        c - jnp.array([0, 0.1, 0]),
        c + jnp.array([0.1, 0, 0]),
    )
    # on a plane the three-point normal is the exact normal
    n = track_plane_normal(PLANE, left, right, front)
    np.testing.assert_allclose(n, PLANE.normal(3.0, 0.2), rtol=1e-13)
    p = track_point(PLANE, jnp.array([1.0, 2.0, 9.0]))
    np.testing.assert_allclose(p, [1.0, 2.0, float(PLANE.height(1.0, 2.0))])
    # a sharp 2 cm step between R/L (x = 3) and F (x = 3.1): the plane tilts by atan(0.02/0.1)
    step = Step(x0=3.05, step_height=0.02, edge=0.0, mu=1.0)
    n = np.asarray(track_plane_normal(step, left, right, front))
    assert np.linalg.norm(n) == pytest.approx(1.0)
    assert np.arctan2(-n[0], n[2]) == pytest.approx(np.arctan(0.2), rel=1e-12)
    assert abs(n[1]) < 1e-15
    # batched wheels
    nb = track_plane_normal(
        PLANE, jnp.stack([left] * 4), jnp.stack([right] * 4), jnp.stack([front] * 4)
    )
    assert nb.shape == (4, 3)


def test_batched_road_parameters():
    # a batch of bumps (vehdyn.vary) evaluated with vmap: roads are parameter pytrees
    from vehdyn import vary

    bumps = vary(ROADS["bump"], bump_height=[0.01, 0.02, 0.05])
    z = jax.vmap(lambda b: b.z(1.25))(bumps)
    np.testing.assert_allclose(z, [0.01, 0.02, 0.05])
    dz = jax.grad(lambda h: ROADS["bump"].replace(bump_height=h).z(1.1))(0.05)
    assert float(dz) == pytest.approx(0.5 * (1 - np.cos(2 * np.pi * 0.2)))
