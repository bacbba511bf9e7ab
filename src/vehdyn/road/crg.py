"""OpenCRG (``.crg``) road files: reader for the plain-text formats and a writer.

OpenCRG (ASAM) stores a road as a *curved regular grid*: heights ``z(u, v)`` on long sections
parallel to a reference line (``u`` along it, ``v`` to the left), cross sections every
``REFERENCE_LINE_INCREMENT``.  The reference line starts at ``REFERENCE_LINE_START_X/Y`` with
heading ``REFERENCE_LINE_START_PHI`` and may carry a heading channel
``D:reference line phi,rad`` (a curved line), a slope channel ``D:reference line slope,m/m`` and a
banking channel ``D:reference line banking,m/m``.

Supported here:

* sections ``$CT`` (kept as text), ``$ROAD_CRG`` (key = value), ``$KD_Definition``; block
  comments (``*`` in column 1) and inline comments (``!``) in the header;
* the plain-text data formats ``LRFI`` (10-character fields, up to 8 per record) and ``LDFI``
  (20 characters, up to 4), rows wrapped over several records, ``*...`` placeholders as NaN;
* the binary formats ``KRBI`` / ``KDBI`` (big-endian float32 / float64 after the ``$$$$``
  line, NaN-padded 80-byte records; the number of cross sections from
  ``REFERENCE_LINE_END_U`` or, without it, the data length);
* channels ``reference line phi``, ``reference line slope``, ``reference line banking``,
  ``long section at v = X`` and ``long section N`` (with ``LONG_SECTION_V_RIGHT/LEFT`` or
  ``_INCREMENT``, or centred on the reference line);
* the reference line: positions by integrating the heading with the midpoint rule
  ``x_{i+1} = x_i + du cos((φ_i + φ_{i+1})/2)``; elevation
  ``z = REFERENCE_LINE_START_Z + ∫ slope du + v · banking + z_grid(u, v)``.

Missing elevation values are an error unless ``read_crg(..., missing="nearest")`` (fill from
the nearest valid value of the same cross section; OpenCRG tools have their own border
options, which are not reproduced).

Not supported (raise a clear error or are ignored, as noted): ``$ROAD_CRG_OPTS`` and
``$ROAD_CRG_MODS`` (ignored, logged); ``$ROAD_CRG_FILE`` references (error); WGS84 / map
projection data (ignored); virtual channels ``U:`` (ignored).  The binary reader follows the
specification text; it has been checked against files written here, not against files of
other tools.

:func:`read_crg` returns a :class:`CRGData`; ``.surface(spacing)`` samples it onto a
Cartesian :class:`~vehdyn.road.grid.HeightMap` (exact on the grid nodes for a straight reference
line along ``x``), ``.track(v)`` gives the long section at ``v`` as a
:class:`~vehdyn.road.grid.ProfileTrack` over ``u``.
"""

from __future__ import annotations

import dataclasses
import logging
import re
from pathlib import Path
from typing import Any

import numpy as np

from vehdyn.core.errors import ConfigError
from vehdyn.core.params import check_choice
from vehdyn.road.grid import HeightMap, ProfileTrack

__all__ = ["CRGData", "read_crg", "write_crg"]

log = logging.getLogger(__name__)

_FIELD_WIDTH = {"LRFI": 10, "LDFI": 20}
_PER_RECORD = {"LRFI": 8, "LDFI": 4}
_BINARY = {"KRBI": ">f4", "KDBI": ">f8"}  # IEEE big endian, 80-byte records
_V_AT = re.compile(r"^long section at v\s*=\s*([-+0-9.eE]+)\s*,\s*m$", re.IGNORECASE)
_V_NUM = re.compile(r"^long section\s+(\d+)\s*,\s*m$", re.IGNORECASE)


