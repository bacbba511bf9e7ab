"""Paths: closed forms (circle, Fresnel clothoid), projection, ISO 3888 courses, bad input."""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.special import fresnel

from vehdyn.core.errors import ParameterError
from vehdyn.road.paths import circle, clothoid, iso3888_1, iso3888_2, polyline, straight


def test_circle_closed_form() -> None:
    R = 100.0
    p = circle(R, turns=1.0, ds=0.5)
    assert p.length == pytest.approx(2 * math.pi * R, rel=1e-12)
    r = np.hypot(p.x, p.y - R)
    np.testing.assert_allclose(r, R, atol=1e-9)  # exact arcs per step
    s = jnp.linspace(0.0, p.length, 997)
    q = jax.vmap(p.at)(s)
    # linear interpolation between nodes: sagitta ds^2 / (8 R) = 3.1e-4 m at most
    np.testing.assert_allclose(np.hypot(q.x, q.y - R), R, atol=0.5**2 / (8 * R) * 1.01)
    np.testing.assert_allclose(q.psi, s / R, atol=1e-12)
    np.testing.assert_allclose(q.kappa, 1 / R, atol=1e-12)


def test_clothoid_fresnel() -> None:
    L, kc = 80.0, 1 / 50.0
    p = clothoid(L, kc, ds=0.25)
    a = kc / (2 * L)  # psi(s) = a s^2, Eq. (4.27) with s = v t
    s = p.s_grid()
    S, C = fresnel(s * math.sqrt(2 * a / math.pi))
    scale = math.sqrt(math.pi / (2 * a))
    # midpoint-curvature arcs: error O(ds^2 kappa') per step, summed: ~1e-5 m over 80 m
    np.testing.assert_allclose(p.x, scale * C, atol=1e-4)
    np.testing.assert_allclose(p.y, scale * S, atol=1e-4)
    np.testing.assert_allclose(p.psi, a * s**2, atol=1e-9)


def test_projection_inside_scan_no_custom_call() -> None:
    R = 60.0
    p = circle(R, turns=1.0, lead_in=20.0, ds=0.25)
    rng = np.random.default_rng(1)
    ang = rng.uniform(0.1, 6.0, 50)
    off = rng.uniform(-2.0, 2.0, 50)
    px, py = (R - off) * np.sin(ang), R - (R - off) * np.cos(ang)
    guess = 20.0 + R * ang + rng.uniform(-1.5, 1.5, 50)  # guess within 1.5 m
    proj = jax.jit(jax.vmap(lambda x, y, g: p.project(x, y, g)))(px, py, guess)
    np.testing.assert_allclose(proj.e, off, atol=1e-3)  # + = left = towards the centre
    np.testing.assert_allclose(proj.s, 20.0 + R * ang, atol=1e-2)

    def loop(s0):
        def body(s, _):
            return s + 0.5, p.project(-19.0 + s, 0.3, s + 1.0).e

        return jax.lax.scan(body, s0, None, length=20)[1]

    hlo = jax.jit(loop).lower(0.0).as_text()
    assert "custom_call" not in hlo
    np.testing.assert_allclose(jax.jit(loop)(0.0)[:10], 0.3, atol=1e-12)  # on the lead-in


def test_beyond_ends_straight() -> None:
    p = straight(10.0, ds=1.0, psi0=0.5)
    q = p.at(jnp.asarray(15.0))
    assert float(q.x) == pytest.approx(15 * math.cos(0.5))
    q0 = p.at(jnp.asarray(-2.0))
    assert float(q0.y) == pytest.approx(-2 * math.sin(0.5))


def test_polyline_and_doubling_back() -> None:
    p = polyline([0, 10, 20], [0, 0, 5], ds=0.5)
    assert p.length == pytest.approx(10 + math.hypot(10, 5))
    with pytest.raises(ParameterError, match="doubles back at point 2"):
        polyline([0, 10, 20, 15], [0, 0, 0, 0.5])
    with pytest.raises(ParameterError, match="coincide"):
        polyline([0, 1, 1], [0, 0, 0])
    with pytest.raises(ParameterError, match="NaN"):
        polyline([0, math.nan], [0, 1])


@pytest.mark.parametrize(
    ("make", "text"),
    [
        (lambda: circle(0.0), "radius = 0"),
        (lambda: circle(-5.0), "radius = -5"),
        (lambda: clothoid(10.0, 0.0), "kappa_end = 0"),
        (lambda: straight(-1.0), "length = -1"),
        (lambda: iso3888_2(0.0), "vehicle_width = 0"),
    ],
)
def test_bad_geometry(make, text: str) -> None:
    with pytest.raises(ParameterError, match=text):
        make()


