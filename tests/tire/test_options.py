"""TMeasy options of other implementations (Chrono, LFDM) next to vehdyn's own, as static fields.

``transition`` (two parabolas between sM and sS), ``combined_slip`` (plain: no normalisation)
and ``low_speed`` (Coulomb blend), each against its closed form; vehdyn's defaults unchanged.
"""

from __future__ import annotations

import jax
import numpy as np
import pytest

from vehdyn import tire
from vehdyn.core.errors import ConfigError, ParameterError
from vehdyn.io.config import load_params, load_preset
from vehdyn.models.vehicle import load_vehicle
from vehdyn.road import FlatRoad

CAR = load_preset(tire.TMeasyParams, "tire", "passenger_car_205_55R16")
LFDM = load_vehicle("lfdm_sedan").front.tire  # the peer's TMeasy table (lfdm_sedan.md)


def _curve(p, d):
    c = tire.characteristics_at(p.Fz_N, p)
    return tuple(float(getattr(c, n)) for n in (f"dF0{d}", f"sM{d}", f"FM{d}", f"sS{d}", f"FS{d}"))


def _parabolas_reference(s, dF0, sM, FM, sS, FS):
    """The two parabolas written out (Chrono's tmxy_combined, sM < s <= sS)."""
    A = (FM / sM) ** 2 / (dF0 * sM)
    s_star = sM + (FM - FS) / (A * (sS - sM))
    assert s_star <= sS  # the data of these tests use the two-parabola branch
    B = A * (s_star - sM) / (sS - s_star)
    return np.where(s <= s_star, FM - A * (s - sM) ** 2, FS + B * (sS - s) ** 2)


@pytest.mark.parametrize(("p", "d"), [(CAR, "x"), (CAR, "y"), (LFDM, "x"), (LFDM, "y")])
def test_two_parabolas_closed_form_and_continuity(p, d):
    dF0, sM, FM, sS, FS = _curve(p, d)
    f = jax.jit(lambda s: tire.characteristic(s, dF0, sM, FM, sS, FS, transition="two_parabolas"))
    s = np.linspace(sM, sS, 401)[1:]
    # closed form to rounding (1e-12 of FM: the same arithmetic in another order)
    np.testing.assert_allclose(f(s), _parabolas_reference(s, dF0, sM, FM, sS, FS), atol=1e-12 * FM)
    # adhesion branch and sliding unchanged; odd
    s_adh = np.linspace(0.0, sM, 50)
    np.testing.assert_allclose(  # jit vs eager: rounding only
        f(s_adh), tire.characteristic(s_adh, dF0, sM, FM, sS, FS), rtol=1e-14, atol=1e-9
    )
    np.testing.assert_allclose(f(np.array([1.5 * sS, 3.0])), FS, rtol=1e-15)
    np.testing.assert_allclose(f(-s), -f(s), rtol=1e-15)
    # C2 at sM: the parabola's curvature is the adhesion branch's, -2 FM^2 / (dF0 sM^3)
    d2 = jax.grad(jax.grad(lambda x: f(x)))
    k = -2.0 * FM**2 / (dF0 * sM**3)
    for x in (sM * (1 - 1e-7), sM * (1 + 1e-7)):
        assert float(d2(x)) == pytest.approx(k, rel=1e-5)  # 1e-7 off the node: O(1e-6) change
    # slope continuous at the joint s* (value and slope of both parabolas agree there), slope 0
    # at sS; 1e-9 relative off the joint the slope changes by A 2e-9 s*: negligible
    d1 = jax.grad(lambda x: f(x))
    A = (FM / sM) ** 2 / (dF0 * sM)
    s_star = sM + (FM - FS) / (A * (sS - sM))
    left, right = float(d1(s_star * (1 - 1e-9))), float(d1(s_star * (1 + 1e-9)))
    assert left == pytest.approx(right, rel=1e-6)
    assert left == pytest.approx(-2 * A * (s_star - sM), rel=1e-6)
    assert abs(float(d1(sS * (1 - 1e-12)))) < 1e-6 * FM / (sS - sM)