@dataclasses.dataclass(frozen=True)
class CRGData:
    """Contents of an OpenCRG file (NumPy arrays).

    ``z`` has shape ``(n_u, n_v)`` (cross sections × long sections) and holds the grid heights
    *without* reference-line slope and banking; :meth:`elevation` adds them.
    """

    u: np.ndarray
    v: np.ndarray
    z: np.ndarray
    phi: np.ndarray
    slope: np.ndarray
    banking: np.ndarray
    x_start: float
    y_start: float
    z_start: float
    comment: str = ""
    params: dict[str, float] = dataclasses.field(default_factory=dict)

    @property
    def reference_line(self) -> tuple[np.ndarray, np.ndarray]:
        """Reference-line points ``(x_i, y_i)`` [m] at the cross sections."""
        du = np.diff(self.u)
        mid = 0.5 * (self.phi[1:] + self.phi[:-1])
        x = self.x_start + np.concatenate([[0.0], np.cumsum(du * np.cos(mid))])
        y = self.y_start + np.concatenate([[0.0], np.cumsum(du * np.sin(mid))])
        return x, y

    @property
    def reference_z(self) -> np.ndarray:
        """Reference-line elevation ``z_start + ∫ slope du`` [m] (trapezoidal rule)."""
        du = np.diff(self.u)
        inc = 0.5 * (self.slope[1:] + self.slope[:-1]) * du
        return self.z_start + np.concatenate([[0.0], np.cumsum(inc)])

    def elevation(self) -> np.ndarray:
        """Full elevation ``(n_u, n_v)``: grid + reference-line elevation + ``v`` · banking."""
        return self.z + self.reference_z[:, None] + self.v[None, :] * self.banking[:, None]

    def track(self, v: float = 0.0, *, method: str = "linear") -> ProfileTrack:
        """Long section at lateral offset ``v`` [m] (linear in ``v`` between sections) over ``u``."""
        if not (self.v[0] <= v <= self.v[-1]):
            raise ConfigError(
                f"CRG track v = {v:g} m: expected within the road, {self.v[0]:g} ... {self.v[-1]:g} m"
            )
        elev = self.elevation()
        z = np.array([np.interp(v, self.v, row) for row in elev])
        du = float(self.u[1] - self.u[0])
        return ProfileTrack(s0=float(self.u[0]), ds=du, heights=z, method=method)

    def surface(
        self, spacing: float | None = None, *, mu: float = 1.0, method: str = "bilinear"
    ) -> HeightMap:
        """Sample the road onto a Cartesian :class:`HeightMap` with grid ``spacing`` [m].

        For a straight reference line along ``+x`` and the default spacing the CRG grid is used
        as it is.  Otherwise every Cartesian node is mapped to ``(u, v)`` (nearest reference
        point, then the local tangent/normal projection) and interpolated bilinearly; nodes
        outside the road take the value of the nearest road border.
        """
        straight_x = np.all(np.abs(self.phi) < 1e-12)
        du = float(self.u[1] - self.u[0])
        dv = np.diff(self.v)
        even_v = np.ptp(dv) <= 1e-9 * abs(dv.mean())
        if straight_x and even_v and (spacing is None or spacing == du == float(dv.mean())):
            return HeightMap(
                x0=self.x_start,
                y0=self.y_start + self.v[0],
                dx=du,
                dy=float(dv.mean()),
                z=self.elevation(),
                mu=mu,
                method=method,
            )
        from scipy.spatial import cKDTree

        spacing = float(spacing if spacing is not None else min(du, float(dv.min())))
        xr, yr = self.reference_line
        nx_, ny_ = -np.sin(self.phi), np.cos(self.phi)  # left normal of the reference line
        corners_x = np.concatenate([xr + nx_ * self.v[0], xr + nx_ * self.v[-1]])
        corners_y = np.concatenate([yr + ny_ * self.v[0], yr + ny_ * self.v[-1]])
        gx = np.arange(corners_x.min(), corners_x.max() + spacing, spacing)
        gy = np.arange(corners_y.min(), corners_y.max() + spacing, spacing)
        px, py = np.meshgrid(gx, gy, indexing="ij")
        _, idx = cKDTree(np.column_stack([xr, yr])).query(np.column_stack([px.ravel(), py.ravel()]))
        ddx = px.ravel() - xr[idx]
        ddy = py.ravel() - yr[idx]
        uu = self.u[idx] + ddx * np.cos(self.phi[idx]) + ddy * np.sin(self.phi[idx])
        vv = ddx * nx_[idx] + ddy * ny_[idx]
        from scipy.interpolate import RegularGridInterpolator

        interp = RegularGridInterpolator((self.u, self.v), self.elevation(), method="linear")
        uu = np.clip(uu, self.u[0], self.u[-1])
        vv = np.clip(vv, self.v[0], self.v[-1])
        z = interp(np.column_stack([uu, vv])).reshape(px.shape)
        return HeightMap.from_arrays(gx, gy, z, mu=mu, method=method)


