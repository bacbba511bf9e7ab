"""Bus steering linkage (Fig. 1.7): closure, symmetry, small-angle transmission, errors."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.core.errors import ParameterError
from vehdyn.io.config import load_params
from vehdyn.kinematics import BusSteeringParams, KinematicsError, bus_steering
from vehdyn.kinematics import bus_linkage as bus
from vehdyn.kinematics.data import BUS_STEERING, hardpoint_path
from vehdyn.kinematics.geometry import ackermann_outer_angle

N = 21  # one grid length for every call: one compilation of the sweep


@pytest.fixture(scope="module")
def coach() -> BusSteeringParams:
    return load_params(BusSteeringParams, hardpoint_path(BUS_STEERING[0]))


@pytest.fixture(scope="module")
def res(coach):
    return bus_steering(coach, n=N)


def _symmetric(p: BusSteeringParams) -> BusSteeringParams:
    """The coach with a steering box whose vertical shaft and steer lever copy the left lever
    arm's steer arm: steer link, Pitman arm and steer arm form a parallelogram (δ_G = δ_H), and
    the rest of the linkage is mirror-symmetric, so the whole layout is symmetric."""
    piv = np.array([2.2, 0.45, 0.6])
    arm = np.asarray(p.lever_steer_joint) - np.asarray(p.lever_pivot)
    return p.replace(pitman_pivot=piv, pitman_axis=[0.0, 0.0, 1.0], pitman_end=piv + arm)


def test_closure_residual_over_the_steering_range(coach) -> None:
    dl = jnp.linspace(-float(coach.lock_angle), float(coach.lock_angle), N)
    ang, _, resid = (np.asarray(v) for v in bus._sweep(coach, dl))
    assert np.max(np.abs(resid)) < 1e-10  # the acceptance limit CLOSURE_TOL [m]
    # the coupling link forms a parallelogram (equal forward arms, transverse link): both lever
    # arms turn by the same angle at every position (exact up to the Newton tolerance)
    np.testing.assert_allclose(ang[:, 1], ang[:, 0], atol=1e-12)


def test_coach_characteristics(res) -> None:
    i0 = N // 2
    assert res.delta_left[i0] == pytest.approx(0.0, abs=1e-14)
    left = res.delta_L > 0
    assert np.all(res.delta_left[left] + res.delta_right[left] > 0)  # δ_L > 0 steers left
    assert np.all(np.abs(res.delta_inner) >= np.abs(res.delta_outer))  # toe-out in turns
    # coach data: inner wheel 45 ... 55 deg at either lock (notes 1.3.1: up to 55 deg),
    # overall ratio 15 ... 25
    assert 45.0 < np.degrees(res.delta_inner[-1]) < 55.0
    assert 45.0 < -np.degrees(res.delta_inner[0]) < 55.0
    assert np.all((res.ratio > 15.0) & (res.ratio < 25.0))
    # Δδ1 = δ1^a − δ1^A with (4.4) evaluated at the actual inner angle
    exp = res.delta_outer - ackermann_outer_angle(res.delta_inner, 6.0, 2.05)
    np.testing.assert_allclose(res.ackermann_deviation, exp, atol=1e-15)
    # the layout keeps |Δδ1| below 1 deg up to 40 deg inner angle (its design goal)
    small = np.abs(res.delta_inner) < np.radians(40.0)
    assert np.max(np.abs(res.ackermann_deviation[small])) < np.radians(1.0)


def test_symmetric_layout_gives_symmetric_locks(coach) -> None:
    p = _symmetric(coach)
    r = bus_steering(p, n=N)
    # right wheel at +δ_L is the mirror image of the left wheel at -δ_L
    np.testing.assert_allclose(r.delta_right, -r.delta_left[::-1], atol=1e-12)
    assert r.delta_inner[-1] == pytest.approx(-r.delta_inner[0], abs=1e-12)
    np.testing.assert_allclose(r.ratio, r.ratio[::-1], rtol=1e-10)
    # parallelogram steer stage: the lever arm turns exactly with the Pitman arm
    ang = np.asarray(bus._sweep(p, jnp.asarray(r.delta_L))[0])
    np.testing.assert_allclose(ang[:, 0], r.rack, atol=1e-12)


def test_small_angle_transmission_matches_lever_arm_ratios(coach, res) -> None:
    """dδ1/dδ_H at the centre = product of the links' effective lever-arm ratios (virtual
    power of each rigid link) times dδ/dθ = e_S^(3) (heading of a wheel turned about an
    inclined kingpin); the overall ratio is i_box over the mean of both wheels."""
    p = coach
    steer = bus.link_transmission(
        p.pitman_pivot, p.pitman_axis, p.pitman_end, p.lever_pivot, p.lever_axis,
        p.lever_steer_joint,
    )  # fmt: skip
    # link along x, normal to both arms and axes: the plain arm-length ratio 0.25 / 0.20
    assert steer == pytest.approx(0.25 / 0.20, rel=1e-12)
    drag = bus.link_transmission(
        p.lever_pivot, p.lever_axis, p.lever_drag_joint, p.kingpin_point, p.kingpin_axis,
        p.arm_joint,
    )  # fmt: skip
    e_s = np.asarray(p.kingpin_axis) / np.linalg.norm(p.kingpin_axis)
    d1 = steer * drag * e_s[2]
    # implicit derivatives d(angles)/dδ_L from the (already compiled) sweep, at δ_L = 0
    dl = jnp.linspace(-float(p.lock_angle), float(p.lock_angle), N)
    jac = np.asarray(bus._sweep(p, dl)[1])[N // 2] * float(p.box_ratio)
    assert jac[0] == pytest.approx(steer, rel=1e-10)
    assert jac[4] == pytest.approx(d1, rel=1e-10)
    assert jac[5] == pytest.approx(d1, rel=1e-10)  # mirror-symmetric wheel side
    # the public differentiable solve (custom_root, reverse mode) gives the same implicit
    # derivative as the sweep's explicit -F_z^-1 F_h, at the centre and at a steered position
    grad = jax.jit(jax.grad(lambda h: bus.bus_steering_solve(p, h)[4]))
    assert float(grad(0.0)) == pytest.approx(d1, rel=1e-10)
    k = N - 3
    d_sweep = np.asarray(bus._sweep(p, dl)[1])[k, 4] * float(p.box_ratio)
    assert float(grad(float(dl[k]) / float(p.box_ratio))) == pytest.approx(d_sweep, rel=1e-10)
    # exact implicit derivative in the sweep: i = i_box / (dδ_mean/dδ_H)
    assert res.ratio[N // 2] == pytest.approx(float(p.box_ratio) / d1, rel=1e-10)


def test_beyond_reach_names_the_link(coach) -> None:
    # 25 rad at the steering wheel: Pitman arm 68 deg, 1.25 sin 68° > 1 -- the steer stage
    # cannot close; the message names the angle and the link with the largest residual
    names = "|".join(bus.BUS_CONSTRAINTS)
    msg = rf"failed at steering-wheel angle -1432 deg: constraint '({names})' residual"
    with pytest.raises(KinematicsError, match=msg):
        bus_steering(coach, 25.0, n=N)


def test_validation(coach) -> None:
    with pytest.raises(ParameterError, match=r"BusSteeringParams\.kingpin_axis"):
        coach.replace(kingpin_axis=[0.0, 0.1, -1.0])
    with pytest.raises(ParameterError, match=r"BusSteeringParams\.arm_joint"):
        coach.replace(arm_joint=[0.0, 1.0])


def test_cli_bus_steering(tmp_path, capsys) -> None:
    from vehdyn.cli.main import main

    out = tmp_path / "bus"
    rc = main(["kinematics", BUS_STEERING[0], "--out", str(out), "--rack-points", str(N)])
    assert rc == 0
    table = np.loadtxt(out / f"{BUS_STEERING[0]}_steering.csv", delimiter=",", skiprows=1)
    assert table.shape == (N, 7)
    assert (out / f"{BUS_STEERING[0]}_steering.png").is_file()
    text = capsys.readouterr().out
    assert "inner_angle_left_lock" in text
    main(["kinematics", "--list"])
    assert "coach_bus_steering  (bus steering linkage)" in capsys.readouterr().out
