"""Force elements in the frequency domain, notes section 5.4.1.

* first-harmonic approximation ``F ~ alpha sin(2 pi f t) + beta cos(2 pi f t)`` by least
  squares over an interval, Eqs. (5.37)-(5.40), and over exactly one period, Eq. (5.42) --
  :func:`first_harmonic`;
* sweep sine with linearly fading period ``T(t) = p - q t``, Eqs. (5.45)-(5.56) --
  :class:`SweepSine`, :func:`sweep_constants`;
* dynamic stiffness ``|F_1| / A`` and dissipation angle ``atan2(beta, alpha)`` of any
  :class:`~vehdyn.elements.base.ForceElement` from stepped-sine (:func:`stepped_sine`) or
  sweep-sine (:func:`sweep_response`) excitation of its deflection ``u = x_e(t)``.

Two misprints of the notes are corrected (and tested):

* (5.39) squares the residual before multiplying with sin/cos; the normal equations of (5.38)
  have the residual itself, and the common denominator of (5.40) is
  ``int sin^2 int cos^2 - (int sin cos)^2`` (printed ``- 2 int sin cos``).
* (5.55) prints ``q/p = f_0 {1 - [f_E/f_0]^(1/N)}``, which is negative for ``f_E > f_0``;
  ``T_0 = 1/f_0`` in (5.54) gives ``q/p = f_0 (1 - e^(-q)) = f_0 {1 - [f_0/f_E]^(1/N)}``.
"""

from __future__ import annotations

import dataclasses
import functools
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError
from vehdyn.elements.base import ForceElement

__all__ = [
    "FrequencyResponse",
    "SweepSine",
    "first_harmonic",
    "stepped_sine",
    "sweep_constants",
    "sweep_response",
]


def _trapz(y: Any, t: Any) -> Any:
    return jnp.sum(0.5 * (y[..., 1:] + y[..., :-1]) * jnp.diff(t), axis=-1)


def first_harmonic(t: Any, F: Any, f: Any) -> tuple[Any, Any]:
    """Least-squares first harmonic ``(alpha, beta)`` of ``F(t)`` at frequency ``f`` [Hz].

    General interval: the normal equations of (5.38) (corrected (5.39)/(5.40), see module
    docstring), integrals by the trapezoidal rule over the samples ``t`` (last axis of ``F``).
    Over exactly one period they reduce to the Fourier coefficients (5.42).
    """
    t = jnp.asarray(t, dtype=jnp.float64)
    F = jnp.asarray(F, dtype=jnp.float64)
    w = 2.0 * jnp.pi * f
    s, c = jnp.sin(w * t), jnp.cos(w * t)
    ss, cc, sc = _trapz(s * s, t), _trapz(c * c, t), _trapz(s * c, t)
    Fs, Fc = _trapz(F * s, t), _trapz(F * c, t)
    den = ss * cc - sc * sc
    return (Fs * cc - Fc * sc) / den, (Fc * ss - Fs * sc) / den


def sweep_constants(f_0: float, f_E: float, N: int) -> dict[str, float]:
    """Constants of the sweep sine, Eqs. (5.55), (5.56) (``q/p`` corrected, module docstring).

    Returns ``q`` [-], ``q_over_p`` [1/s], ``p`` [s] (``T_0 = 1/f_0`` up to the discrete
    fading) and ``duration`` ``t_(N+1)`` [s].
    """
    if not (np.isfinite(f_0) and f_0 > 0):
        raise ParameterError(f"sweep_constants.f_0 = {f_0!r} [Hz]: expected > 0")
    if not (np.isfinite(f_E) and f_E > f_0):
        raise ParameterError(f"sweep_constants.f_E = {f_E!r} [Hz]: expected > f_0 = {f_0}")
    if not (isinstance(N, int | np.integer) and N >= 1):
        raise ParameterError(f"sweep_constants.N = {N!r}: expected an integer >= 1")
    q = np.log(f_E / f_0) / N
    q_over_p = f_0 * (1.0 - (f_0 / f_E) ** (1.0 / N))
    duration = (1.0 - np.exp(-(N + 1) * q)) / q_over_p
    return {
        "q": float(q),
        "q_over_p": float(q_over_p),
        "p": float(q / q_over_p),
        "duration": float(duration),
    }


