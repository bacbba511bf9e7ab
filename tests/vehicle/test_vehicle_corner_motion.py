"""Closed-form strut kinematics derivatives against forward-mode AD of the strut geometry."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.models import vehicle as veh
from vehdyn.models.vehicle.corner import _jvp_motion, _strut_motion

DATA = veh.load_vehicle("lfdm_sedan")


@pytest.mark.parametrize("k_y", [0.0, 0.12])
@pytest.mark.parametrize("axle", ["front", "rear"])
def test_strut_closed_form_equals_ad(axle, k_y):
    kin = getattr(DATA, axle).kin.replace(k_y=k_y, toe=0.004, camber=-0.01)
    if axle == "front":
        kin = kin.replace(steer_gain=7.5)
    s, sd = jnp.array([0.021, -0.013]), jnp.array([0.31, -0.17])
    u, ud = jnp.asarray(0.004), jnp.asarray(-0.05)
    a = _strut_motion(kin, s, u, sd, ud)
    b = _jvp_motion(kin, s, u, sd, ud)
    for name, va, vb in zip(a._fields, a, b, strict=True):
        if name == "geo":
            for fa, fb in zip(va, vb, strict=True):
                np.testing.assert_allclose(fa, fb, rtol=0, atol=1e-15)
            continue
        if va is None:  # closed form: identically zero
            va = np.zeros_like(vb)
        # exact formulas vs AD of the same expressions: round-off only
        np.testing.assert_allclose(va, vb, rtol=0, atol=1e-14, err_msg=name)
