"""Combined forces, slips, radii and torques of the TMeasy tire (notes, sections 2.2-2.8)."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.tire.conftest import tire_params
from vehdyn.tire import (
    TMeasyParams,
    bore_torque,
    camber_slip,
    characteristic,
    characteristics_at,
    combined_forces,
    contact_length,
    normalised_trail,
    rolling_radius,
    rolling_radius_exact,
    self_aligning_torque,
    slips,
    static_deflection,
)


@jax.jit
def _forces(sx, sy, Fz, p, mu, sg):
    f = combined_forces(sx, sy, Fz, p, mu, sg)
    c = f.char
    Fx1 = characteristic(sx, c.dF0x, c.sMx, c.FMx, c.sSx, c.FSx)
    Fy1 = characteristic(sy, c.dF0y, c.sMy, c.FMy, c.sSy, c.FSy)
    return f.F_x, f.F_y, f.F, Fx1, Fy1, jnp.maximum(c.FMx, c.FMy), jnp.maximum(c.FSx, c.FSy)


@jax.jit
def _grads(sx, sy, Fz, p, mu, sg):
    def fx(a):
        return combined_forces(a[0], a[1], a[2], p, a[3], a[4]).F_x

    def fy(a):
        return combined_forces(a[0], a[1], a[2], p, a[3], a[4]).F_y

    a = jnp.stack([sx, sy, Fz, mu, sg])
    return jax.grad(fx)(a), jax.grad(fy)(a)


_slip = st.floats(-2.0, 2.0, allow_nan=False)


@settings(max_examples=40, deadline=None)
@given(
    tire_params(),
    _slip,
    _slip,
    st.floats(0.0, 3.0),
    st.floats(0.3, 1.2),
    st.floats(-0.05, 0.05),
)
def test_envelope_pure_slip_symmetry_and_gradients(
    p: TMeasyParams, sx: float, sy: float, q: float, mu: float, sg: float
) -> None:
    Fz = q * float(p.Fz_N)
    Fx, Fy, F, Fx1, Fy1, FM, FS = (np.asarray(v) for v in _forces(sx, sy, Fz, p, mu, sg))
    # envelope: the combined force never exceeds the largest curve maximum of both directions
    # (FM; the load-interpolated FS may exceed FM away from the data loads)
    assert np.hypot(Fx, Fy) <= max(FM, FS) * (1 + 1e-12) + 1e-9
    np.testing.assert_allclose(np.hypot(Fx, Fy), F, rtol=1e-12, atol=1e-9)
    # the force opposes the sliding: same signs as the slips
    assert Fx * sx >= 0.0
    assert Fy * (sy + sg) >= 0.0
    # pure slip reproduces the 1-D curves of the load and friction exactly
    px = np.asarray(_forces(sx, 0.0, Fz, p, mu, 0.0)[0])
    py = np.asarray(_forces(0.0, sy, Fz, p, mu, 0.0)[1])
    np.testing.assert_allclose(px, Fx1, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(py, Fy1, rtol=1e-12, atol=1e-9)
    # odd symmetry in both slips
    m = np.asarray(_forces(-sx, -sy, Fz, p, mu, -sg)[:2])
    np.testing.assert_allclose(m, [-Fx, -Fy], rtol=1e-12, atol=1e-9)
    # gradients finite everywhere (slips, load, friction, camber)
    for g in _grads(sx, sy, Fz, p, mu, sg):
        assert np.all(np.isfinite(np.asarray(g)))


def test_gradients_at_zero_slip_and_zero_load(car: TMeasyParams) -> None:
    gx, gy = _grads(0.0, 0.0, car.Fz_N, car, 1.0, 0.0)
    # driving and cornering stiffness at the origin, no cross coupling
    np.testing.assert_allclose(gx[:2], [car.dF0x_N, 0.0], rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(gy[:2], [0.0, car.dF0y_N], rtol=1e-13, atol=1e-9)
    for g in (*_grads(0.0, 0.0, 0.0, car, 1.0, 0.0), *_grads(0.3, -0.2, 0.0, car, 1.0, 0.0)):
        assert np.all(np.isfinite(np.asarray(g)))
    F = _forces(0.3, -0.2, 0.0, car, 1.0, 0.0)
    assert float(F[0]) == 0.0
    assert float(F[1]) == 0.0


def test_digressive_load_influence(car: TMeasyParams) -> None:
    # Fig. 4.15: at a fixed slip angle the side force grows less than proportionally with load
    sy = jnp.tan(jnp.deg2rad(jnp.array([1.0, 2.0, 4.0, 6.0])))
    F1 = np.asarray(_forces(0.0, sy, car.Fz_N, car, 1.0, 0.0)[1])
    F2 = np.asarray(_forces(0.0, sy, 2.0 * car.Fz_N, car, 1.0, 0.0)[1])
    assert np.all(F2 > F1)
    assert np.all(F2 < 2.0 * F1)


def test_combined_reduces_forces(car: TMeasyParams) -> None:
    # Fig. 2.14: longitudinal slip reduces the side force at the same slip angle and vice versa
    sy = np.tan(np.deg2rad(4.0))
    Fy0 = float(_forces(0.0, sy, car.Fz_N, car, 1.0, 0.0)[1])
    Fy = np.asarray(_forces(jnp.array([0.02, 0.06, 0.15]), sy, car.Fz_N, car, 1.0, 0.0)[1])
    assert np.all(np.diff(np.concatenate([[Fy0], Fy])) < 0)


def test_slips_closed_form_and_standstill(car: TMeasyParams) -> None:
    r_D = 0.3
    vN = float(car.v_N)
    sx, sy = slips(20.0, -1.0, 25.0 / r_D, r_D, car)
    np.testing.assert_allclose(sx, 5.0 / (25.0 + vN), rtol=1e-15)  # driving, Eq. (2.51)
    np.testing.assert_allclose(sy, 1.0 / (25.0 + vN), rtol=1e-15)  # Eq. (2.53)
    sx, sy = slips(20.0, 0.0, 20.0 / r_D, r_D, car)
    assert float(sx) == 0.0  # free rolling
    sx, _ = slips(20.0, 0.0, 0.0, r_D, car)
    np.testing.assert_allclose(sx, -20.0 / vN)  # locked wheel: finite, large
    # standstill: zero slip, finite gradients in every argument
    assert [float(v) for v in slips(0.0, 0.0, 0.0, r_D, car)] == [0.0, 0.0]
    g = jax.jacfwd(lambda a: jnp.stack(slips(a[0], a[1], a[2], r_D, car)))(jnp.zeros(3))
    assert np.all(np.isfinite(np.asarray(g)))


def test_rolling_radius_and_contact_length(car: TMeasyParams) -> None:
    r0 = float(car.r0)
    dr = jnp.array([1e-3, 5e-3, 2e-2])
    np.testing.assert_allclose(rolling_radius(dr, car), r0 - dr / 3.0, rtol=1e-15)
    # (2.5) vs (2.6): r_D,exact - r_D,(2.6) = -r0 (dr/r0)^2 / 45 + O(dr^3)
    diff = np.asarray(rolling_radius_exact(dr, car) - rolling_radius(dr, car))
    np.testing.assert_allclose(diff * 45.0 * r0 / np.asarray(dr) ** 2, -1.0, rtol=0.02)
    # (2.47) exactly and (2.48) asymptotically
    L = np.asarray(contact_length(dr, r0))
    np.testing.assert_allclose(L**2, 8 * r0 * dr - 4 * dr**2, rtol=1e-13)
    np.testing.assert_allclose(L[0] ** 2 / (8 * r0 * dr[0]), 1.0, rtol=2e-3)
    assert float(contact_length(0.0, r0)) == 0.0
    assert float(jax.grad(contact_length)(0.0, r0)) == 0.0
    # the car tire at nominal load: about 0.14 m contact length, "approximately 20 x 20 cm"
    dz = static_deflection(car.Fz_N, car)
    assert 0.1 < float(contact_length(dz, r0)) < 0.25


def test_trail_shape(car: TMeasyParams) -> None:
    nL0, s0, sE = 0.18, 0.2, 0.8
    f = jax.jit(normalised_trail)
    np.testing.assert_allclose(f(0.0, nL0, s0, sE), nL0, rtol=1e-15)
    assert float(f(s0, nL0, s0, sE)) == 0.0
    assert float(f(sE, nL0, s0, sE)) == 0.0
    assert float(f(1.5, nL0, s0, sE)) == 0.0
    s = jnp.linspace(s0 + 1e-3, sE - 1e-3, 50)
    assert np.all(np.asarray(f(s, nL0, s0, sE)) < 0.0)  # negative lobe
    np.testing.assert_allclose(f(-0.3, nL0, s0, sE), f(0.3, nL0, s0, sE), rtol=1e-15)
    d = jax.vmap(jax.grad(normalised_trail), in_axes=(0, None, None, None))
    h = 1e-7
    dd = np.asarray(d(jnp.array([s0 - h, s0 + h, sE - h, sE + h]), nL0, s0, sE))
    w = s0 / sE
    np.testing.assert_allclose(dd[:2], -nL0 * (1 - w) / s0, rtol=1e-5)  # C¹ at s_y^0
    np.testing.assert_allclose(dd[2:], 0.0, atol=1e-5)  # C¹ at s_y^E
    # self-aligning torque: restoring (opposite sign to F_y) at small slip, Eq. (2.55)
    fc = combined_forces(0.0, 0.02, car.Fz_N, car)
    L = contact_length(static_deflection(car.Fz_N, car), car.r0)
    M = float(self_aligning_torque(fc, L))
    np.testing.assert_allclose(
        M,
        -float(normalised_trail(0.02, car.nL0_N, car.sy0_N, car.syE_N)) * float(L) * float(fc.F_y),
        rtol=1e-13,
    )
    assert M < 0.0


def test_bore_torque_linear_and_limit(car: TMeasyParams) -> None:
    r_D, Om = 0.3, 10.0
    fc = combined_forces(0.0, 0.0, car.Fz_N, car)
    wn = 1e-3
    M = float(bore_torque(wn, Om, r_D, fc, car))
    b = float(car.b)
    expect = b * b / 12.0 * float(car.dF0x_N) * (-wn) / (r_D * Om + float(car.v_N))  # (2.73)
    np.testing.assert_allclose(M, expect, rtol=1e-13)
    Mmax = 0.25 * b * float(car.FSx_N)  # (2.75)
    wns = jnp.linspace(-50.0, 50.0, 101)
    for Om_ in (0.0, 1.0, 50.0):
        Mb = np.asarray(bore_torque(wns, Om_, r_D, fc, car))
        assert np.all(np.abs(Mb) <= Mmax * (1 + 1e-14))
        assert np.all(np.isfinite(Mb))


def test_camber_slip_and_force(car: TMeasyParams) -> None:
    r_D, Om, L = 0.3, 60.0, 0.14
    g = np.deg2rad(2.0)
    sg = float(camber_slip(Om, g, r_D, L, car))
    np.testing.assert_allclose(sg, -Om * np.sin(g) * L / 2 / (r_D * Om + float(car.v_N)) / 3)
    # small camber, no slip: F_y = dF0y s_y^gamma (2.67), up to the curvature of the curve
    Fy = float(_forces(0.0, 0.0, car.Fz_N, car, 1.0, sg)[1])
    np.testing.assert_allclose(Fy, float(car.dF0y_N) * sg, rtol=0.02)
    # with the global inclination the camber part fades where the tire slides (Fig. 2.10),
    # keeps its sign, and vanishes at the maximum of the curve (no headroom left)
    sy = jnp.array([0.0, 0.05, 0.1, 0.6, float(car.sMy_N)])
    d = np.asarray(
        _forces(0.0, sy, car.Fz_N, car, 1.0, sg)[1] - _forces(0.0, sy, car.Fz_N, car, 1.0, 0.0)[1]
    )
    assert np.all(d[:4] < 0.0)
    assert np.all(np.diff(np.abs(d[:3])) < 0.0)
    assert abs(d[3]) < 0.5 * abs(d[0])
    np.testing.assert_allclose(d[4], 0.0, atol=1e-9)
    # characteristics of the load at hand are finite for any load, also extreme ones
    c = characteristics_at(jnp.array([0.0, 1e-9, 1e5, 1e7]), car)
    assert all(np.all(np.isfinite(np.asarray(v))) for v in c)