def test_two_parabolas_against_the_cubic_lfdm():
    """How far the two curves lie apart between sM and sS with LFDM's table at the nominal load:
    measured 8.0 % (x) and 4.9 % (y) of FM (the issue quotes "up to 12 %"; at 0.25 ... 2 F_N
    the largest is 8.0 %).  The tolerance only absorbs the 4001-point sampling."""
    for d, expected in (("x", 0.0800), ("y", 0.0485)):
        dF0, sM, FM, sS, FS = _curve(LFDM, d)
        s = np.linspace(sM, sS, 4001)
        two = tire.characteristic(s, dF0, sM, FM, sS, FS, transition="two_parabolas")
        cub = tire.characteristic(s, dF0, sM, FM, sS, FS)
        dev = float(np.max(np.abs(np.asarray(two) - np.asarray(cub)))) / FM
        assert dev == pytest.approx(expected, abs=0.0005), (d, dev)


def test_steep_fall_uses_the_cubic():
    """Where the joint would lie beyond sS (a steep fall), Chrono falls back to the cubic."""
    dF0, sM, FM, sS, FS = 1e5, 0.1, 4000.0, 0.12, 1000.0  # A (sS - sM)^2 << FM - FS
    s = np.linspace(sM, sS, 21)
    np.testing.assert_array_equal(
        tire.characteristic(s, dF0, sM, FM, sS, FS, transition="two_parabolas"),
        tire.characteristic(s, dF0, sM, FM, sS, FS),
    )


