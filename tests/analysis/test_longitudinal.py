"""Sections 3.1-3.3: axle loads, tilting/friction limits, single-axle drive and braking, brake
force distribution.  Printed numbers of the notes are rounded to two digits, hence abs=0.005."""

import jax
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn import ParameterError
from vehdyn.analysis import longitudinal as lo
from vehdyn.core.units import G_NOTES

MU, H, L = 1.0, 0.55, 2.5  # Figs 3.4, 3.5
PRINTED = 0.005  # the notes print two decimals


def _a(load_share_rear):
    """a1, a2 for a static load distribution a2/(a1+a2)."""
    a2 = load_share_rear * L
    return L - a2, a2


@pytest.mark.parametrize(("share", "ref"), [(0.4, 0.77), (0.5, 0.64)])
def test_rwd_printed_range(share, ref):
    a1, a2 = _a(share)
    assert float(lo.max_acceleration_rwd(MU, a1, a2, H)) == pytest.approx(ref, abs=PRINTED)


@pytest.mark.parametrize(("share", "ref"), [(0.55, 0.45), (0.60, 0.49)])
def test_fwd_printed_range(share, ref):
    a1, a2 = _a(share)
    assert float(lo.max_acceleration_fwd(MU, a1, a2, H)) == pytest.approx(ref, abs=PRINTED)


# which end belongs to which: front-only braking -0.51 at a2/L = 0.4 (little front load) and
# -0.77 at 0.6; rear-only braking -0.49 at 0.4 and -0.33 at 0.6.
@pytest.mark.parametrize(("share", "ref"), [(0.4, -0.51), (0.6, -0.77)])
def test_front_braking_printed_range(share, ref):
    a1, a2 = _a(share)
    assert float(lo.max_deceleration_front_braking(MU, a1, a2, H)) == pytest.approx(
        ref, abs=PRINTED
    )


@pytest.mark.parametrize(("share", "ref"), [(0.4, -0.49), (0.6, -0.33)])
def test_rear_braking_printed_range(share, ref):
    a1, a2 = _a(share)
    assert float(lo.max_deceleration_rear_braking(MU, a1, a2, H)) == pytest.approx(ref, abs=PRINTED)


def test_tilting_cap_binds_for_rwd_on_high_friction():
    # mu h > a1 + a2 would make (3.20) infinite; the tilting limit a2/h caps it
    a1, a2, h = 1.2, 1.3, 0.6
    raw = lo.max_acceleration_rwd(5.0, a1, a2, h, cap=False)
    assert float(lo.max_acceleration_rwd(5.0, a1, a2, h)) == pytest.approx(a2 / h)
    assert float(raw) > a2 / h
    # front braking on mu = 3: -a1/h binds
    assert float(lo.max_deceleration_front_braking(3.0, a1, a2, h)) == pytest.approx(-a1 / h)


def test_rwd_is_a_fixed_point_of_3_19():
    a1, a2, mu = 1.3, 1.2, 0.9
    v = float(lo.max_acceleration_rwd(mu, a1, a2, H))
    m = 1000.0
    _, F_z2 = lo.axle_loads(m, a1, a2, H, v * G_NOTES)
    assert m * v * G_NOTES == pytest.approx(mu * float(F_z2), rel=1e-12)


def test_axle_loads_satisfy_equilibrium_3_7_and_3_10():
    m, a1, a2, h, vdot, al = 1200.0, 1.1, 1.4, 0.5, -3.0, 0.1
    F_AR, D1, D2 = 300.0, 150.0, 250.0
    F1, F2 = (
        float(f) for f in lo.axle_loads(m, a1, a2, h, vdot, grade=al, F_AR=F_AR, F_D1=D1, F_D2=D2)
    )
    Fx = m * vdot + m * G_NOTES * np.sin(al) + F_AR  # first line of (3.7)/(3.10)
    assert pytest.approx(m * G_NOTES * np.cos(al), rel=1e-12) == F1 - D1 + F2 - D2
    assert (F1 - D1) * a1 - (F2 - D2) * a2 + Fx * h == pytest.approx(0.0, abs=1e-9)


