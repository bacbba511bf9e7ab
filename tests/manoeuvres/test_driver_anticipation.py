"""The lateral driver's curvature anticipation (Donges' two-level driver,
:mod:`vehdyn.control.driver`): closed forms of the law on a straight lead-in into a circle."""

from __future__ import annotations

import math
from typing import Any

import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.control import driver as drv
from vehdyn.road.paths import circle

R, LEAD = 40.0, 30.0
L, EG, I_S, V = 2.7, 0.002, 16.0, 15.0


def _params(w: float, t_ff: float, **kw) -> drv.LateralDriverParams:
    base: dict[str, Any] = {
        "path": circle(R, turns=0.5, lead_in=LEAD, ds=0.25),
        "preview_times": np.array([0.2, 0.4, 0.6, 0.8]),
        "preview_weights": np.ones(4),
        "l_0": 2.0,
        "wheelbase": L,
        "understeer_gradient": EG,
        "steering_ratio": I_S,
        "k_i": 0.0,
        "ff_weight": w,
        "ff_time": t_ff,
        "ff_time_v": 0.0,
        "e_dead": 0.0,
        "tau_delay": 0.08,
        "tau_nm": 0.08,
        "delta_sw_max": math.radians(540.0),
        "rate_max": math.radians(1000.0),
        "k_s": 5.0,
    }
    base.update(kw)
    return drv.LateralDriverParams(**base)


def _target(p: drv.LateralDriverParams, x: float, y: float, psi: float) -> float:
    u = drv.LATERAL_INPUTS.unpack(
        drv.LATERAL_INPUTS.pack({"x": x, "y": y, "psi": psi, "v_x": V, "beta": 0.0})
    )
    s0 = x + LEAD  # on the lead-in the arc length is x + LEAD
    return float(drv._lateral_law(u, jnp.asarray(s0), jnp.asarray(0.0), p)["target"])


def test_on_the_path_anticipation_is_the_curvature_ahead() -> None:
    # on the lead-in, exactly on the path, heading along it: the feedback part vanishes and
    # with ff_weight = 1 the command is the path curvature T_ff ahead through Eq. (4.122),
    # delta_sw = i_s (L + EG v^2) kappa -- zero before the arc, 1/R once s + v T_ff is on it
    p = _params(1.0, 0.3)
    gain = I_S * (L + EG * V**2)
    assert _target(p, -10.0, 0.0, 0.0) == pytest.approx(0.0, abs=1e-12)  # 10 m > v T_ff = 4.5 m
    assert _target(p, -3.0, 0.0, 0.0) == pytest.approx(gain / R, rel=1e-9)
    # without anticipation the pursuit already turns 3 m before the arc: the preview points
    # beyond it (l = 5 ... 14 m) lie on the circle, a positive mean curvature below 1/R
    pure = _target(_params(0.0, 0.3), -3.0, 0.0, 0.0)
    assert 0.0 < pure < gain / R


def test_the_feedback_part_does_not_depend_on_the_anticipation() -> None:
    # off the path (0.3 m to the right, 0.02 rad heading error) the two laws differ by the
    # anticipated curvature minus the pursuit's own on-path average, w (kappa_ff - kappa_P):
    # their difference is the same at any offset (the deviation feedback is common to both)
    gain = I_S * (L + EG * V**2)
    for x in (-12.0, -3.0):
        d0 = _target(_params(1.0, 0.3), x, 0.0, 0.0) - _target(_params(0.0, 0.3), x, 0.0, 0.0)
        d1 = _target(_params(1.0, 0.3), x, -0.3, 0.02) - _target(_params(0.0, 0.3), x, -0.3, 0.02)
        assert d1 == pytest.approx(d0, abs=1e-3 * gain / R)  # projection to 1e-3 of the arc's
    # half-weight: half the difference (the law is affine in ff_weight)
    x = -3.0
    full = _target(_params(1.0, 0.3), x, -0.3, 0.02)
    none = _target(_params(0.0, 0.3), x, -0.3, 0.02)
    assert _target(_params(0.5, 0.3), x, -0.3, 0.02) == pytest.approx(0.5 * (full + none), rel=1e-9)


def test_bad_anticipation_weight() -> None:
    from vehdyn.core.errors import ParameterError

    with pytest.raises(ParameterError, match="ff_weight"):
        _params(1.5, 0.3)
    with pytest.raises(ParameterError, match="ff_time"):
        _params(1.0, -0.1)
