"""Loop closure, symmetry, analytic cases and Jacobians of the suspension mechanisms."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from tests.kinematics.conftest import TRAVEL, builtin, builtin_sweep
from vehdyn.core.errors import ParameterError
from vehdyn.kinematics import (
    ArmHardpoints,
    DoubleWishboneHardpoints,
    KinematicsError,
    MultiLinkHardpoints,
    corner_channels,
    mechanism_for,
    mirror,
    solve_pose,
    sweep_rack,
    sweep_travel,
)
from vehdyn.kinematics.data import list_hardpoints
from vehdyn.kinematics.sweep import channel_names


@pytest.mark.parametrize("name", list_hardpoints())
def test_closure_residual_over_travel(name: str) -> None:
    """Every built-in axle closes to < 1e-10 m over ±80 mm (the acceptance limit of issue 8)."""
    res = builtin_sweep(name)
    assert np.abs(res.residual).max() < 1e-10
    assert np.all(np.isfinite(np.stack(list(res.values.values()))))
    # the design pose is reproduced at zero travel
    i0 = int(np.argmin(np.abs(TRAVEL)))
    np.testing.assert_allclose(res.pose[i0], 0.0, atol=1e-13)
    hp = builtin(name)
    assert res["toe"][i0] == pytest.approx(float(hp.toe0), abs=1e-13)
    assert res["camber"][i0] == pytest.approx(float(hp.camber0), abs=1e-13)


@pytest.mark.parametrize("name", ["midsize_front_double_wishbone", "compact_front_mcpherson"])
def test_mirror_symmetry(name: str) -> None:
    """The right corner, solved on its own from mirrored hardpoints, mirrors the left one."""
    left = builtin_sweep(name)
    right = sweep_travel(mirror(builtin(name)), TRAVEL)
    for ch in ("toe", "camber", "wc_x", "wc_z", "cp_z", "roll_center_z", "spring_length"):
        np.testing.assert_allclose(right[ch], left[ch], atol=1e-12, err_msg=ch)
    for ch in ("wc_y", "cp_y", "axis_x", "axis_z", "steer"):
        np.testing.assert_allclose(right[ch], -left[ch], atol=1e-12, err_msg=ch)
    for ch in ("caster", "kingpin", "lever_d", "n_K", "r_S"):
        np.testing.assert_allclose(right[ch], left[ch], atol=1e-12, err_msg=ch)


def _parallel_dw(**changes: object) -> DoubleWishboneHardpoints:
    """Equal, parallel, horizontal wishbones (0.4 m) and a parallel equal tie rod."""
    kw = {
        "lower_front": [0.15, 0.38, 0.15],
        "lower_rear": [-0.15, 0.38, 0.15],
        "lower_outer": [0.0, 0.78, 0.15],
        "upper_front": [0.15, 0.38, 0.45],
        "upper_rear": [-0.15, 0.38, 0.45],
        "upper_outer": [0.0, 0.78, 0.45],
        "tie_inner": [-0.15, 0.38, 0.30],
        "tie_outer": [-0.15, 0.78, 0.30],
        "wheel_center": [0.0, 0.85, 0.30],
        "spring_body": [0.0, 0.55, 0.70],
        "spring_arm": [0.0, 0.6, 0.15],
        "damper_body": [0.02, 0.55, 0.70],
        "damper_arm": [0.02, 0.6, 0.15],
        "toe0": 0.002,
        "camber0": -0.01,
        "r_static": 0.30,
    }
    kw.update(changes)
    return DoubleWishboneHardpoints(**kw)


def test_parallel_equal_wishbones_keep_camber() -> None:
    """A parallelogram linkage translates the carrier: camber and toe stay at their static values
    and the wheel centre moves on a circle of the arm length (0.4 m) about the pivot axis."""
    res = sweep_travel(_parallel_dw(), TRAVEL)
    np.testing.assert_allclose(res["camber"], -0.01, atol=1e-13)
    np.testing.assert_allclose(res["toe"], 0.002, atol=1e-13)
    np.testing.assert_allclose(res.slopes["camber"], 0.0, atol=1e-12)
    exp_y = 0.85 - 0.4 * (1.0 - np.sqrt(1.0 - (TRAVEL / 0.4) ** 2))
    np.testing.assert_allclose(res["wc_y"], exp_y, atol=1e-13)
    np.testing.assert_allclose(res["wc_x"], 0.0, atol=1e-13)
    # vertical kingpin through both ball joints: no caster, no inclination
    np.testing.assert_allclose(res["caster"], 0.0, atol=1e-13)
    np.testing.assert_allclose(res["kingpin"], 0.0, atol=1e-13)


def _arm(kind: str, a: list[float], b: list[float], wc: list[float]) -> ArmHardpoints:
    return ArmHardpoints(
        pivot_a=a,
        pivot_b=b,
        wheel_center=wc,
        spring_body=[0.0, 0.5, 0.6],
        spring_arm=[0.0, 0.5, 0.3],
        damper_body=[0.05, 0.5, 0.6],
        damper_arm=[0.05, 0.5, 0.3],
        toe0=0.0,
        camber0=0.0,
        r_static=0.3,
        kind=kind,
    )


def test_swing_axle_camber_follows_arm_length() -> None:
    """Swing axle about x through the centre: s = L sin φ, camber γ = -φ = -asin(s / L)."""
    arm = 0.75
    hp = _arm("swing_axle", [0.1, 0.0, 0.3], [-0.1, 0.0, 0.3], [0.0, arm, 0.3])
    res = sweep_travel(hp, TRAVEL)
    np.testing.assert_allclose(res["camber"], -np.arcsin(TRAVEL / arm), atol=1e-13)
    np.testing.assert_allclose(res["toe"], 0.0, atol=1e-13)
    # sweep slopes come from a cubic spline through the values: O(h^3) error, h = 5 mm
    np.testing.assert_allclose(res.slopes["camber"], -1.0 / np.sqrt(arm**2 - TRAVEL**2), rtol=1e-6)
    # contact point on the circle about the pivot: roll centre (pole) at the pivot height when
    # the contact point is straight below... here the construction of 4.2.3 gives the pivot
    # height at the design position, where the pole is the pivot itself
    i0 = int(np.argmin(np.abs(TRAVEL)))
    assert res["roll_center_z"][i0] == pytest.approx(0.3, abs=1e-12)


def test_trailing_arm_keeps_toe_and_camber() -> None:
    """Trailing arm (axis along y): toe and camber constant; side-view pole = pivot."""
    piv = [0.4, 0.2, 0.35]
    hp = _arm("trailing_arm", piv, [0.4, 0.6, 0.35], [0.0, 0.75, 0.3])
    res = sweep_travel(hp, TRAVEL)
    np.testing.assert_allclose(res["toe"], 0.0, atol=1e-13)
    np.testing.assert_allclose(res["camber"], 0.0, atol=1e-13)
    # the wheel centre moves normal to the radius from the pivot: dx/dz = -(z_C - z_p)/(x_C - x_p)
    exp = -(res["wc_z"] - piv[2]) / (res["wc_x"] - piv[0])
    np.testing.assert_allclose(res["tan_pitch_C"], exp, rtol=1e-10, atol=1e-14)
    # and it stays on the circle about the pivot axis
    rad = np.hypot(res["wc_x"] - piv[0], res["wc_z"] - piv[2])
    np.testing.assert_allclose(rad, np.hypot(0.4, 0.05), rtol=1e-13)


def test_multilink_as_double_wishbone_agrees() -> None:
    """A five-link axle whose link pairs meet in the ball joints is a double wishbone: both
    formulations give the same characteristics, and the virtual kingpin (screw axis of the
    steering motion) equals the ball-joint axis when that axis is vertical (no heave coupling)."""
    dw = _parallel_dw(
        upper_outer=[0.0, 0.78, 0.45], upper_front=[0.12, 0.5, 0.46], upper_rear=[-0.12, 0.52, 0.44]
    )
    ml = MultiLinkHardpoints(
        upper_front_inner=dw.upper_front,
        upper_front_outer=dw.upper_outer,
        upper_rear_inner=dw.upper_rear,
        upper_rear_outer=dw.upper_outer,
        lower_front_inner=dw.lower_front,
        lower_front_outer=dw.lower_outer,
        lower_rear_inner=dw.lower_rear,
        lower_rear_outer=dw.lower_outer,
        toe_inner=dw.tie_inner,
        toe_outer=dw.tie_outer,
        wheel_center=dw.wheel_center,
        spring_body=dw.spring_body,
        spring_carrier=[0.0, 0.7, 0.2],
        damper_body=dw.damper_body,
        damper_carrier=[0.02, 0.7, 0.2],
        toe0=dw.toe0,
        camber0=dw.camber0,
        r_static=dw.r_static,
    )
    a, b = sweep_travel(dw, TRAVEL), sweep_travel(ml, TRAVEL)
    for ch in ("toe", "camber", "wc_x", "wc_y", "cp_y", "roll_center_z", "tan_pitch_P"):
        np.testing.assert_allclose(b[ch], a[ch], atol=1e-11, err_msg=ch)
    i0 = int(np.argmin(np.abs(TRAVEL)))
    for ch in ("caster", "kingpin", "lever_d", "n_K", "r_S"):
        assert b[ch][i0] == pytest.approx(a[ch][i0], abs=1e-11), ch


def test_kingpin_angles_from_hardpoints() -> None:
    """McPherson: kingpin through the lower ball joint and the top mount, Eq. (1.5)."""
    res = builtin_sweep("compact_front_mcpherson")
    hp = builtin("compact_front_mcpherson")
    e = np.asarray(hp.strut_top) - np.asarray(hp.lower_outer)
    i0 = int(np.argmin(np.abs(TRAVEL)))
    assert res["kingpin"][i0] == pytest.approx(np.arctan2(-e[1], e[2]), rel=1e-12)
    assert res["caster"][i0] == pytest.approx(np.arctan2(-e[0], e[2]), rel=1e-12)


def test_solid_axle_parallel_travel_is_symmetric() -> None:
    res = builtin_sweep("coach_rear_solid_axle")
    np.testing.assert_allclose(res["camber"], 0.0, atol=1e-13)
    np.testing.assert_allclose(res["toe"], 0.0, atol=1e-13)
    np.testing.assert_allclose(res["wc_y"], 0.915, atol=1e-13)
    # the lateral location (A-frame apex at 0.75 m) sets the roll centre near that height
    i0 = int(np.argmin(np.abs(TRAVEL)))
    assert 0.6 < res["roll_center_z"][i0] < 0.9


def test_rates_agree_with_finite_differences() -> None:
    """Implicit-function rates (JAX Jacobians of the loop closure) vs central differences.

    ``spring_ratio`` = -dL/ds, ``tan_pitch_C`` = dx_C/dz_C and the roll centre (from dP/ds) are
    computed from dq/ds = -F_q^{-1} F_s; they must match differences of the solved positions.
    Central differences with h = 10 µm: truncation ~h^2 f''' and round-off ~1e-16/h, so 1e-6
    relative is a safe bound.  The spline slopes of the sweep are checked the same way.
    """
    hp = builtin("midsize_front_double_wishbone")
    h = 1e-5
    s = 0.04
    res = sweep_travel(hp, s + h * (np.arange(TRAVEL.size) - 16))  # same grid length: no recompile

    def fd(ch: str) -> float:
        return (res[ch][17] - res[ch][15]) / (2 * h)

    assert res["spring_ratio"][16] == pytest.approx(-fd("spring_length"), rel=1e-6)
    assert res["damper_ratio"][16] == pytest.approx(-fd("damper_length"), rel=1e-6)
    assert res["tan_pitch_C"][16] == pytest.approx(fd("wc_x") / fd("wc_z"), rel=1e-6)
    rc = res["cp_z"][16] + res["cp_y"][16] * fd("cp_y") / fd("cp_z")
    assert res["roll_center_z"][16] == pytest.approx(rc, rel=1e-6)
    for ch in ("toe", "camber", "cp_y", "kingpin", "n_K"):
        assert res.slopes[ch][16] == pytest.approx(fd(ch), rel=1e-6, abs=1e-9), ch


def test_hardpoint_gradient_agrees_with_finite_differences() -> None:
    """jax.grad through the Newton solver (custom_root) w.r.t. a hardpoint coordinate."""
    hp = builtin("midsize_front_double_wishbone")
    mech = mechanism_for(hp)
    k_toe, k_camber = (channel_names(mech).index(n) for n in ("toe", "camber"))

    def f(z_upper: jax.Array) -> jax.Array:
        p = hp.replace(upper_outer=jnp.asarray(hp.upper_outer).at[2].set(z_upper))
        q = solve_pose(mech, p, 0.05, 0.0)
        c = corner_channels(mech, p, q, 0.05, 0.0)
        return c[k_toe] + 2.0 * c[k_camber]

    z0 = float(hp.upper_outer[2])
    g = float(jax.jit(jax.grad(f))(z0))
    h = 1e-6
    ff = jax.jit(f)
    fd = (float(ff(z0 + h)) - float(ff(z0 - h))) / (2 * h)
    assert g == pytest.approx(fd, rel=1e-6)


def test_rack_sweep_steers_and_closes() -> None:
    hp = builtin("midsize_front_double_wishbone")
    rack = np.linspace(-0.06, 0.06, TRAVEL.size)
    res = sweep_rack(hp, rack)
    assert np.abs(res.residual).max() < 1e-10
    assert np.all(np.diff(res["steer"]) < 0)  # monotonic: the rack turns the wheel one way
    assert 0.3 < abs(res["steer"][0]) < 0.8  # about 20-45 deg at full lock


def test_unreachable_travel_is_reported() -> None:
    """Beyond the reach of the lower arm (about 0.34 m) the error names constraint and travel."""
    hp = builtin("midsize_front_double_wishbone")
    with pytest.raises(
        KinematicsError,
        match=r"double_wishbone: loop closure failed at wheel travel s = 0\.\d+ m.*constraint '\w+'",
    ):
        sweep_travel(hp, np.linspace(0.0, 0.6, TRAVEL.size))
    # nothing to report below the reach
    sweep_travel(hp, np.linspace(0.0, 0.1, TRAVEL.size))


def test_inconsistent_hardpoints_are_reported() -> None:
    """Upper ball joint on the upper arm's pivot axis: the joints do not fix the carrier."""
    hp = _parallel_dw(upper_outer=[0.45, 0.38, 0.45])
    with pytest.raises(
        ParameterError, match=r"singular at the design position.*constraint 'upper_arm_\w+'"
    ):
        sweep_travel(hp, TRAVEL)


def test_bad_hardpoint_values() -> None:
    with pytest.raises(
        ParameterError, match=r"DoubleWishboneHardpoints.lower_rear .* 1 mm away from lower_front"
    ):
        _parallel_dw(lower_rear=[0.15, 0.38, 0.15])
    with pytest.raises(ParameterError, match=r"DoubleWishboneHardpoints.tie_inner .*shape \(3,\)"):
        _parallel_dw(tie_inner=[0.1, 0.2])
    with pytest.raises(ParameterError, match=r"ArmHardpoints.kind = 'leaf'"):
        _arm("leaf", [0.1, 0.0, 0.3], [-0.1, 0.0, 0.3], [0.0, 0.7, 0.3])
    with pytest.raises(ParameterError, match="rack"):
        sweep_rack(
            _arm("trailing_arm", [0.4, 0.2, 0.35], [0.4, 0.6, 0.35], [0.0, 0.75, 0.3]),
            [-0.01, 0.01],
        )


def test_leaf_spring_approximation_and_link_names() -> None:
    """Leaf-spring axle as equivalent links: the seat moves on the 3/4-length swing arc, and a
    solid axle's closure failure names the user's link."""
    res = builtin_sweep("truck_front_leaf_spring")
    hp = builtin("truck_front_leaf_spring")
    piv, seat = np.asarray(hp.link_body)[0], np.asarray(hp.link_axle)[0]
    radius = np.linalg.norm(piv - seat)
    # no wind-up: the axle translates (plus the small lateral shift dy from the 1-m lateral
    # link), so the wheel centre follows the seat on the sphere about the equivalent pivot
    dy = res["wc_y"] - float(hp.wheel_center[1])
    exp_x = piv[0] - np.sqrt(
        radius**2 - (piv[1] - seat[1] - dy) ** 2 - (piv[2] - (seat[2] + TRAVEL)) ** 2
    )
    np.testing.assert_allclose(res["wc_x"], exp_x, atol=1e-12)
    with pytest.raises(KinematicsError, match=r"constraint 'leaf_(left|right|wind_up)'"):
        sweep_travel(hp, np.linspace(0.0, 0.7, TRAVEL.size))


def test_twist_beam_modes() -> None:
    """Parallel travel: both arms turn about the bushing line (along y for symmetric bushings),
    i.e. a trailing arm -- toe and camber stay constant (exactly for zero static angles: with a
    static camber γ0 the pitch rotation φ of the arm tilts the spin axis by O(φ γ0)); opposite
    travel (roll) turns the arm about bushing - shear centre, which changes the camber."""
    hp = builtin("compact_rear_twist_beam")
    par = sweep_travel(hp.replace(mode="parallel", toe0=0.0, camber0=0.0), TRAVEL)
    np.testing.assert_allclose(par["toe"], 0.0, atol=1e-13)
    np.testing.assert_allclose(par["camber"], 0.0, atol=1e-13)
    cambered = sweep_travel(hp.replace(mode="parallel"), TRAVEL)
    phi = np.arcsin(TRAVEL / np.hypot(0.45, 0.03))  # arm pitch (bushing 0.45 m ahead, 30 mm up)
    assert np.max(np.abs(cambered["toe"] - float(hp.toe0))) < 1.5 * np.max(np.abs(phi)) * 0.017
    roll = builtin_sweep("compact_rear_twist_beam")
    assert np.ptp(roll["camber"]) > 0.05  # about 3 deg over ±80 mm of opposite travel


@pytest.mark.slow
def test_compiler_options_keep_the_channels(monkeypatch: pytest.MonkeyPatch) -> None:
    """The sweeps' XLA options (``solver.COMPILER_OPTIONS``) change rounding only: the same
    sweep compiled with XLA's defaults agrees channel by channel."""
    from vehdyn.kinematics import solver

    hp = builtin("sedan_rear_semi_trailing_arm")
    fast = sweep_travel(hp, TRAVEL)
    monkeypatch.setattr(solver, "COMPILER_OPTIONS", {})
    default = sweep_travel(hp, TRAVEL)
    for name in fast.channels:
        scale = max(float(np.max(np.abs(default[name]))), 1.0)
        # other instruction selection and no fused multiply-adds at -O0: a few ulps per
        # operation (measured <= 4e-15 absolute on the built-in axles, channels of order
        # 0.01-1 m or rad); 1e-12 leaves a margin of ~100x without hiding a wrong compilation
        np.testing.assert_allclose(fast[name], default[name], rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(fast.pose, default.pose, rtol=0, atol=1e-12)