def test_axle_loads_match_printed_3_8_where_it_is_exact():
    m, a1, a2, h, al = 1000.0, 1.2, 1.3, 0.55, 0.2
    L_ = a1 + a2
    for vdot in (0.0,):  # (3.8) as printed is exact at vdot = 0 on a grade
        F1, _ = lo.axle_loads(m, a1, a2, h, vdot, grade=al)
        printed = m * G_NOTES * np.cos(al) * (a2 / L_ - h / L_ * (vdot / G_NOTES + np.tan(al)))
        assert float(F1) == pytest.approx(printed, rel=1e-12)
    # and on a level road (3.5) for any vdot
    F1, F2 = lo.axle_loads(m, a1, a2, h, 4.0)
    assert float(F1) == pytest.approx(m * G_NOTES * (a2 / L_ - h / L_ * 4.0 / G_NOTES))
    assert float(F2) == pytest.approx(m * G_NOTES * (a1 / L_ + h / L_ * 4.0 / G_NOTES))


def test_tilting_limits_make_an_axle_load_vanish():
    m, a1, a2, h, al = 1000.0, 1.2, 1.3, 0.55, -0.15
    lower, upper = lo.tilting_limits(a1, a2, h, grade=al)
    F1, _ = lo.axle_loads(m, a1, a2, h, float(upper) * G_NOTES, grade=al)
    _, F2 = lo.axle_loads(m, a1, a2, h, float(lower) * G_NOTES, grade=al)
    assert float(F1) == pytest.approx(0.0, abs=1e-8)
    assert float(F2) == pytest.approx(0.0, abs=1e-8)
    lo0, up0 = lo.tilting_limits(a1, a2, h)
    assert (float(lo0), float(up0)) == pytest.approx((-a1 / h, a2 / h))


def test_friction_limits():
    al = 0.1
    lower, upper = lo.friction_limits(0.8, grade=al)
    assert float(upper) == pytest.approx(0.8 * np.cos(al) - np.sin(al))  # (3.17)
    assert float(lower) == pytest.approx(-0.8 * np.cos(al) - np.sin(al))
    m = 1000.0
    lower, upper = lo.friction_limits(1.0, m=m, F_AR=500.0, F_D1=981.0, F_D2=981.0)  # (3.18)
    assert float(upper) == pytest.approx(1.2 - 500.0 / (m * G_NOTES))
    assert float(lower) == pytest.approx(-1.2 - 500.0 / (m * G_NOTES))


def test_optimal_distribution_sums_and_equal_skid_resistance():
    a1, a2, h = 1.2, 1.3, 0.55
    z = np.linspace(-a1 / h, a2 / h, 41)
    f1, f2 = (np.asarray(f) for f in lo.optimal_force_distribution(z, a1, a2, h))
    np.testing.assert_allclose(f1 + f2, z, atol=1e-14)  # (3.25)
    F1, F2 = (np.asarray(f) / (1.0 * G_NOTES) for f in lo.axle_loads(1.0, a1, a2, h, z * G_NOTES))
    inner = slice(1, -1)  # equal utilisation F_x / F_z = vdot/g = nu mu (3.26), (3.29)
    np.testing.assert_allclose(f1[inner] / F1[inner], z[inner], atol=1e-12)
    np.testing.assert_allclose(f2[inner] / F2[inner], z[inner], atol=1e-12)
    # at the tilting limits the lifting axle delivers nothing (Fig. 3.6)
    assert f2[0] == pytest.approx(0.0, abs=1e-14)
    assert f1[-1] == pytest.approx(0.0, abs=1e-14)


def test_initial_gradient_3_32_to_3_34():
    a1, a2, h = 1.2, 1.3, 0.55
    d1 = jax.grad(lambda z: lo.optimal_force_distribution(z, a1, a2, h)[0])
    d2 = jax.grad(lambda z: lo.optimal_force_distribution(z, a1, a2, h)[1])
    z = -0.4
    assert float(d1(z)) == pytest.approx((a2 / h - 2 * z) * h / (a1 + a2))  # (3.32)
    assert float(d2(z)) == pytest.approx((a1 / h + 2 * z) * h / (a1 + a2))  # (3.33)
    assert float(d2(0.0) / d1(0.0)) == pytest.approx(float(lo.optimal_initial_gradient(a1, a2)))