def _header_value(text: str) -> str:
    return text.split("!", 1)[0].strip()


def read_crg(path: str | Path, *, missing: str = "error") -> CRGData:
    """Read an OpenCRG file (formats LRFI, LDFI, KRBI, KDBI; see module docstring).

    ``missing``: what to do with missing elevation values (``*...`` fields or NaN):
    ``"error"`` (default) refuses the file naming the first one; ``"nearest"`` replaces each
    by the nearest valid value of its cross section (a vehdyn choice, documented in
    ``docs/road.md``; a cross section without any valid value is still an error).
    """
    check_choice("read_crg missing", missing, ("error", "nearest"), error=ConfigError)
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"CRG file {path}: file not found")
    raw = path.read_bytes().decode("latin-1")
    lines = raw.splitlines()
    section: str | None = None
    comment: list[str] = []
    params: dict[str, float] = {}
    fmt = "KRBI"  # the OpenCRG default when no format line is given
    channels: list[str] = []
    data_start: int | None = None
    seen_kd = False
    for n, line in enumerate(lines):
        stripped = line.strip()
        if section is None and stripped.startswith("$$$$"):
            data_start = n + 1
            break
        if section is None:
            if stripped.startswith("$"):
                section = _header_value(stripped[1:]).upper()
                if section in ("ROAD_CRG_OPTS", "ROAD_CRG_MODS"):
                    log.info("%s: section $%s ignored", path, section)
                if section == "ROAD_CRG_FILE":
                    raise ConfigError(
                        f"CRG file {path}: $ROAD_CRG_FILE references are not supported"
                    )
                continue
            if stripped == "" or stripped.startswith("*"):
                continue
            if seen_kd:
                data_start = n
                break
            raise ConfigError(
                f"CRG file {path}, line {n + 1}: expected a section keyword ($CT, $ROAD_CRG, "
                f"$KD_Definition), got {stripped[:40]!r}"
            )
        # inside a section
        if stripped.startswith("$"):
            if section == "KD_DEFINITION":
                seen_kd = True
            section = None
            if stripped.startswith("$$$$"):
                data_start = n + 1
                break
            continue
        if section == "CT":
            comment.append(line)
            continue
        if stripped.startswith("*") or not _header_value(stripped):
            continue
        body = _header_value(stripped)
        if section == "ROAD_CRG":
            if "=" not in body:
                raise ConfigError(
                    f"CRG file {path}, line {n + 1}: expected 'KEY = value' in $ROAD_CRG, got {body!r}"
                )
            key, val = (p.strip() for p in body.split("=", 1))
            try:
                params[key.upper()] = float(val)
            except ValueError:
                raise ConfigError(
                    f"CRG file {path}, line {n + 1}: {key} = {val!r}: expected a number"
                ) from None
        elif section == "KD_DEFINITION":
            if body.startswith("#:"):
                fmt = body[2:].strip().upper()
            elif body.startswith("D:"):
                channels.append(body[2:].strip())
            elif body.startswith("U:"):
                continue
            else:
                raise ConfigError(
                    f"CRG file {path}, line {n + 1}: expected '#:', 'D:' or 'U:' in $KD_Definition"
                )
    if section is not None:
        raise ConfigError(f"CRG file {path}: section ${section} is not terminated by a '$' line")
    if not channels:
        raise ConfigError(f"CRG file {path}: no data channels (D: lines in $KD_Definition)")
    if fmt not in _FIELD_WIDTH and fmt not in _BINARY:
        raise ConfigError(
            f"CRG file {path}: data format {fmt} is not supported (supported: LRFI, LDFI, KRBI, KDBI)"
        )
    if "REFERENCE_LINE_INCREMENT" not in params:
        raise ConfigError(f"CRG file {path}: $ROAD_CRG must define REFERENCE_LINE_INCREMENT")
    if data_start is None:
        raise ConfigError(f"CRG file {path}: no road data found after the header")
    if fmt in _BINARY:
        values = _parse_binary(path, fmt, len(channels), params)
    else:
        values = _parse_data(path, lines[data_start:], fmt, len(channels))
    return _assemble(path, values, channels, params, "\n".join(comment).strip(), missing)


