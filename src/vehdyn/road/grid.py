"""Sampled roads: 1-D profiles, two parallel tracks and gridded height maps (pure JAX lookups).

* :class:`ProfileTrack` -- ``z_R(s)`` sampled at spacing ``ds`` (a :class:`~vehdyn.road.base.Track`
  for quarter-car models, Eqs. (5.3), (5.4));
* :class:`TwoTrackRoad` -- two parallel tracks ``z_1(s_1)``, ``z_2(s_2)`` (Eq. (6.1)) at lateral
  positions ``y_left``, ``y_right``, as a surface that blends linearly between them;
* :class:`HeightMap` -- a regular grid ``z[i, j] = z(x0 + i dx, y0 + j dy)`` with bilinear or
  bicubic (Catmull-Rom) interpolation and analytic gradients, so that height and normal come
  from one lookup.

Outside the sampled range every lookup continues the edge value (zero slope there); see
``docs/road.md``.  Interpolation choices: ``"linear"``/``"bilinear"`` is exact at the nodes and
has a slope that jumps at cell borders; ``"cubic"``/``"bicubic"`` (Catmull-Rom) is also exact at
the nodes and has a continuous slope, which matters for tire contact (Eq. (2.23) needs a normal).

File helpers (NumPy only): :func:`load_profile` / :func:`save_profile` (CSV with ``s,z`` or
``s,z_left,z_right`` columns and ``# key = value`` metadata lines), :func:`load_height_map` /
:func:`save_height_map` (``.npz`` with ``x``, ``y``, ``z`` or the grid CSV described there).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ConfigError, ParameterError
from vehdyn.core.params import ParamsBase, at, check_choice, param, parameters
from vehdyn.core.textfile import read_text
from vehdyn.road.base import RoadSurface, Track

__all__ = [
    "HeightMap",
    "ProfileTrack",
    "TwoTrackRoad",
    "load_height_map",
    "load_profile",
    "save_height_map",
    "save_profile",
]

_METHODS_1D = ("linear", "cubic")
_METHODS_2D = ("bilinear", "bicubic")


# --------------------------------------------------------------------------- interpolation kernels
#: Coordinates within this many float64 ulps of a node count as the node (see :func:`_cell`).
_NODE_SNAP_ULPS = 64.0


def _cell(coord: Any, origin: Any, step: Any, n: int) -> tuple[Any, Any, Any]:
    """Cell index ``i`` in ``[0, n-2]``, local coordinate ``t`` in ``[0, 1]``, inside-mask.

    A coordinate within :data:`_NODE_SNAP_ULPS` ulps of a node is snapped onto it.  Without this
    the cell of a point on a node -- and with linear interpolation the slope, which jumps there
    -- depended on the last bit of ``(coord - origin) / step``, which XLA computes differently in
    a single run (``step`` constant-folded to a reciprocal) and in a batch: a body oscillator on
    a class-C road at 20 m/s hits a node at every fifth RK4 stage, and single and batched runs
    differed by 4 % of max |x| (issue 19).  The snap moves a coordinate by at most 64 ulps.
    """
    f = (coord - origin) / step
    nearest = jnp.round(f)
    tol = _NODE_SNAP_ULPS * jnp.finfo(jnp.float64).eps * jnp.maximum(1.0, jnp.abs(f))
    snapped = jnp.where(jnp.abs(f - nearest) <= tol, nearest, f)
    f = f + jax.lax.stop_gradient(snapped - f)  # the value snaps, d f / d coord stays 1 / step
    inside = (f >= 0.0) & (f <= n - 1.0)
    f = jnp.clip(f, 0.0, n - 1.0)
    i = jnp.clip(jnp.floor(f), 0, n - 2).astype(jnp.int32)
    return i, f - i, inside


def _catmull_rom(t: Any) -> tuple[Any, Any]:
    """Catmull-Rom weights of the 4 taps ``i-1 ... i+2`` and their derivatives, shape ``(..., 4)``."""
    t2 = t * t
    t3 = t2 * t
    w = jnp.stack(
        [
            0.5 * (-t3 + 2.0 * t2 - t),
            0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
            0.5 * (-3.0 * t3 + 4.0 * t2 + t),
            0.5 * (t3 - t2),
        ],
        axis=-1,
    )
    dw = jnp.stack(
        [
            0.5 * (-3.0 * t2 + 4.0 * t - 1.0),
            0.5 * (9.0 * t2 - 10.0 * t),
            0.5 * (-9.0 * t2 + 8.0 * t + 1.0),
            0.5 * (3.0 * t2 - 2.0 * t),
        ],
        axis=-1,
    )
    return w, dw


def _taps(i: Any, n: int) -> Any:
    return jnp.clip(i[..., None] + jnp.arange(-1, 3), 0, n - 1)


def _interp1(z: Any, origin: Any, step: Any, s: Any, method: str) -> tuple[Any, Any]:
    """Value and slope of a sampled 1-D function (constant continuation outside)."""
    n = z.shape[-1]
    s = jnp.asarray(s, float)
    i, t, inside = _cell(s, origin, step, n)
    if method == "linear":
        z0 = z[i]
        z1 = z[i + 1]
        val = z0 + t * (z1 - z0)
        slope = (z1 - z0) / step
    else:
        w, dw = _catmull_rom(t)
        zz = z[_taps(i, n)]
        val = jnp.sum(w * zz, axis=-1)
        slope = jnp.sum(dw * zz, axis=-1) / step
    return val, jnp.where(inside, slope, 0.0)


def _check_grid_values(cls: str, field: str, z: np.ndarray, min_shape: tuple[int, ...]) -> None:
    if z.ndim != len(min_shape) or any(a < b for a, b in zip(z.shape, min_shape, strict=True)):
        raise ParameterError(
            f"{cls}.{field}: shape {z.shape}, expected {len(min_shape)}-D with at least "
            f"{'x'.join(str(m) for m in min_shape)} samples"
        )


# --------------------------------------------------------------------------------- 1-D profiles
@parameters
class ProfileTrack(Track):
    """Sampled road profile ``z_R(s_k)``, ``s_k = s0 + k ds`` (Eq. (5.3)); slope for Eq. (5.4).

    ``dz_ds`` is the analytic slope of the interpolant (the same as ``jax.grad`` of ``z``).
    """

    s0: float = param("m", "distance of the first sample")
    ds: float = param("m", "sample spacing", gt=0)
    heights: Any = param("m", "profile heights z_R(s_k), shape (n,), n >= 2")
    method: str = param("", "interpolation: 'linear' or 'cubic' (Catmull-Rom)", static=True)

    def _validate(self) -> None:
        check_choice("ProfileTrack.method", self.method, _METHODS_1D)
        _check_grid_values("ProfileTrack", "heights", np.asarray(self.heights), (2,))

    @property
    def s(self) -> np.ndarray:
        """Sample positions [m] (NumPy)."""
        n = np.shape(self.heights)[-1]
        return np.asarray(self.s0) + np.asarray(self.ds) * np.arange(n)

    @property
    def length(self) -> float:
        return float((np.shape(self.heights)[-1] - 1) * self.ds)

    def z_and_slope(self, s: Any) -> tuple[Any, Any]:
        """``(z_R, dz_R/ds)`` at ``s`` in one lookup."""
        return _interp1(jnp.asarray(self.heights), self.s0, self.ds, s, self.method)

    def z(self, s: Any) -> Any:  # type: ignore[override]
        return self.z_and_slope(s)[0]

    def dz_ds(self, s: Any) -> Any:
        return self.z_and_slope(s)[1]


@parameters
class TwoTrackRoad(RoadSurface, ParamsBase):
    """Two parallel tracks (Eq. (6.1)) along ``x``, at ``y = y_left`` and ``y = y_right``.

    As a surface the height varies linearly in ``y`` between the tracks and keeps the nearer
    track's value outside them: ``z(x, y) = (1-λ) z_right(x) + λ z_left(x)``,
    ``λ = clip((y - y_right)/(y_left - y_right), 0, 1)``.
    """

    x0: float = param("m", "x of the first sample")
    dx: float = param("m", "sample spacing along x", gt=0)
    z_left: Any = param("m", "left-track heights, shape (n,)")
    z_right: Any = param("m", "right-track heights, shape (n,)")
    y_left: float = param("m", "lateral position of the left track")
    y_right: float = param("m", "lateral position of the right track")
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)
    method: str = param("", "interpolation along x: 'linear' or 'cubic'", static=True)

    def _validate(self) -> None:
        check_choice("TwoTrackRoad.method", self.method, _METHODS_1D)
        _check_grid_values("TwoTrackRoad", "z_left", np.asarray(self.z_left), (2,))
        if np.shape(self.z_right) != np.shape(self.z_left):
            self._fail(
                "z_right", f"the shape of z_left {np.shape(self.z_left)}", np.asarray(self.z_right)
            )
        y_right = np.asarray(self.y_right)
        self._require(
            "y_left",
            np.asarray(self.y_left) > y_right,
            lambda i: f"> y_right = {at(y_right, i):g} m (ISO 8855: y to the left)",
        )

    def track(self, side: str) -> ProfileTrack:
        """The left (``"left"``) or right (``"right"``) track as a :class:`ProfileTrack`."""
        if side not in ("left", "right"):
            raise ParameterError(f"TwoTrackRoad.track side = {side!r}: expected 'left' or 'right'")
        z = self.z_left if side == "left" else self.z_right
        return ProfileTrack(s0=self.x0, ds=self.dx, heights=z, method=self.method)

    def _blend(self, y: Any) -> tuple[Any, Any]:
        width = self.y_left - self.y_right
        lam_raw = (jnp.asarray(y, float) - self.y_right) / width
        inside = (lam_raw >= 0.0) & (lam_raw <= 1.0)
        return jnp.clip(lam_raw, 0.0, 1.0), jnp.where(inside, 1.0 / width, 0.0)

    def height_and_gradient(self, x: Any, y: Any) -> tuple[Any, Any, Any]:
        """``(z, dz/dx, dz/dy)`` at ``(x, y)``."""
        x, y = jnp.broadcast_arrays(jnp.asarray(x, float), jnp.asarray(y, float))
        zl, sl = _interp1(jnp.asarray(self.z_left), self.x0, self.dx, x, self.method)
        zr, sr = _interp1(jnp.asarray(self.z_right), self.x0, self.dx, x, self.method)
        lam, dlam = self._blend(y)
        z = zr + lam * (zl - zr)
        return z, sr + lam * (sl - sr), dlam * (zl - zr)

    def height(self, x: Any, y: Any) -> Any:
        return self.height_and_gradient(x, y)[0]

    def gradient(self, x: Any, y: Any) -> tuple[Any, Any]:
        _, gx, gy = self.height_and_gradient(x, y)
        return gx, gy

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y)))


# ---------------------------------------------------------------------------------- height maps
@parameters
class HeightMap(RoadSurface):
    """Regular height grid ``z[i, j] = z(x0 + i dx, y0 + j dy)``, shape ``(nx, ny)``.

    ``method = "bilinear"`` (4 nodes, slope jumps at cell borders) or ``"bicubic"``
    (Catmull-Rom, 16 nodes, continuous slope).  Height and gradient come from one lookup
    (:meth:`height_and_gradient`, :meth:`height_and_normal`); ``jax.grad`` of :meth:`height`
    gives the same gradient.
    """

    x0: float = param("m", "x of the first grid row")
    y0: float = param("m", "y of the first grid column")
    dx: float = param("m", "grid spacing along x", gt=0)
    dy: float = param("m", "grid spacing along y", gt=0)
    z: Any = param("m", "heights, shape (nx, ny), nx, ny >= 2")
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)
    method: str = param("", "interpolation: 'bilinear' or 'bicubic'", static=True)

    def _validate(self) -> None:
        check_choice("HeightMap.method", self.method, _METHODS_2D)
        _check_grid_values("HeightMap", "z", np.asarray(self.z), (2, 2))

    @property
    def x(self) -> np.ndarray:
        return np.asarray(self.x0) + np.asarray(self.dx) * np.arange(np.shape(self.z)[0])

    @property
    def y(self) -> np.ndarray:
        return np.asarray(self.y0) + np.asarray(self.dy) * np.arange(np.shape(self.z)[1])

    def height_and_gradient(self, x: Any, y: Any) -> tuple[Any, Any, Any]:
        """``(z, dz/dx, dz/dy)`` at ``(x, y)`` (broadcast)."""
        x, y = jnp.broadcast_arrays(jnp.asarray(x, float), jnp.asarray(y, float))
        z = jnp.asarray(self.z)
        nx, ny = z.shape
        zf = z.reshape(-1)
        i, tx, in_x = _cell(x, self.x0, self.dx, nx)
        j, ty, in_y = _cell(y, self.y0, self.dy, ny)
        if self.method == "bilinear":
            k = i * ny + j
            z00 = zf[k]
            z01 = zf[k + 1]
            z10 = zf[k + ny]
            z11 = zf[k + ny + 1]
            a = z00 + ty * (z01 - z00)
            b = z10 + ty * (z11 - z10)
            h = a + tx * (b - a)
            gx = (b - a) / self.dx
            gy = ((1.0 - tx) * (z01 - z00) + tx * (z11 - z10)) / self.dy
        else:
            wx, dwx = _catmull_rom(tx)
            wy, dwy = _catmull_rom(ty)
            k = _taps(i, nx)[..., :, None] * ny + _taps(j, ny)[..., None, :]
            zz = zf[k]  # (..., 4, 4)
            zy = jnp.einsum("...ab,...b->...a", zz, wy)
            h = jnp.sum(wx * zy, axis=-1)
            gx = jnp.sum(dwx * zy, axis=-1) / self.dx
            gy = jnp.sum(wx * jnp.einsum("...ab,...b->...a", zz, dwy), axis=-1) / self.dy
        return h, jnp.where(in_x, gx, 0.0), jnp.where(in_y, gy, 0.0)

    def height(self, x: Any, y: Any) -> Any:
        return self.height_and_gradient(x, y)[0]

    def gradient(self, x: Any, y: Any) -> tuple[Any, Any]:
        _, gx, gy = self.height_and_gradient(x, y)
        return gx, gy

    def height_and_normal(self, x: Any, y: Any) -> tuple[Any, Any]:
        """Height ``(...)`` and unit normal ``(..., 3)`` from one lookup."""
        h, gx, gy = self.height_and_gradient(x, y)
        inv = 1.0 / jnp.sqrt(1.0 + gx * gx + gy * gy)
        return h, jnp.stack([-gx * inv, -gy * inv, inv], axis=-1)

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y)))

    @classmethod
    def from_arrays(
        cls, x: Any, y: Any, z: Any, *, mu: float = 1.0, method: str = "bilinear", source: str = ""
    ) -> HeightMap:
        """Height map from node coordinates ``x (nx,)``, ``y (ny,)`` and heights ``z (nx, ny)``.

        The coordinates must be equally spaced and increasing; NaN heights are refused with
        their position (``source`` names the file in messages).
        """
        where = f"{source}: " if source else ""
        x = np.asarray(x, float)
        y = np.asarray(y, float)
        z = np.asarray(z, float)
        if z.shape != (x.size, y.size):
            raise ParameterError(
                f"{where}height grid of shape {z.shape}: expected (len(x), len(y)) = "
                f"({x.size}, {y.size})"
            )
        for name, c in (("x", x), ("y", y)):
            if c.size < 2:
                raise ParameterError(f"{where}{name}: expected at least 2 grid lines, got {c.size}")
            d = np.diff(c)
            if not np.all(d > 0) or np.ptp(d) > 1e-6 * abs(d.mean()):
                raise ParameterError(
                    f"{where}{name} grid lines: expected equally spaced, increasing values"
                )
        bad = np.argwhere(~np.isfinite(z))
        if bad.size:
            i, j = bad[0]
            raise ParameterError(
                f"{where}height z[{i}, {j}] at x = {x[i]:.6g} m, y = {y[j]:.6g} m is "
                f"{z[i, j]}: expected finite heights ({len(bad)} bad values)"
            )
        return cls(
            x0=x[0],
            y0=y[0],
            dx=(x[-1] - x[0]) / (x.size - 1),
            dy=(y[-1] - y[0]) / (y.size - 1),
            z=z,
            mu=mu,
            method=method,
        )


# --------------------------------------------------------------------------------- file helpers
def _read_meta(text: str) -> dict[str, str]:
    meta = {}
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        if "=" in line:
            k, v = line[1:].split("=", 1)
            meta[k.strip()] = v.strip()
    return meta


def _read_text(path: Path, what: str) -> str:
    try:
        return read_text(path, what=what)
    except ConfigError as exc:
        raise ConfigError(f"{what} {exc}") from None


def save_profile(path: str | Path, road: ProfileTrack | TwoTrackRoad, **meta: Any) -> Path:
    """Write a profile as CSV (``s,z`` or ``s,z_left,z_right``); ``meta`` as ``# k = v`` lines."""
    path = Path(path)
    lines = [f"# {k} = {v}" for k, v in meta.items()]
    if isinstance(road, TwoTrackRoad):
        lines += [f"# y_left = {float(road.y_left)!r}", f"# y_right = {float(road.y_right)!r}"]
        s = np.asarray(road.x0) + np.asarray(road.dx) * np.arange(np.size(road.z_left))
        data = np.column_stack([s, np.asarray(road.z_left), np.asarray(road.z_right)])
        header = "s,z_left,z_right"
    else:
        data = np.column_stack([road.s, np.asarray(road.heights)])
        header = "s,z"
    with path.open("w") as fh:
        fh.write("\n".join([*lines, header]) + "\n")
        np.savetxt(fh, data, delimiter=",", fmt="%.10g")
    return path