@dataclasses.dataclass(frozen=True)
class SweepSine:
    """``x_e(t) = A sin(2 pi h(t))`` with ``h = ln(p / (p - q t)) / q``, Eq. (5.50)."""

    A: float
    p: float
    q: float

    @classmethod
    def from_range(cls, A: float, f_0: float, f_E: float, N: int) -> SweepSine:
        c = sweep_constants(f_0, f_E, N)
        return cls(A=A, p=c["p"], q=c["q"])

    def phase(self, t: Any) -> Any:
        """``h(t)`` [periods], Eqs. (5.48), (5.49)."""
        return jnp.log(self.p / (self.p - self.q * jnp.asarray(t))) / self.q

    def time_of_phase(self, h: Any) -> Any:
        """Inverse of :meth:`phase`: ``t = p/q (1 - e^(-q h))`` (zeros (5.52) at whole ``h``)."""
        return self.p / self.q * (1.0 - jnp.exp(-self.q * jnp.asarray(h)))

    def period(self, n: Any) -> Any:
        """``T_n`` of Eq. (5.53) [s]."""
        return self.p / self.q * jnp.exp(-n * self.q) * (1.0 - jnp.exp(-self.q))

    def __call__(self, t: Any) -> Any:
        return self.A * jnp.sin(2.0 * jnp.pi * self.phase(t))

    def rate(self, t: Any) -> Any:
        """``dx_e/dt``, Eq. (5.46) with ``h' = 1 / (p - q t)`` (5.47)."""
        t = jnp.asarray(t)
        return self.A * 2.0 * jnp.pi / (self.p - self.q * t) * jnp.cos(2.0 * jnp.pi * self.phase(t))


@dataclasses.dataclass(frozen=True)
class FrequencyResponse:
    """Dynamic stiffness ``c_dyn`` [N/m] and dissipation angle ``psi`` [rad] on a grid
    ``(amplitude, frequency)``; ``alpha``, ``beta`` [N] are the first-harmonic coefficients."""

    f: np.ndarray
    A: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray

    @property
    def c_dyn(self) -> np.ndarray:
        return np.hypot(self.alpha, self.beta) / self.A[:, None]

    @property
    def psi(self) -> np.ndarray:
        return np.arctan2(self.beta, self.alpha)

    @property
    def psi_deg(self) -> np.ndarray:
        return np.rad2deg(self.psi)


def _check_grid(f: Any, A: Any) -> tuple[np.ndarray, np.ndarray]:
    f = np.atleast_1d(np.asarray(f, dtype=float))
    A = np.atleast_1d(np.asarray(A, dtype=float))
    if not np.all(np.isfinite(f) & (f > 0)):
        raise ParameterError(
            f"frequencies f = {f[~(np.isfinite(f) & (f > 0))][0]:g} [Hz]: expected > 0"
        )
    if not np.all(np.isfinite(A) & (A > 0)):
        raise ParameterError(
            f"amplitudes A = {A[~(np.isfinite(A) & (A > 0))][0]:g} [m]: expected > 0"
        )
    return f, A


def _steps_per_period(f_min: float, max_dt: float, min_per_period: int) -> int:
    if not (np.isfinite(max_dt) and max_dt > 0):
        raise ParameterError(f"max_dt = {max_dt!r} [s]: expected a finite number > 0")
    return max(int(min_per_period), int(np.ceil(1.0 / (f_min * max_dt))))


def _rk4_element(element: ForceElement, u_fn: Any, v_fn: Any, t_grid: Any) -> Any:
    """Force of ``element`` on ``t_grid`` under the imposed deflection ``u_fn(t)``."""
    s0 = element.initial_state()

    def rate(t: Any, s: Any) -> Any:
        return element.state_rate(u_fn(t), v_fn(t), s)

    def step(s: Any, k: Any) -> tuple[Any, Any]:
        t, h = t_grid[k], t_grid[k + 1] - t_grid[k]
        k1 = rate(t, s)
        k2 = rate(t + 0.5 * h, s + 0.5 * h * k1)
        k3 = rate(t + 0.5 * h, s + 0.5 * h * k2)
        k4 = rate(t + h, s + h * k3)
        s_new = s + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return s_new, element.force(u_fn(t + h), v_fn(t + h), s_new)

    F0 = element.force(u_fn(t_grid[0]), v_fn(t_grid[0]), s0)
    _, F = jax.lax.scan(step, s0, jnp.arange(t_grid.shape[0] - 1))
    return jnp.concatenate([jnp.reshape(F0, (1,)), F])


