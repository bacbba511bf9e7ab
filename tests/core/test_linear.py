"""Linearisation against the oscillator's closed form."""

import numpy as np

from tests.core.models import OSCILLATOR, OscParams
from vehdyn.core.linear import linearize


def test_oscillator_matrices_and_modes() -> None:
    m, c, d = 2.0, 800.0, 8.0
    lin = linearize(OSCILLATOR, OscParams(m=m, c=c, d=d), {"z": 0.0, "v": 0.0}, {"F": 0.0})
    np.testing.assert_allclose(lin.A, [[0.0, 1.0], [-c / m, -d / m]])
    np.testing.assert_allclose(lin.B, [[0.0], [1.0 / m]])
    np.testing.assert_allclose(lin.C[0], [-c / m, -d / m])  # output a
    w0 = np.sqrt(c / m)
    zeta = d / (2 * np.sqrt(c * m))
    for _, f_hz, z in lin.modes():
        np.testing.assert_allclose(f_hz, w0 / (2 * np.pi), rtol=1e-12)
        np.testing.assert_allclose(z, zeta, rtol=1e-12)
    assert lin.states == ("z", "v")