def test_iso3888_dimensions() -> None:
    W = 1.8
    c = iso3888_2(W)
    entry, offset, exit_ = c.lanes
    assert entry.width == pytest.approx(1.1 * W + 0.25)
    assert offset.width == pytest.approx(W + 1.0)
    assert exit_.width == pytest.approx(3.0)
    assert offset.y_right - entry.y_left == pytest.approx(1.0)
    assert exit_.x_end - entry.x_start == pytest.approx(61.0)
    assert offset.x_start - entry.x_end == pytest.approx(13.5)
    assert exit_.x_start - offset.x_end == pytest.approx(12.5)
    c1 = iso3888_1(W)
    e1, o1, x1 = c1.lanes
    assert (e1.width, o1.width, x1.width) == pytest.approx(
        (1.1 * W + 0.25, 1.2 * W + 0.25, 1.3 * W + 0.25)
    )
    assert (o1.x_start - e1.x_end, o1.x_end - o1.x_start, x1.x_start - o1.x_end) == pytest.approx(
        (30, 25, 25)
    )
    # the driver's line: a body moving exactly along it (heading = path heading) touches no
    # cone (point cones on the lane boundaries)
    from vehdyn.manoeuvres.metrics import cone_hits, vehicle_corners

    q = jax.vmap(c.path.at)(jnp.asarray(c.path.s_grid()))
    corners = vehicle_corners(q.x, q.y, q.psi, front=2.2, rear=2.5, width=W)
    assert cone_hits(corners, c.cones(), x_end=c.x_end).n_hits == 0
    # no sharper than a cosine from lane centre to lane centre across the gap
    dy = offset.y_centre - entry.y_centre
    assert np.max(np.abs(np.asarray(q.kappa))) < 1.02 * (math.pi / 13.5) ** 2 * dy / 2
    cones = c.cones()
    assert cones.shape[1] == 2
    assert np.any(np.isclose(cones[:, 0], 61.0))


def _line(c):
    q = jax.vmap(c.path.at)(jnp.asarray(c.path.s_grid()))
    return tuple(np.asarray(a) for a in (q.x, q.y, q.psi, q.kappa))


def test_iso3888_2_minimum_curvature_line() -> None:
    W, front, rear = 1.9, 2.1, 2.5
    c = iso3888_2(W, front=front, rear=rear, margin=0.1, sharpness=0.02)
    x, y, psi, kappa = _line(c)
    ds = float(c.path.ds)
    # the sharpness bound of the linear programme: |d kappa / ds| <= 0.02 1/m^2 (the line's
    # curvature is the LP's, interpolated linearly between its 0.5 m nodes: no overshoot)
    assert np.max(np.abs(np.diff(kappa))) / ds <= 0.02 * 1.001
    # every body corner (heading along the line) stays inside the lanes with the margin less
    # the small-angle error of the LP's corners, (W/2)(1 - cos psi) + front (psi - sin psi)
    err = 0.5 * W * (1 - np.cos(np.max(np.abs(psi)))) + 0.01
    for lx, ly in ((front, 0.5 * W), (front, -0.5 * W), (-rear, 0.5 * W), (-rear, -0.5 * W)):
        cx = x + np.cos(psi) * lx - np.sin(psi) * ly
        cy = y + np.sin(psi) * lx + np.cos(psi) * ly
        for lane in c.lanes:
            m = (cx >= lane.x_start) & (cx <= lane.x_end)
            slack = min(0.1, 0.8 * 0.5 * (lane.width - W))  # the LP's margin of the lane
            assert np.all(cy[m] <= lane.y_left - slack + err), lane.name
            assert np.all(cy[m] >= lane.y_right + slack - err), lane.name
    # minimum peak curvature: a wider margin or a lower sharpness bound can only cost
    # curvature (each tightens the LP's feasible set)
    k_peak = np.max(np.abs(kappa))
    for kw in ({"margin": 0.2, "sharpness": 0.02}, {"margin": 0.1, "sharpness": 0.01}):
        k2 = np.max(np.abs(_line(iso3888_2(W, front=front, rear=rear, **kw))[3]))
        assert k2 >= k_peak * (1 - 1e-6), kw
    # and no more than the unconstrained-sharpness optimum plus what the bound costs (measured
    # 0.4 %: the reversal over 2.5 m instead of one node)
    k_free = np.max(
        np.abs(_line(iso3888_2(W, front=front, rear=rear, margin=0.1, sharpness=10.0))[3])
    )
    assert k_free <= k_peak <= 1.02 * k_free
    # a body too wide for the entry lane gets one line naming it
    with pytest.raises(ParameterError, match="no line keeps the body inside") as exc:
        iso3888_2(W, front=front, rear=rear, margin=0.1, sharpness=0.001)
    assert "\n" not in str(exc.value)