def _lock_by_search(dist, mu, a1, a2, h):
    """Brute force: smallest z on a fine B1 grid where an axle reaches mu F_z."""
    L_ = a1 + a2
    B1 = np.linspace(0.0, 2.0, 200001)
    B2 = np.asarray(lo.brake_forces(dist, B1))
    z = B1 + B2
    front = mu * (a2 / L_ + h / L_ * z) <= B1
    rear = mu * (a1 / L_ - h / L_ * z) <= B2
    k = int(np.argmax(front | rear))
    return z[k], bool(front[k])


@pytest.mark.parametrize(
    "dist",
    [
        lo.BrakeDistribution.constant(0.7),
        lo.BrakeDistribution(k1=0.6, B1_knee=0.25, k2=0.0),
        lo.BrakeDistribution(k1=0.6, B1_knee=0.25, k2=0.2),
    ],
    ids=["constant", "limited", "reduced"],
)
@pytest.mark.parametrize("mu", [0.3, 0.8, 1.1])
def test_lock_deceleration_matches_brute_force(dist, mu):
    a1, a2, h = 1.1, 1.4, 0.55
    z, front = lo.lock_deceleration(dist, mu, a1, a2, h)
    z_ref, front_ref = _lock_by_search(dist, mu, a1, a2, h)
    assert float(z) == pytest.approx(z_ref, abs=2e-5)  # grid step 1e-5 in B1
    assert bool(front) == front_ref
    assert float(z) <= mu + 1e-12  # never beyond the optimal distribution (3.29)


def test_constant_distribution_on_optimal_curve_reaches_mu():
    # a constant distribution crosses the optimal curve at z* where phi1 = F_z1/(m g); there z = mu
    a1, a2, h = 1.1, 1.4, 0.55
    L_ = a1 + a2
    mu = 0.7
    phi1 = a2 / L_ + h / L_ * mu
    z, _ = lo.lock_deceleration(lo.BrakeDistribution.constant(phi1), mu, a1, a2, h)
    assert float(z) == pytest.approx(mu, rel=1e-12)


@settings(max_examples=40, deadline=None)
@given(
    share=st.floats(0.3, 0.7),
    mu=st.floats(0.1, 1.5),
    h=st.floats(0.3, 1.0),
)
def test_single_axle_limits_bounded_by_friction(share, mu, h):
    a1, a2 = _a(share)
    # a single driven/braked axle can never beat both axles at mu (3.17)
    assert (
        float(lo.max_acceleration_rwd(mu, a1, a2, h)) <= mu + 1e-12
        or float(lo.max_acceleration_rwd(mu, a1, a2, h)) <= a2 / h + 1e-12
    )
    assert float(lo.max_acceleration_fwd(mu, a1, a2, h)) < mu
    assert float(lo.max_deceleration_rear_braking(mu, a1, a2, h)) > -mu
    assert float(lo.max_deceleration_front_braking(mu, a1, a2, h)) >= -max(mu, a1 / h) - 1e-12


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: lo.max_acceleration_rwd(0.0, 1.2, 1.3, 0.5), "mu = 0 [-]: expected > 0"),
        (lambda: lo.axle_loads(1000.0, -1.0, 1.3, 0.5, 0.0), "a1 = -1 [m]: expected > 0"),
        (lambda: lo.tilting_limits(1.2, 1.3, float("nan")), "h = nan"),
        (lambda: lo.BrakeDistribution.constant(1.2), "front_share = 1.2 [-]: expected < 1"),
        (
            lambda: lo.BrakeDistribution(k1=0.5, B1_knee=0.3, k2=0.8),
            "BrakeDistribution.k2 = 0.8 [-]: expected <= k1",
        ),
    ],
)
def test_bad_input_fails_with_clear_message(call, message):
    with pytest.raises(ParameterError, match=message.replace("[", r"\[").replace("]", r"\]")):
        call()