def _parse_binary(path: Path, fmt: str, n_ch: int, params: dict[str, float]) -> np.ndarray:
    """Binary road data: a stream of big-endian numbers after the ``$$$$`` line, NaN-padded."""
    raw = path.read_bytes()
    mark = raw.find(b"\n$$$$")
    end = raw.find(b"\n", mark + 1) if mark >= 0 else -1
    if end < 0:
        raise ConfigError(f"CRG file {path}: binary data must follow a '$$$$' line")
    dtype = np.dtype(_BINARY[fmt])
    data = raw[end + 1 :]
    n_val = len(data) // dtype.itemsize
    flat = np.frombuffer(data[: n_val * dtype.itemsize], dtype=dtype).astype(float)
    if "REFERENCE_LINE_END_U" in params:
        n_rows = (
            round(
                (params["REFERENCE_LINE_END_U"] - params.get("REFERENCE_LINE_START_U", 0.0))
                / params["REFERENCE_LINE_INCREMENT"]
            )
            + 1
        )
    else:
        n_rows = n_val // n_ch
        while n_rows > 0 and np.all(np.isnan(flat[(n_rows - 1) * n_ch : n_rows * n_ch])):
            n_rows -= 1  # rows of record padding
    if n_rows < 2 or n_rows * n_ch > n_val:
        raise ConfigError(
            f"CRG file {path}: {n_val} binary values do not hold {max(n_rows, 2)} cross sections "
            f"of {n_ch} channels ({fmt})"
        )
    if not np.all(np.isnan(flat[n_rows * n_ch :])):
        raise ConfigError(
            f"CRG file {path}: {n_val - n_rows * n_ch} values after the last cross section are "
            "not NaN padding"
        )
    return flat[: n_rows * n_ch].reshape(n_rows, n_ch)