@functools.partial(jax.jit, static_argnames=("n_periods", "n_per_period"))
def _stepped(element: Any, f: Any, A: Any, n_periods: int, n_per_period: int) -> Any:
    def one(fi: Any, Ai: Any) -> Any:
        w = 2.0 * jnp.pi * fi
        t = jnp.arange(n_periods * n_per_period + 1) / (fi * n_per_period)
        F = _rk4_element(
            element, lambda tt: Ai * jnp.sin(w * tt), lambda tt: Ai * w * jnp.cos(w * tt), t
        )
        last = slice(-(n_per_period + 1), None)
        return jnp.stack(first_harmonic(t[last], F[last], fi))

    return jax.vmap(lambda Ai: jax.vmap(lambda fi: one(fi, Ai))(f))(A)


def stepped_sine(
    element: ForceElement,
    f: Any,
    A: Any,
    *,
    n_periods: int = 30,
    max_dt: float = 1e-3,
    min_per_period: int = 64,
) -> FrequencyResponse:
    """Stepped-sine test (5.36): ``u = A_j sin(2 pi f_i t)`` for every amplitude and frequency.

    The element starts at rest (:meth:`~vehdyn.elements.base.ForceElement.initial_state`) and is
    run ``n_periods`` periods with RK4; the first harmonic of the force over the last period
    gives ``alpha, beta`` (5.42).  Every frequency uses the same number of steps per period (one
    compiled, vectorised run), ``max(min_per_period, 1 / (f_min max_dt))``, so that the step
    never exceeds ``max_dt`` [s]: it must resolve the element's fastest internal time constant
    (Maxwell element ``d / c_M``; hydro-mount ``1 / sqrt(c_F / m_F)``), not only the excitation.  ``n_periods`` must cover the
    decay of the element's transients at the highest frequency (hydro-mount of the notes: the
    fluid mode decays with ``d_F / (2 m_F) = 15 1/s``; 30 periods at 50 Hz are 9 time constants).
    """
    f, A = _check_grid(f, A)
    n_per_period = _steps_per_period(float(f.min()), max_dt, min_per_period)
    ab = np.asarray(_stepped(element, jnp.asarray(f), jnp.asarray(A), n_periods, n_per_period))
    return FrequencyResponse(f=f, A=A, alpha=ab[..., 0], beta=ab[..., 1])


@functools.partial(jax.jit, static_argnames=("n_cycles", "n_per_period"))
def _sweep(element: Any, A: Any, p: Any, q: Any, n_cycles: int, n_per_period: int) -> Any:
    def one(Ai: Any) -> Any:
        sw = SweepSine(A=1.0, p=p, q=q)
        h = jnp.arange(n_cycles * n_per_period + 1) / n_per_period
        t = sw.time_of_phase(h)
        F = _rk4_element(element, lambda tt: Ai * sw(tt), lambda tt: Ai * sw.rate(tt), t)
        Fp = F[:-1].reshape(n_cycles, n_per_period)
        ph = 2.0 * jnp.pi * h[:-1].reshape(n_cycles, n_per_period)
        # Fourier coefficients in the phase variable over each period n <= h < n + 1 (5.42)
        alpha = 2.0 * jnp.mean(Fp * jnp.sin(ph), axis=1)
        beta = 2.0 * jnp.mean(Fp * jnp.cos(ph), axis=1)
        return jnp.stack([alpha, beta], axis=-1)

    return jax.vmap(one)(A)


def sweep_response(
    element: ForceElement,
    A: Any,
    *,
    f_0: float,
    f_E: float,
    N: int,
    max_dt: float = 1e-3,
    min_per_period: int = 64,
) -> FrequencyResponse:
    """Sweep-sine test (5.50) from ``f_0`` to ``f_E`` [Hz] in ``N`` intervals.

    The ``N + 1`` periods ``T_n`` (5.53) are evaluated one by one: over period ``n`` the force is
    approximated by ``alpha sin(2 pi h) + beta cos(2 pi h)`` in the phase ``h`` (Fourier
    coefficients (5.42) in ``h``), attributed to the frequency ``1 / T_n``.  Integration is RK4
    with steps uniform in phase, as many per period as the first (longest) period needs to keep
    the step below ``max_dt`` [s].  Transients of the start
    and the drifting frequency are part of the result, as on a test rig: the sweep agrees with
    :func:`stepped_sine` where the period changes slowly compared with the element's decay.
    """
    _, A = _check_grid([f_0], A)
    c = sweep_constants(f_0, f_E, N)
    n_per_period = _steps_per_period(f_0, max_dt, min_per_period)
    ab = np.asarray(_sweep(element, jnp.asarray(A), c["p"], c["q"], N + 1, n_per_period))
    sw = SweepSine(A=1.0, p=c["p"], q=c["q"])
    f = 1.0 / np.asarray(sw.period(np.arange(N + 1)))
    return FrequencyResponse(f=f, A=A, alpha=ab[..., 0], beta=ab[..., 1])