def load_profile(
    path: str | Path, *, method: str = "linear", mu: float = 1.0
) -> ProfileTrack | TwoTrackRoad:
    """Read a CSV profile written by :func:`save_profile` (or any CSV with those columns).

    Columns ``s,z`` give a :class:`ProfileTrack`; ``s,z_left,z_right`` a :class:`TwoTrackRoad`
    whose track positions come from ``# y_left = ...`` / ``# y_right = ...`` lines.
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"road profile {path}: file not found")
    text = _read_text(path, "road profile")
    meta = _read_meta(text)
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.startswith("#")]
    if len(lines) < 3:
        raise ConfigError(f"road profile {path}: expected a header line and at least 2 rows")
    names = tuple(n.strip() for n in lines[0].split(","))
    if "s" not in names or not ({"z"} <= set(names) or {"z_left", "z_right"} <= set(names)):
        raise ConfigError(
            f"road profile {path}: columns {names}, expected 's,z' or 's,z_left,z_right'"
        )
    try:
        table = np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])
    except ValueError as exc:
        raise ConfigError(f"road profile {path}: unreadable CSV ({exc})") from None
    if table.ndim != 2 or table.shape[1] != len(names):
        raise ConfigError(f"road profile {path}: expected {len(names)} values on every row")
    data = {n: table[:, k] for k, n in enumerate(names)}
    s = np.atleast_1d(data["s"])
    cols = ["z"] if "z" in names else ["z_left", "z_right"]
    for c in ["s", *cols]:
        bad = np.flatnonzero(~np.isfinite(np.atleast_1d(data[c])))
        if bad.size:
            raise ConfigError(
                f"road profile {path}: column {c} row {bad[0] + 1} is not a finite number"
            )
    if s.size < 2 or not np.all(np.diff(s) > 0) or np.ptp(np.diff(s)) > 1e-6 * np.diff(s).mean():
        raise ConfigError(f"road profile {path}: s must be equally spaced and increasing")
    ds = (s[-1] - s[0]) / (s.size - 1)
    if cols == ["z"]:
        return ProfileTrack(s0=s[0], ds=ds, heights=np.atleast_1d(data["z"]), method=method)
    try:
        y_left = float(meta["y_left"])
        y_right = float(meta["y_right"])
    except (KeyError, ValueError):
        raise ConfigError(
            f"road profile {path}: two tracks need '# y_left = ...' and '# y_right = ...' lines"
        ) from None
    return TwoTrackRoad(
        x0=s[0],
        dx=ds,
        z_left=np.atleast_1d(data["z_left"]),
        z_right=np.atleast_1d(data["z_right"]),
        y_left=y_left,
        y_right=y_right,
        mu=mu,
        method=method,
    )


def save_height_map(path: str | Path, hm: HeightMap) -> Path:
    """Write a height map as ``.npz`` (``x``, ``y``, ``z``) or grid CSV (see :func:`load_height_map`)."""
    path = Path(path)
    if path.suffix == ".npz":
        np.savez(path, x=hm.x, y=hm.y, z=np.asarray(hm.z))
    elif path.suffix == ".csv":
        rows = np.column_stack([hm.x, np.asarray(hm.z)])
        with path.open("w") as fh:
            fh.write("x\\y," + ",".join(f"{v:.10g}" for v in hm.y) + "\n")
            np.savetxt(fh, rows, delimiter=",", fmt="%.10g")
    else:
        raise ConfigError(f"height map {path}: expected a .npz or .csv file name")
    return path


def load_height_map(
    path: str | Path,
    *,
    mu: float = 1.0,
    method: str = "bilinear",
    dx: float | None = None,
    dy: float | None = None,
    x0: float = 0.0,
    y0: float = 0.0,
) -> HeightMap:
    """Read a gridded height map.

    * ``.npz`` with arrays ``x (nx,)``, ``y (ny,)``, ``z (nx, ny)``;
    * ``.npy`` with a bare ``(nx, ny)`` array: give ``dx``, ``dy`` (and ``x0``, ``y0``);
    * ``.csv`` grid: first line ``x\\y, y_0, y_1, ...``, then one line per x:
      ``x_i, z_i0, z_i1, ...``.
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"height map {path}: file not found")
    suffix = path.suffix.lower()
    try:
        if suffix == ".npz":
            with np.load(path) as f:
                missing = {"x", "y", "z"} - set(f.files)
                if missing:
                    raise ConfigError(
                        f"height map {path}: arrays {sorted(f.files)}, expected x, y and z"
                    )
                x, y, z = f["x"], f["y"], f["z"]
        elif suffix == ".npy":
            z = np.load(path)
            if dx is None or dy is None:
                raise ConfigError(f"height map {path}: a bare .npy grid needs dx and dy")
            if z.ndim != 2:
                raise ConfigError(f"height map {path}: array of shape {z.shape}, expected 2-D")
            x = x0 + dx * np.arange(z.shape[0])
            y = y0 + dy * np.arange(z.shape[1])
        elif suffix == ".csv":
            _read_text(path, "height map")  # UTF-8 text, not a binary file
            raw = np.genfromtxt(path, delimiter=",", dtype=float)
            if raw.ndim != 2 or raw.shape[0] < 3 or raw.shape[1] < 3:
                raise ConfigError(
                    f"height map {path}: expected a grid CSV with a y header line and x column"
                )
            y = raw[0, 1:]
            x = raw[1:, 0]
            z = raw[1:, 1:]
        else:
            raise ConfigError(f"height map {path}: expected a .npz, .npy or .csv file")
    except (OSError, ValueError) as exc:
        raise ConfigError(f"height map {path}: unreadable ({exc})") from None
    try:
        return HeightMap.from_arrays(x, y, z, mu=mu, method=method, source=str(path))
    except ParameterError as exc:
        raise ConfigError(str(exc)) from None