def _parse_data(path: Path, lines: list[str], fmt: str, n_ch: int) -> np.ndarray:
    width = _FIELD_WIDTH[fmt]
    per = _PER_RECORD[fmt]
    recs = [ln.rstrip("\r\n") for ln in lines if ln.strip()]
    per_row = -(-n_ch // per)
    if len(recs) % per_row:
        raise ConfigError(
            f"CRG file {path}: {len(recs)} data records is not a multiple of {per_row} "
            f"(records per row for {n_ch} channels in {fmt})"
        )
    rows = []
    for r in range(0, len(recs), per_row):
        row: list[float] = []
        for k in range(per_row):
            rec = recs[r + k]
            n_here = min(per, n_ch - k * per)
            for f in range(n_here):
                field = rec[f * width : (f + 1) * width].strip()
                if field.startswith("*"):
                    row.append(np.nan)
                    continue
                try:
                    row.append(float(field))
                except ValueError:
                    raise ConfigError(
                        f"CRG file {path}: data row {r // per_row + 1}, channel {k * per + f + 1}: "
                        f"{field!r} is not a number ({fmt}: {width}-character fields)"
                    ) from None
        rows.append(row)
    if len(rows) < 2:
        raise ConfigError(f"CRG file {path}: expected at least 2 cross sections, got {len(rows)}")
    return np.array(rows, float)


def _fill_nearest(path: Path, z: np.ndarray, v: np.ndarray) -> np.ndarray:
    z = z.copy()
    for i, row in enumerate(z):
        ok = np.isfinite(row)
        if not ok.any():
            raise ConfigError(f"CRG file {path}: cross section {i + 1} has no valid elevation")
        if not ok.all():
            idx = np.flatnonzero(ok)
            near = idx[np.argmin(np.abs(v[:, None] - v[idx][None, :]), axis=1)]
            z[i] = row[near]
    return z


def _assemble(
    path: Path,
    values: np.ndarray,
    channels: list[str],
    params: dict[str, float],
    comment: str,
    missing: str = "error",
) -> CRGData:
    n_u = values.shape[0]
    phi = slope = banking = None
    v_at: list[tuple[int, float]] = []
    v_num: list[tuple[int, int]] = []
    for c, name in enumerate(channels):
        key = name.lower().replace("  ", " ")
        if key.startswith("reference line phi"):
            phi = values[:, c]
        elif key.startswith("reference line slope"):
            slope = values[:, c]
        elif key.startswith("reference line banking"):
            banking = values[:, c]
        elif m := _V_AT.match(name):
            v_at.append((c, float(m.group(1))))
        elif m := _V_NUM.match(name):
            v_num.append((c, int(m.group(1))))
        else:
            log.info("%s: channel %r ignored", path, name)
    if v_at and v_num:
        raise ConfigError(f"CRG file {path}: mixes 'long section at v =' and 'long section N'")
    if v_at:
        cols = [c for c, _ in v_at]
        v = np.array([val for _, val in v_at])
    elif v_num:
        cols = [c for c, _ in v_num]
        n_v = len(cols)
        inc = params.get("LONG_SECTION_V_INCREMENT")
        right = params.get("LONG_SECTION_V_RIGHT")
        left = params.get("LONG_SECTION_V_LEFT")
        if right is not None and left is not None:
            v = np.linspace(right, left, n_v)
        elif inc is not None:
            start = (
                right
                if right is not None
                else (-0.5 * inc * (n_v - 1) if left is None else left - inc * (n_v - 1))
            )
            v = start + inc * np.arange(n_v)
        else:
            raise ConfigError(
                f"CRG file {path}: 'long section N' channels need LONG_SECTION_V_INCREMENT or "
                "LONG_SECTION_V_RIGHT/LEFT"
            )
    else:
        raise ConfigError(f"CRG file {path}: no elevation channels ('D:long section ...')")
    order = np.argsort(v)
    v = v[order]
    z = values[:, np.asarray(cols)[order]]
    if len(v) < 2 or np.any(np.diff(v) <= 0):
        raise ConfigError(f"CRG file {path}: expected at least 2 long sections at distinct v")
    if missing == "nearest":
        z = _fill_nearest(path, z, v)
    bad = np.argwhere(~np.isfinite(z))
    if bad.size:
        i, j = bad[0]
        raise ConfigError(
            f"CRG file {path}: {len(bad)} missing elevation values (first at cross section "
            f"{i + 1}, v = {v[j]:g} m); read with missing='nearest' to fill them"
        )
    du = params["REFERENCE_LINE_INCREMENT"]
    if not du > 0:
        raise ConfigError(f"CRG file {path}: REFERENCE_LINE_INCREMENT = {du:g}: expected > 0")
    u0 = params.get("REFERENCE_LINE_START_U", 0.0)
    u = u0 + du * np.arange(n_u)
    if "REFERENCE_LINE_END_U" in params and abs(
        params["REFERENCE_LINE_END_U"] - u[-1]
    ) > 1e-6 * max(1.0, abs(u[-1])):
        raise ConfigError(
            f"CRG file {path}: REFERENCE_LINE_END_U = {params['REFERENCE_LINE_END_U']:g} does not "
            f"match {n_u} cross sections at increment {du:g} from {u0:g} (end {u[-1]:g})"
        )
    phi0 = params.get("REFERENCE_LINE_START_PHI", 0.0) + params.get(
        "REFERENCE_LINE_OFFSET_PHI", 0.0
    )
    phi = np.full(n_u, phi0) if phi is None else phi + params.get("REFERENCE_LINE_OFFSET_PHI", 0.0)
    for name, arr in (("phi", phi), ("slope", slope), ("banking", banking)):
        if arr is not None and not np.all(np.isfinite(arr)):
            raise ConfigError(f"CRG file {path}: reference line {name} has missing values")
    return CRGData(
        u=u,
        v=v,
        z=z,
        phi=phi,
        slope=np.zeros(n_u) if slope is None else slope,
        banking=np.zeros(n_u) if banking is None else banking,
        x_start=params.get("REFERENCE_LINE_START_X", 0.0)
        + params.get("REFERENCE_LINE_OFFSET_X", 0.0),
        y_start=params.get("REFERENCE_LINE_START_Y", 0.0)
        + params.get("REFERENCE_LINE_OFFSET_Y", 0.0),
        z_start=params.get("REFERENCE_LINE_START_Z", 0.0)
        + params.get("REFERENCE_LINE_OFFSET_Z", 0.0),
        comment=comment,
        params=params,
    )


def _fmt_field(x: float, width: int) -> str:
    """Right-aligned number with as many significant digits as fit ``width`` characters.

    Fields may touch (``0.0000000-0.0111111``): the reader splits by width, not by blanks.
    """
    if not np.isfinite(x):
        return "*missing*".rjust(width)
    for digits in range(width - 2, 0, -1):
        text = f"{x:.{digits}g}"
        if len(text) <= width:
            return text.rjust(width)
    raise ConfigError(
        f"CRG writer: {x!r} does not fit a {width}-character field"
    )  # pragma: no cover


def write_crg(
    path: str | Path,
    u0: float,
    du: float,
    v: Any,
    z: Any,
    *,
    phi: Any = None,
    slope: Any = None,
    banking: Any = None,
    x_start: float = 0.0,
    y_start: float = 0.0,
    z_start: float = 0.0,
    comment: str = "written by vehdyn",
    fmt: str = "LDFI",
) -> Path:
    """Write an OpenCRG file: ``fmt`` ``"LDFI"`` (20-character doubles), ``"LRFI"`` (10
    characters), or binary ``"KDBI"`` / ``"KRBI"`` (big-endian double / single precision).

    ``z`` has shape ``(n_u, len(v))``; ``phi``, ``slope``, ``banking`` (shape ``(n_u,)``) are
    written as reference-line channels when given.
    """
    path = Path(path)
    fmt = fmt.upper()
    if fmt not in _FIELD_WIDTH and fmt not in _BINARY:
        raise ConfigError(f"CRG writer format {fmt!r}: expected 'LDFI', 'LRFI', 'KDBI' or 'KRBI'")
    v = np.asarray(v, float)
    z = np.asarray(z, float)
    n_u = z.shape[0]
    cols: list[np.ndarray] = []
    names: list[str] = []
    for name, arr in (
        ("reference line phi,rad", phi),
        ("reference line slope,m/m", slope),
        ("reference line banking,m/m", banking),
    ):
        if arr is not None:
            cols.append(np.asarray(arr, float).reshape(n_u))
            names.append(name)
    for j, vj in enumerate(v):
        cols.append(z[:, j])
        names.append(f"long section at v = {vj:.6f},m")
    data = np.column_stack(cols)
    out = ["$CT", *comment.splitlines(), "$", "$ROAD_CRG"]
    out += [
        f"REFERENCE_LINE_START_U = {u0!r}",
        f"REFERENCE_LINE_END_U = {u0 + du * (n_u - 1)!r}",
        f"REFERENCE_LINE_INCREMENT = {du!r}",
        f"REFERENCE_LINE_START_X = {x_start!r}",
        f"REFERENCE_LINE_START_Y = {y_start!r}",
        f"REFERENCE_LINE_START_Z = {z_start!r}",
        "$",
        "$KD_Definition",
        f"#:{fmt}",
        *[f"D:{n}" for n in names],
        "$",
        "$" * 20,
    ]
    header = ("\n".join(out) + "\n").encode("latin-1")
    if fmt in _BINARY:
        dtype = np.dtype(_BINARY[fmt])
        flat = data.astype(dtype).ravel()
        per_rec = 80 // dtype.itemsize
        pad = (-flat.size) % per_rec
        flat = np.concatenate([flat, np.full(pad, np.nan)]).astype(dtype)  # big endian
        path.write_bytes(header + flat.tobytes())
        return path
    width, per = _FIELD_WIDTH[fmt], _PER_RECORD[fmt]
    rows = []
    for row in data:
        for k in range(0, row.size, per):
            rows.append("".join(_fmt_field(x, width) for x in row[k : k + per]))
    path.write_bytes(header + ("\n".join(rows) + "\n").encode("latin-1"))
    return path