def test_plain_combined_slip_closed_form():
    """``combined_slip='plain'``: s = |(s_x, s_y)|, cos/sin of the slip direction itself, curve
    values mixed as sqrt((X_x cos)^2 + (X_y sin)^2), F_x,y = F(s) s_x,y / s (LFDM)."""
    p = LFDM.replace(combined_slip="plain")
    Fz = float(p.Fz_N)
    rng = np.random.default_rng(3)
    sx, sy = rng.uniform(-0.8, 0.8, 200), rng.uniform(-0.8, 0.8, 200)
    got = tire.combined_forces(sx, sy, Fz, p)
    c = tire.characteristics_at(Fz, p)
    s = np.hypot(sx, sy)
    ca, sa = sx / s, sy / s

    def mix(x, y):
        return np.hypot(float(x) * ca, float(y) * sa)

    f = tire.characteristic(
        s, mix(c.dF0x, c.dF0y), mix(c.sMx, c.sMy), mix(c.FMx, c.FMy), mix(c.sSx, c.sSy),
        mix(c.FSx, c.FSy),
    )  # fmt: skip
    np.testing.assert_allclose(got.F_x, f * sx / s, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(got.F_y, f * sy / s, rtol=1e-12, atol=1e-9)
    # pure slip: identical to the normalised combination (the normalisation cancels there)
    ref = tire.combined_forces(sx, 0 * sx, Fz, LFDM)
    np.testing.assert_allclose(tire.combined_forces(sx, 0 * sx, Fz, p).F_x, ref.F_x, rtol=1e-12)
    # combined: it differs (the point of the option)
    assert float(np.max(np.abs(got.F_x - tire.combined_forces(sx, sy, Fz, LFDM).F_x))) > 50.0


def test_coulomb_blend_closed_form():
    p = LFDM.replace(low_speed="coulomb_blend")
    Fz, mu = 3000.0, 0.8
    Fx, Fy = 1234.0, -567.0  # a TMeasy force to blend with
    for v_x, v_sx, v_sy in [(0.3, 0.2, -0.1), (2.0, 0.05, 0.3), (4.0, 1.0, 1.0), (-1.5, -0.4, 0.0)]:
        gx, gy = (float(v) for v in tire.low_speed_blend(Fx, Fy, v_x, v_sx, v_sy, Fz, p, mu))
        c = np.array([np.tanh(-2 * v_sx / 1.0), np.tanh(-2 * v_sy / 1.0)]) * mu * Fz
        if np.hypot(*c) > mu * Fz:
            c *= mu * Fz / np.hypot(*c)
        xi = np.clip((abs(v_x) - 1.0) / (3.0 - 1.0), 0, 1)
        w = xi - np.sin(2 * np.pi * xi) / (2 * np.pi)
        np.testing.assert_allclose([gx, gy], (1 - w) * c + w * np.array([Fx, Fy]), rtol=1e-14)
    # below v_blend_begin: the Coulomb force alone, on the circle mu F_z at large slip speed
    gx, gy = tire.low_speed_blend(Fx, Fy, 0.5, 50.0, 50.0, Fz, p, mu)
    assert float(np.hypot(gx, gy)) == pytest.approx(mu * Fz, rel=1e-12)
    # default: unchanged
    assert tire.low_speed_blend(Fx, Fy, 0.1, 1.0, 1.0, Fz, LFDM, mu) == (Fx, Fy)


def test_coulomb_blend_in_wheel_forces_at_standstill_speeds():
    """Through ``wheel_forces`` (steady-state tire): at 0.5 m/s with a locked wheel the force is
    the Coulomb force -mu F_z tanh(2 v_s / v_coulomb) (w = 0 below 1 m/s), not the slip curve."""
    p = LFDM.replace(low_speed="coulomb_blend")
    road = FlatRoad(mu=1.0)
    dz = 0.01
    args = ([0.0, 0.0, float(p.r0) - dz], [0.5, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], 0.0)  # fmt: skip
    w = tire.wheel_forces(road, *args, p)
    Fz = float(w.F_z)
    np.testing.assert_allclose(float(w.force[0]), -Fz * np.tanh(2 * 0.5 / 1.0), rtol=1e-12)
    w0 = tire.wheel_forces(road, *args, LFDM)  # vehdyn's default: the slip curve (sliding)
    assert abs(float(w0.force[0]) + Fz * np.tanh(2 * 0.5)) > 100.0


def test_options_are_static_and_validated(tmp_path):
    # a static option: part of the pytree structure (a new compilation, no run-time switch)
    p2 = CAR.replace(transition="two_parabolas")
    assert jax.tree_util.tree_structure(CAR) != jax.tree_util.tree_structure(p2)
    assert len(jax.tree_util.tree_leaves(CAR)) == len(jax.tree_util.tree_leaves(p2))
    with pytest.raises(ParameterError, match=r"^TMeasyParams\.combined_slip = 'none': expected"):
        CAR.replace(combined_slip="none")
    with pytest.raises(ParameterError, match=r"v_blend_end = 0.5 \[m/s\]: expected > v_blend"):
        CAR.replace(v_blend_end=0.5)
    # the dynamic tire refuses the steady-state tire's low-speed option (not silently ignored)
    with pytest.raises(ParameterError, match="low_speed = 'coulomb_blend': an option of the"):
        tire.dynamic_forces(
            0.0, 0.0, 0.1, 0.0, 30.0, 0.3, 3000.0, CAR.replace(low_speed="coulomb_blend")
        )
    # files: options by name, a wrong one named in one line
    import yaml

    from vehdyn.io.config import preset_path

    raw = yaml.safe_load(preset_path("tire", "passenger_car_205_55R16").read_text())
    raw["params"]["transition"] = "two_parabolas"
    f = tmp_path / "t.yaml"
    f.write_text(yaml.safe_dump(raw))
    assert load_params(tire.TMeasyParams, f).transition == "two_parabolas"
    raw["params"]["transition"] = "quintic"
    f.write_text(yaml.safe_dump(raw))
    with pytest.raises(ConfigError, match=r"transition = 'quintic': expected one of") as info:
        load_params(tire.TMeasyParams, f)
    assert "\n" not in str(info.value)


def test_defaults_are_vehdyns():
    """Every built-in tire keeps vehdyn's choices (the options are opt-in)."""
    for p in (CAR, LFDM, load_preset(tire.TMeasyParams, "tire", "truck_315_80R22_5")):
        assert (p.transition, p.combined_slip, p.low_speed) == (
            "cubic",
            "normalised",
            "regularised",
        )
