"""Reference paths for drivers: straight, circle, clothoid, polylines and ISO 3888 cone courses.

A :class:`Path` is sampled at a uniform arc-length step ``ds``: nodes ``(x_k, y_k)``, heading
``psi_k`` and curvature ``kappa_k`` at ``s_k = k ds``.  Uniform sampling makes evaluation a plain
index ``k = floor(s / ds)`` and a linear interpolation -- no table search (``searchsorted`` is a
custom call that splits an XLA:CPU step loop into separately dispatched kernels, see
docs/architecture.md) -- so :meth:`Path.at` and :meth:`Path.project` run inside ``lax.scan``.
Beyond the ends the path continues straight along its end headings (so a driver can preview past
the finish line).

Projection of a point on the path (:meth:`Path.project`) runs a fixed number of Newton steps
``s <- s + (p - r(s)) . t(s)`` from a guess (the driver carries its own arc-length state as the
guess, so the projection stays local and cheap).

Curvature-defined paths (:func:`from_curvature`, used by :func:`straight`, :func:`circle`,
:func:`clothoid`) integrate the heading ``psi' = kappa`` and ``x' = cos psi``, ``y' = sin psi``
(the notes' Eqs. (4.17), (4.25)-(4.28) with the arc length as the parameter) exactly for a
piecewise-constant curvature per step.  The clothoid of section 4.1.4 is the curvature ramp
``kappa = kappa_C s / L`` (Eq. (4.26) with ``s = v t``).

ISO 3888 cone courses (:func:`iso3888_1`, :func:`iso3888_2`) give the lanes (boundaries for
cone-hit checks) and a test driver's line for a body of given size (the driver sees the path, not
the cones): the centre-of-gravity line of the smallest peak curvature, with a bounded rate of
change of the curvature (``sharpness``), that keeps all body corners (the body yawing with the
line) a ``margin`` inside the lanes -- a linear programme, since the corners move linearly with the
line's offset and slope at small yaw angles.  Dimensions (vehicle width ``W``) from ISO
3888-1:2018 and ISO 3888-2:2011 (summary in the project's reference facts):

* ISO 3888-1 (double lane change): lane 1 15 m long, ``1.1 W + 0.25`` wide; gap 30 m; lane 3
  25 m long, ``1.2 W + 0.25`` wide, offset 3.5 m (between the lanes' right-hand boundaries, a
  documented reading); gap 25 m; lane 5 ``exit_length`` (15 m, often 30 m) long,
  ``1.3 W + 0.25`` wide, sharing lane 1's right-hand boundary.
* ISO 3888-2 (obstacle avoidance): lane 1 12 m, ``1.1 W + 0.25`` wide; gap 13.5 m; lane 3 11 m,
  ``W + 1`` wide, its right-hand boundary 1 m left of lane 1's left-hand boundary; gap 12.5 m;
  lane 5 12 m, 3 m wide, sharing lane 1's right-hand boundary (61 m in all).
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Sequence
from typing import Any, NamedTuple

import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError
from vehdyn.core.params import ParamsBase, param, parameters

_log = logging.getLogger(__name__)

__all__ = [
    "LINE_MARGIN",
    "LINE_SHARPNESS",
    "ConeCourse",
    "Lane",
    "Path",
    "PathPoint",
    "circle",
    "clothoid",
    "from_curvature",
    "iso3888_1",
    "iso3888_2",
    "polyline",
    "straight",
]


class PathPoint(NamedTuple):
    """Path quantities at an arc length: position [m], heading [rad], curvature [1/m]."""

    x: Any
    y: Any
    psi: Any
    kappa: Any


class Projection(NamedTuple):
    """Nearest path point of a query point: arc length ``s`` [m], lateral offset ``e`` [m]
    (+ = query point left of the path), heading ``psi`` and curvature ``kappa`` there."""

    s: Any
    e: Any
    psi: Any
    kappa: Any


@parameters
class Path(ParamsBase):
    """Uniformly arc-length-sampled plane path (see module docstring).

    A parameter pytree (it can be a field of a driver's parameters, batched and differentiated):
    ``ds`` [m] scalar, ``x``, ``y`` [m], ``psi`` [rad] (continuous along the path, not wrapped)
    and ``kappa`` [1/m], each of shape ``(n,)``.  Build it with the functions of this module.
    """

    ds: float = param("m", "arc-length step of the nodes", gt=0)
    x: Any = param("m", "node x (earth frame)")
    y: Any = param("m", "node y (earth frame)")
    psi: Any = param(
        "rad", "path heading at the nodes (continuous: many turns)", plausible=(-1e5, 1e5)
    )
    kappa: Any = param("1/m", "path curvature at the nodes")

    def _validate(self) -> None:
        shapes = {np.shape(a) for a in (self.x, self.y, self.psi, self.kappa)}
        if len(shapes) != 1 or len(next(iter(shapes))) != 1 or np.shape(self.x)[0] < 2:
            self._fail(
                "x",
                f"x, y, psi, kappa of one shape (n,), n >= 2; got {sorted(shapes)}",
                np.shape(self.x)[0] if np.ndim(self.x) else 0,
            )

    @property
    def length(self) -> float:
        """Arc length [m]."""
        return float((np.shape(self.x)[-1] - 1) * np.asarray(self.ds))

    def at(self, s: Any) -> PathPoint:
        """Position, heading and curvature at arc length ``s`` [m] (JAX, any shape)."""
        n = np.shape(self.x)[-1]
        ds = jnp.asarray(self.ds)
        xs, ys, psis, kappas = (jnp.asarray(a) for a in (self.x, self.y, self.psi, self.kappa))
        k = jnp.clip(jnp.floor(s / ds), 0, n - 2).astype(jnp.int32)
        sigma = s - k * ds
        w = jnp.clip(sigma / ds, 0.0, 1.0)
        x = xs[k] + w * (xs[k + 1] - xs[k])
        y = ys[k] + w * (ys[k + 1] - ys[k])
        psi = psis[k] + w * (psis[k + 1] - psis[k])
        kappa = kappas[k] + w * (kappas[k + 1] - kappas[k])
        # straight continuation beyond the ends
        before = jnp.minimum(s, 0.0)
        after = jnp.maximum(s - (n - 1) * ds, 0.0)
        ext = before + after
        x = x + ext * jnp.cos(psi)
        y = y + ext * jnp.sin(psi)
        kappa = jnp.where(ext != 0.0, 0.0, kappa)
        return PathPoint(x, y, psi, kappa)

    def project(self, px: Any, py: Any, s_guess: Any, *, iterations: int = 3) -> Projection:
        """Nearest point to ``(px, py)`` near ``s_guess`` (fixed Newton steps, JAX)."""

        s = jnp.asarray(s_guess, dtype=jnp.float64)
        for _ in range(iterations):  # unrolled: a nested loop would split the step kernel
            q = self.at(s)
            dx, dy = px - q.x, py - q.y
            c, sn = jnp.cos(q.psi), jnp.sin(q.psi)
            along = dx * c + dy * sn
            e = -dx * sn + dy * c
            denom = jnp.maximum(1.0 - q.kappa * e, 0.2)  # 0.2: stay finite inside tight turns
            s = s + along / denom
        q = self.at(s)
        e = -(px - q.x) * jnp.sin(q.psi) + (py - q.y) * jnp.cos(q.psi)
        return Projection(s, e, q.psi, q.kappa)

    def s_grid(self) -> np.ndarray:
        """Arc lengths of the nodes [m]."""
        return np.arange(np.shape(self.x)[-1]) * float(self.ds)


def _positive(func: str, name: str, value: Any, unit: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{func}: {name} = {value!r} [{unit}]: expected a number") from None
    if not (math.isfinite(v) and v > 0):
        raise ParameterError(f"{func}: {name} = {v:g} [{unit}]: expected a finite number > 0")
    return v


def from_curvature(
    length: float,
    kappa: Any,
    *,
    ds: float = 0.25,
    x0: float = 0.0,
    y0: float = 0.0,
    psi0: float = 0.0,
) -> Path:
    """Path of given curvature ``kappa(s)`` [1/m] (a NumPy-vectorised callable or a number).

    Heading and position are integrated step by step with the curvature at each step's middle
    held constant (exact circular arcs per step: chord ``2 sin(dpsi/2) / kappa``).
    """
    length = _positive("from_curvature", "length", length, "m")
    ds = _positive("from_curvature", "ds", ds, "m")
    n_seg = max(1, math.ceil(length / ds - 1e-9))
    step = length / n_seg
    s = np.arange(n_seg + 1) * step
    s_mid = s[:-1] + 0.5 * step
    k_fn = kappa if callable(kappa) else (lambda q: np.full_like(q, float(kappa)))
    k_mid = np.asarray(k_fn(s_mid), dtype=np.float64)
    k_nodes = np.asarray(k_fn(s), dtype=np.float64)
    if not (np.all(np.isfinite(k_mid)) and np.all(np.isfinite(k_nodes))):
        raise ParameterError("from_curvature: kappa(s) returned NaN or inf; expected finite values")
    dpsi = k_mid * step
    psi = psi0 + np.concatenate([[0.0], np.cumsum(dpsi)])
    chord = step * np.sinc(dpsi / (2.0 * np.pi))  # np.sinc(x) = sin(pi x)/(pi x)
    mid_heading = psi[:-1] + 0.5 * dpsi
    x = x0 + np.concatenate([[0.0], np.cumsum(chord * np.cos(mid_heading))])
    y = y0 + np.concatenate([[0.0], np.cumsum(chord * np.sin(mid_heading))])
    return Path(ds=step, x=x, y=y, psi=psi, kappa=k_nodes)


def straight(
    length: float, *, ds: float = 1.0, x0: float = 0.0, y0: float = 0.0, psi0: float = 0.0
) -> Path:
    """Straight line of ``length`` [m] from ``(x0, y0)`` along heading ``psi0``."""
    return from_curvature(length, 0.0, ds=ds, x0=x0, y0=y0, psi0=psi0)


def circle(
    radius: float,
    *,
    turns: float = 1.0,
    direction: int = 1,
    lead_in: float = 0.0,
    ds: float = 0.25,
) -> Path:
    """Circle of ``radius`` [m], ``turns`` revolutions, left (``direction = +1``) or right.

    With ``lead_in > 0`` [m] a straight leads into the circle (tangentially).  Starts at the
    origin heading along x.
    """
    r = _positive("circle", "radius", radius, "m")
    turns = _positive("circle", "turns", turns, "-")
    if direction not in (1, -1):
        raise ParameterError(f"circle: direction = {direction!r}: expected +1 (left) or -1 (right)")
    if lead_in < 0 or not math.isfinite(lead_in):
        raise ParameterError(f"circle: lead_in = {lead_in:g} [m]: expected a finite number >= 0")
    arc = 2.0 * math.pi * r * turns
    k = direction / r
    return from_curvature(
        lead_in + arc, lambda s: np.where(s < lead_in, 0.0, k), ds=ds, x0=-lead_in
    )


def clothoid(
    length: float,
    kappa_end: float,
    *,
    lead_in: float = 0.0,
    arc_after: float = 0.0,
    ds: float = 0.25,
) -> Path:
    """Clothoid (section 4.1.4): curvature rising linearly from 0 to ``kappa_end`` over ``length``.

    Eq. (4.26) with the arc length ``s = v t``: ``kappa(s) = kappa_end s / length``; optional
    straight ``lead_in`` before and circular arc ``arc_after`` [m] of curvature ``kappa_end``
    after (the entry of a curve).
    """
    length = _positive("clothoid", "length", length, "m")
    try:
        kc = float(kappa_end)
    except (TypeError, ValueError):
        raise ParameterError(
            f"clothoid: kappa_end = {kappa_end!r} [1/m]: expected a number"
        ) from None
    if not math.isfinite(kc) or kc == 0.0:
        raise ParameterError(f"clothoid: kappa_end = {kc:g} [1/m]: expected a finite number != 0")
    for name, v in (("lead_in", lead_in), ("arc_after", arc_after)):
        if v < 0 or not math.isfinite(v):
            raise ParameterError(f"clothoid: {name} = {v:g} [m]: expected a finite number >= 0")

    def kappa(s: Any) -> Any:
        q = np.clip((s - lead_in) / length, 0.0, 1.0)
        return kc * q

    return from_curvature(lead_in + length + arc_after, kappa, ds=ds, x0=-lead_in)


def polyline(
    x: Sequence[float] | np.ndarray,
    y: Sequence[float] | np.ndarray,
    *,
    ds: float = 0.25,
    max_turn_deg: float = 90.0,
) -> Path:
    """Path through the points ``(x_i, y_i)`` [m], resampled at ``ds`` along the polygon.

    A point where the path turns by ``max_turn_deg`` or more (it doubles back), repeated points
    and NaN are refused.  Headings at the new nodes follow the resampled polygon (central
    differences); curvature is their arc-length derivative.
    """
    xa = np.asarray(x, dtype=np.float64)
    ya = np.asarray(y, dtype=np.float64)
    if xa.ndim != 1 or xa.shape != ya.shape or xa.size < 2:
        raise ParameterError(
            f"polyline: x, y have shapes {xa.shape}, {ya.shape}; expected two equal 1-D arrays of "
            ">= 2 points"
        )
    if not (np.all(np.isfinite(xa)) and np.all(np.isfinite(ya))):
        raise ParameterError("polyline: x, y contain NaN or inf; expected finite coordinates")
    ds = _positive("polyline", "ds", ds, "m")
    seg = np.hypot(np.diff(xa), np.diff(ya))
    if np.any(seg == 0.0):
        i = int(np.flatnonzero(seg == 0.0)[0])
        raise ParameterError(f"polyline: points {i} and {i + 1} coincide; expected distinct points")
    heading = np.arctan2(np.diff(ya), np.diff(xa))
    turn = np.angle(np.exp(1j * np.diff(heading)))
    if np.any(np.abs(turn) >= math.radians(max_turn_deg)):
        i = int(np.flatnonzero(np.abs(turn) >= math.radians(max_turn_deg))[0]) + 1
        raise ParameterError(
            f"polyline: the path doubles back at point {i} (turn of "
            f"{math.degrees(turn[i - 1]):.1f} deg); expected turns below {max_turn_deg:g} deg"
        )
    s_pts = np.concatenate([[0.0], np.cumsum(seg)])
    n_seg = max(1, math.ceil(s_pts[-1] / ds - 1e-9))
    step = s_pts[-1] / n_seg
    s = np.arange(n_seg + 1) * step
    xs = np.interp(s, s_pts, xa)
    ys = np.interp(s, s_pts, ya)
    psi = np.unwrap(np.arctan2(np.gradient(ys, step), np.gradient(xs, step)))
    kappa = np.gradient(psi, step)
    return Path(ds=step, x=xs, y=ys, psi=psi, kappa=kappa)


@dataclasses.dataclass(frozen=True)
class Lane:
    """One lane of a cone course: ``x`` from ``x_start`` to ``x_end`` [m], ``y`` between
    ``y_right`` and ``y_left`` [m] (ISO 8855: left = +y)."""

    name: str
    x_start: float
    x_end: float
    y_right: float
    y_left: float

    @property
    def width(self) -> float:
        return self.y_left - self.y_right

    @property
    def y_centre(self) -> float:
        return 0.5 * (self.y_left + self.y_right)


@dataclasses.dataclass(frozen=True)
class ConeCourse:
    """Lanes, cone positions and the driver's path of a lane-change course."""

    name: str
    vehicle_width: float
    lanes: tuple[Lane, ...]
    path: Path
    cone_spacing: float

    def cones(self) -> np.ndarray:
        """Cone positions ``(n_cones, 2)`` [m]: along both boundaries of each lane, from its
        start to its end, at most ``cone_spacing`` apart (both ends included)."""
        pts = []
        for lane in self.lanes:
            n = max(1, math.ceil((lane.x_end - lane.x_start) / self.cone_spacing - 1e-9))
            xs = np.linspace(lane.x_start, lane.x_end, n + 1)
            for y in (lane.y_right, lane.y_left):
                pts.append(np.column_stack([xs, np.full_like(xs, y)]))
        return np.concatenate(pts)

    @property
    def x_end(self) -> float:
        return self.lanes[-1].x_end


def _corners_inside(
    x: np.ndarray,
    y: np.ndarray,
    dy: np.ndarray,
    lanes: Sequence[Lane],
    body: tuple[float, float, float],
    margins: Sequence[float],
) -> bool:
    """Every body corner inside every lane whose x-range it is in (with ``margin``)."""
    front, rear, width = body
    psi = np.arctan(dy)
    c, s = np.cos(psi), np.sin(psi)
    for lx, ly in ((front, 0.5 * width), (front, -0.5 * width), (-rear, 0.5 * width),
                   (-rear, -0.5 * width)):  # fmt: skip
        cx = x + c * lx - s * ly
        cy = y + s * lx + c * ly
        for lane, margin in zip(lanes, margins, strict=True):
            m = (cx >= lane.x_start) & (cx <= lane.x_end)
            if np.any(cy[m] > lane.y_left - margin) or np.any(cy[m] < lane.y_right + margin):
                return False
    return True


def _course(
    name: str,
    lanes: Sequence[Lane],
    body: tuple[float, float, float],
    cone_spacing: float,
    margin: float,
    lead_in: float,
    run_out: float,
    ds: float,
    sharpness: float,
) -> ConeCourse:
    if not (isinstance(margin, int | float) and 0.0 <= margin < 1.0):
        raise ParameterError(f"{name}: margin = {margin!r} [m]: expected 0 <= margin < 1")
    sharpness = _positive(name, "sharpness", sharpness, "1/m^2")
    path = _course_path(
        lanes, body=body, margin=margin, lead_in=lead_in, run_out=run_out, ds=ds,
        sharpness=sharpness,
    )  # fmt: skip
    return ConeCourse(name, body[2], tuple(lanes), path, cone_spacing)


def _course_path(
    lanes: Sequence[Lane],
    *,
    body: tuple[float, float, float],
    margin: float,
    lead_in: float,
    run_out: float,
    ds: float,
    sharpness: float,
) -> Path:
    """A test driver's line: the centre-of-gravity line of the smallest peak curvature that keeps
    every body corner (``body = (front, rear, width)``, from the centre of gravity) at least
    ``margin`` inside each lane while the corner is in the lane's x-range (a lane with less slack
    than ``margin``: 80 % of its slack) and changes its curvature by at most ``sharpness`` per
    metre, found as a linear programme (:func:`_min_curvature_line`).
    The line starts on the entry lane's centre line 20 m before the course and runs out straight
    after it (along x beyond the exit lane)."""
    margins = [min(margin, 0.8 * 0.5 * (lane.width - body[2])) for lane in lanes]
    x = np.arange(lanes[0].x_start - lead_in, lanes[-1].x_end + run_out + 1e-9, ds / 4.0)
    y = _min_curvature_line(x, lanes, body, margins, sharpness=sharpness)
    return polyline(x, y, ds=ds)


def _min_curvature_line(
    x_out: np.ndarray,
    lanes: Sequence[Lane],
    body: tuple[float, float, float],
    margins: Sequence[float],
    *,
    h: float = 0.5,
    slack: float = 1.03,
    sharpness: float,
) -> np.ndarray:
    """Lateral position ``y(x_out)`` [m] of the minimum-peak-curvature line through the lanes.

    Unknowns ``y_i`` on a grid of step ``h`` [m] from 20 m before the first lane to 15 m after
    the last one.  Constraints, linear in ``y`` (small yaw angles, heading ``psi ~ y'``): each
    body corner at ``x_i + l_x`` (``l_x = front`` or ``-rear``) lies at ``y_i + l_x y'_i +/- W/2``
    and must stay ``margin`` inside every lane whose x-range holds it; ``|y''_i| <= t``;
    ``|y''_{i+1} - y''_i| <= sharpness h`` (a finite steering rate); the grid
    starts on the entry lane's centre line and both ends are straight (``y' = 0``).  Stage 1
    minimises the peak curvature ``t``; stage 2 minimises the total curvature ``sum |y''_i| h``
    with the peak at most ``slack t*`` (the bang-bang solutions of stage 1 are not unique: stage 2
    keeps the curvature where the lanes need it).  On ``x_out`` the grid's curvature is
    interpolated linearly and integrated twice (straight beyond the grid).  The small-angle corners are checked exactly afterwards
    (:func:`_corners_inside`; the approximation errs by ``(W/2)(1 - cos psi)``, 4 cm at 0.3 rad,
    covered by the margins); an infeasible course is an error naming the body."""
    import scipy.sparse as sps
    from scipy.optimize import linprog

    front, rear, W = body
    x = np.arange(lanes[0].x_start - 20.0, lanes[-1].x_end + 15.0 + 1e-9, h)
    n = x.size
    ci, cj, cv, lo, hi = [], [], [], [], []
    k = 0
    for i in range(1, n - 1):
        for lx in (front, -rear):
            for lane, m in zip(lanes, margins, strict=True):
                if lane.x_start <= x[i] + lx <= lane.x_end:
                    ci += [k, k, k]
                    cj += [i, i + 1, i - 1]
                    cv += [1.0, lx / (2 * h), -lx / (2 * h)]
                    lo.append(lane.y_right + m + 0.5 * W)
                    hi.append(lane.y_left - m - 0.5 * W)
                    k += 1
    A_c = sps.csr_matrix((cv, (ci, cj)), shape=(k, n))
    rows = np.repeat(np.arange(n - 2), 3)
    cols = (np.arange(1, n - 1)[:, None] + np.array([-1, 0, 1])).ravel()
    D2 = sps.csr_matrix((np.tile([1.0, -2.0, 1.0], n - 2) / h**2, (rows, cols)), shape=(n - 2, n))
    eq = sps.csr_matrix(([1.0, -1.0, 1.0, -1.0, 1.0], ([0, 0, 1, 1, 2], [0, 1, n - 1, n - 2, 0])),
                        shape=(3, n))  # fmt: skip
    b_eq = np.array([0.0, 0.0, lanes[0].y_centre])
    # sharpness: |kappa_{i+1} - kappa_i| / h <= sharpness (a driver steers at a finite rate,
    # the car's curvature follows with its yaw response: no bang-bang reversal)
    D3 = ((D2[1:] - D2[:-1]) / h).tocsr()
    A_y = sps.vstack([A_c, -A_c, D3, -D3]).tocsr()
    b_y = np.concatenate([np.asarray(hi), -np.asarray(lo), np.full(2 * (n - 3), sharpness)])
    m_y = A_y.shape[0]
    one = sps.csr_matrix(np.ones((n - 2, 1)))
    b_ub = np.concatenate([b_y, np.zeros(2 * (n - 2))])
    # stage 1: variables (y, t), |y''_i| <= t, minimise t
    A1 = sps.vstack([
        sps.hstack([A_y, sps.csr_matrix((m_y, 1))]),
        sps.hstack([D2, -one]), sps.hstack([-D2, -one]),
    ]).tocsr()  # fmt: skip
    c1 = np.zeros(n + 1)
    c1[-1] = 1.0
    r1 = linprog(c1, A_ub=A1, b_ub=b_ub, A_eq=sps.hstack([eq, sps.csr_matrix((3, 1))]),
                 b_eq=b_eq, bounds=[(None, None)] * n + [(0.0, None)], method="highs")  # fmt: skip
    if r1.status != 0:
        raise ParameterError(
            f"cone course: body (front, rear, width) = ({front:g}, {rear:g}, {W:g}) m: no line "
            "keeps the body inside the lanes; expected a smaller body or margin"
        )
    t_max = slack * float(r1.x[-1])
    # stage 2: variables (y, u), |y''_i| <= u_i <= t_max, minimise sum u_i
    I2 = sps.identity(n - 2, format="csr")
    A2 = sps.vstack([
        sps.hstack([A_y, sps.csr_matrix((m_y, n - 2))]),
        sps.hstack([D2, -I2]), sps.hstack([-D2, -I2]),
    ]).tocsr()  # fmt: skip
    c2 = np.concatenate([np.zeros(n), np.ones(n - 2)])
    r2 = linprog(c2, A_ub=A2, b_ub=b_ub, A_eq=sps.hstack([eq, sps.csr_matrix((3, n - 2))]),
                 b_eq=b_eq, bounds=[(None, None)] * n + [(0.0, t_max)] * (n - 2),
                 method="highs")  # fmt: skip
    y = r2.x[:n] if r2.status == 0 else r1.x[:n]
    # the line on x_out: its curvature y'' interpolated linearly between the grid nodes (no
    # overshoot of the peak, continuous for the driver) and integrated twice from the start
    d2 = np.concatenate([[0.0], D2 @ y, [0.0]])
    k_out = np.interp(x_out, x, d2, left=0.0, right=0.0)
    dx = np.diff(x_out)
    dy = np.concatenate([[0.0], np.cumsum(0.5 * (k_out[1:] + k_out[:-1]) * dx)])
    y_out = y[0] + np.concatenate([[0.0], np.cumsum(0.5 * (dy[1:] + dy[:-1]) * dx)])
    if not _corners_inside(x_out, y_out, dy, lanes, body, [0.0] * len(lanes)):
        _log.warning("cone course: the line leaves a lane by less than the small-angle error")
    return np.asarray(y_out)


LINE_MARGIN = 0.1
"""Margin [m] the driver's line keeps between the body and the lane boundaries (a lane with less
slack: 80 % of it): the trained lane-change driver follows the line within about 0.1 m up to its
highest passing speed (measured on the planar mid-size car, docs/manoeuvres.md)."""

LINE_SHARPNESS = 0.02
"""Largest rate of change of the line's curvature along it [1/m^2]: the curvature reverses over
no less than ``2 kappa_max / 0.02`` (about 2.5 m on ISO 3888-2) -- a finite steering rate."""


def _width(func: str, W: float) -> float:
    return _positive(func, "vehicle_width", W, "m")


def iso3888_1(
    vehicle_width: float,
    *,
    exit_length: float = 30.0,
    lead_in: float = 30.0,
    run_out: float = 50.0,
    cone_spacing: float = 5.0,
    front: float = 2.2,
    rear: float = 2.5,
    margin: float = LINE_MARGIN,
    ds: float = 0.25,
    sharpness: float = LINE_SHARPNESS,
) -> ConeCourse:
    """ISO 3888-1 double lane change for a vehicle of width ``vehicle_width`` [m]."""
    W = _width("iso3888_1", vehicle_width)
    front = _positive("iso3888_1", "front", front, "m")
    rear = _positive("iso3888_1", "rear", rear, "m")
    exit_length = _positive("iso3888_1", "exit_length", exit_length, "m")
    w1, w3, w5 = 1.1 * W + 0.25, 1.2 * W + 0.25, 1.3 * W + 0.25
    y_r = -0.5 * w1
    lanes = (
        Lane("entry", 0.0, 15.0, y_r, y_r + w1),
        Lane("offset", 45.0, 70.0, y_r + 3.5, y_r + 3.5 + w3),
        Lane("exit", 95.0, 95.0 + exit_length, y_r, y_r + w5),
    )
    return _course(
        "ISO 3888-1", lanes, (front, rear, W), cone_spacing, margin, lead_in, run_out, ds,
        sharpness,
    )  # fmt: skip


def iso3888_2(
    vehicle_width: float,
    *,
    lead_in: float = 30.0,
    run_out: float = 50.0,
    cone_spacing: float = 3.0,
    front: float = 2.2,
    rear: float = 2.5,
    margin: float = LINE_MARGIN,
    ds: float = 0.25,
    sharpness: float = LINE_SHARPNESS,
) -> ConeCourse:
    """ISO 3888-2 obstacle avoidance (severe lane change) for a vehicle of width ``W`` [m]."""
    W = _width("iso3888_2", vehicle_width)
    front = _positive("iso3888_2", "front", front, "m")
    rear = _positive("iso3888_2", "rear", rear, "m")
    w1, w3, w5 = 1.1 * W + 0.25, W + 1.0, 3.0
    y_r = -0.5 * w1
    y3_r = y_r + w1 + 1.0
    lanes = (
        Lane("entry", 0.0, 12.0, y_r, y_r + w1),
        Lane("offset", 25.5, 36.5, y3_r, y3_r + w3),
        Lane("exit", 49.0, 61.0, y_r, y_r + w5),
    )
    return _course(
        "ISO 3888-2", lanes, (front, rear, W), cone_spacing, margin, lead_in, run_out, ds,
        sharpness,
    )  # fmt: skip
