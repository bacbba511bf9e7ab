"""Interactive HTML report of a :class:`~vehdyn.SimResult` (plotly, the ``report`` extra).

One self-contained file that works offline (plotly.js is inlined, no network request):

* **time histories**, one panel per channel on one shared time axis (zooming one zooms all),
  with a **time cursor**: hover a panel, drag the slider, use the arrow keys or press *play*;
* a **cursor read-out** of every channel at the cursor time;
* the **metrics table** (what the caller passes, e.g. a manoeuvre's ISO metrics) and a channel
  summary (final, min, max, RMS);
* the **road** when one is given (height map under the plan view for a road surface, the profile
  along the path for a 1-D track);
* a **plan view** (or a side view for pitch-plane models) of the vehicle that follows the cursor,
  and a simple **3-D view** when the result carries a 3-D pose.

The vehicle pose comes from the result's channels (:func:`find_poses`): planar positions and yaw
angle (``x_F, y_F, gamma`` of the vehicle-trailer model), the pitch-plane chassis
(``x_A, z_A, beta_A``), a 3-D pose (``x, y, z, phi, theta, psi``), or, for single-track models,
dead reckoning of the yaw rate and side-slip angle at the forward speed ``speed`` (a parameter of
those models, not a channel): ``psi = ∫ r dt``, ``X = ∫ v cos(psi + beta) dt``,
``Y = ∫ v sin(psi + beta) dt`` (trapezoidal rule on the saved grid).  The outline drawn is a
rectangle of the body's length and width (``geometry``; drawing only).
"""

from __future__ import annotations

import dataclasses
import html
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from vehdyn.core.errors import ConfigError
from vehdyn.core.result import SimResult
from vehdyn.io.optional import require
from vehdyn.io.paths import check_writable_file

__all__ = [
    "Body",
    "find_poses",
    "manoeuvre_report_html",
    "report_html",
    "write_manoeuvre_report",
    "write_report",
]


@dataclasses.dataclass(frozen=True)
class Body:
    """A rigid outline drawn at a pose that changes with the cursor.

    Parameters
    ----------
    name
        Legend label.
    view
        ``"plan"`` (x-y, seen from above), ``"side"`` (x-z) or ``"3d"``.
    x, y
        Reference point in the view's plane [m], shape ``(n_t,)`` (``y`` is ``z`` in a side view).
    angle
        Rotation of the outline in the view's plane [rad] (counter-clockwise as drawn).
    rear, front
        Distance from the reference point to the rear (negative) and front end [m].
    width
        Width (plan view) or height (side view) of the outline [m].
    z, roll, pitch
        3-D views only: height [m], roll and pitch angles [rad] (ISO 8855, yaw-pitch-roll).
    """

    name: str
    view: str
    x: np.ndarray
    y: np.ndarray
    angle: np.ndarray
    rear: float
    front: float
    width: float
    z: np.ndarray | None = None
    roll: np.ndarray | None = None
    pitch: np.ndarray | None = None

    def as_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "name": self.name,
            "view": self.view,
            "rear": self.rear,
            "front": self.front,
            "width": self.width,
        }
        for k in ("x", "y", "angle", "z", "roll", "pitch"):
            v = getattr(self, k)
            if v is not None:
                d[k] = np.asarray(v, dtype=float).tolist()
        return d


def _cumtrapz(t: np.ndarray, f: np.ndarray) -> np.ndarray:
    out = np.zeros_like(f)
    out[1:] = np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(t))
    return out


def find_poses(
    res: SimResult,
    *,
    variant: int = 0,
    speed: float | None = None,
    geometry: Mapping[str, float] | None = None,
) -> list[Body]:
    """The bodies to animate for ``res`` (see module docstring); ``[]`` when none is known.

    Parameters
    ----------
    res
        The result (for a batch, run ``variant`` is used).
    speed
        Forward speed [m/s] for the dead reckoning of single-track models (``v`` of their
        parameters); without it those models get no plan view.
    geometry
        ``length`` [m], ``width`` [m] and, where known, ``wheelbase`` [m] of the outline;
        default a 4.5 m x 1.8 m car (drawing only).
    """
    r = res.variant(variant) if res.is_batch else res
    return _poses(set(r.channel_names), r.__getitem__, np.asarray(r.t, float), speed, geometry)


def _poses(
    everything: set[str],
    get: Any,
    t: np.ndarray,
    speed: float | None,
    geometry: Mapping[str, float] | None,
) -> list[Body]:
    """:func:`find_poses` on channels ``everything`` read by ``get(name)`` at the times ``t``."""
    # a composition namespaces its blocks' signals ("vehicle.x_A"): look in every namespace,
    # the outermost first
    prefixes = sorted({n.rsplit(".", 1)[0] + "." for n in everything if "." in n}, key=len)
    for prefix in ["", *prefixes]:
        local = {n[len(prefix) :] for n in everything if n.startswith(prefix)}
        bodies = _detect(lambda n, pre=prefix: get(pre + n), t, local, speed, geometry)
        if bodies:
            return bodies
    return []


def _detect(
    get: Any,
    t: np.ndarray,
    names: set[str],
    speed: float | None,
    geometry: Mapping[str, float] | None,
) -> list[Body]:
    """:func:`find_poses` within one namespace (``names`` and ``get`` without its prefix)."""
    g = {"length": 4.5, "width": 1.8, **(geometry or {})}

    def ch(n: str) -> np.ndarray:
        return np.asarray(get(n), dtype=float)

    half = 0.5 * g["length"]
    bodies: list[Body] = []
    # 3-D pose: Cardan angles named phi/theta (rigid-body models) or roll/pitch (the vehicle)
    angles = next(
        (a for a in (("phi", "theta"), ("roll", "pitch")) if {"x", "y", "z", *a, "psi"} <= names),
        None,
    )
    if angles is not None:
        x, y, psi = ch("x"), ch("y"), ch("psi")
        bodies.append(Body("vehicle", "plan", x, y, psi, -half, half, g["width"]))
        bodies.append(
            Body(
                "vehicle",
                "3d",
                x,
                y,
                psi,
                -half,
                half,
                g["width"],
                z=ch("z"),
                roll=ch(angles[0]),
                pitch=ch(angles[1]),
            )
        )
    elif {"x", "y", "psi"} <= names:
        bodies.append(Body("vehicle", "plan", ch("x"), ch("y"), ch("psi"), -half, half, g["width"]))
    elif {"x_F", "y_F", "gamma"} <= names:
        # vehicle-trailer model: reference is the rear-axle centre, front axle a ahead
        wb = g.get("wheelbase", 0.6 * g["length"])
        over = 0.5 * (g["length"] - wb)
        bodies.append(
            Body("vehicle", "plan", ch("x_F"), ch("y_F"), ch("gamma"), -over, wb + over, g["width"])
        )
        if {"x_3", "y_3", "gamma_3", "x_K", "y_K"} <= names:
            drawbar = float(np.hypot(*(ch("x_K") - ch("x_3"), ch("y_K") - ch("y_3")))[0])
            bodies.append(
                Body(
                    "trailer",
                    "plan",
                    ch("x_3"),
                    ch("y_3"),
                    ch("gamma_3"),
                    -1.0,
                    drawbar,
                    g["width"],
                )
            )
    elif {"x_A", "z_A", "beta_A"} <= names:
        # pitch plane: x forward, z up; a positive pitch (ISO 8855, about y to the left) turns
        # the nose down, i.e. clockwise as drawn in the x-z plane
        bodies.append(
            Body("chassis", "side", ch("x_A"), ch("z_A"), -ch("beta_A"), -half, half, 0.6)
        )
    elif speed is not None and ({"r", "v_y"} <= names or {"omega", "beta"} <= names):
        yaw_rate = ch("r") if "r" in names else ch("omega")
        beta = ch("beta") if "beta" in names else np.arctan2(ch("v_y"), speed)
        psi = _cumtrapz(t, yaw_rate)
        course = psi + beta
        x = _cumtrapz(t, speed * np.cos(course))
        y = _cumtrapz(t, speed * np.sin(course))
        bodies.append(Body("vehicle", "plan", x, y, psi, -half, half, g["width"]))
    return bodies


def _road_json(road: Any, bodies: list[Body]) -> dict[str, Any] | None:
    """Road data for the page: a height map around the path, or a track profile."""
    if road is None:
        return None
    from vehdyn.road.base import RoadSurface, Track

    plan = [b for b in bodies if b.view == "plan"]
    if isinstance(road, RoadSurface) and plan:
        xs = np.concatenate([b.x for b in plan])
        ys = np.concatenate([b.y for b in plan])
        pad = 5.0
        gx = np.linspace(xs.min() - pad, xs.max() + pad, 120)
        gy = np.linspace(ys.min() - pad, ys.max() + pad, 60)
        z = np.asarray(road.height(gx[None, :], gy[:, None]), dtype=float)
        return {"kind": "surface", "x": gx.tolist(), "y": gy.tolist(), "z": z.tolist()}
    if isinstance(road, Track):
        if plan:
            b = plan[0]
            s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(b.x), np.diff(b.y)))])
        else:
            side = [b for b in bodies if b.view == "side"]
            s = side[0].x if side else np.linspace(0.0, 100.0, 400)
        s = np.linspace(float(np.min(s)) - 5.0, float(np.max(s)) + 5.0, 600)
        return {"kind": "track", "s": s.tolist(), "z": np.asarray(road.z(s), float).tolist()}
    raise ConfigError(
        f"report: road of type {type(road).__name__}: expected a vehdyn RoadSurface or Track"
    )


def _summary(res: SimResult, channels: Sequence[str]) -> list[list[str]]:
    units = res.units
    rows = []
    for n in channels:
        v = np.asarray(res[n], dtype=float)
        rows.append(
            [
                n,
                units.get(n, ""),
                f"{v[..., -1].ravel()[0]:.6g}",
                f"{np.nanmin(v):.6g}",
                f"{np.nanmax(v):.6g}",
                f"{np.sqrt(np.nanmean(v**2)):.6g}",
            ]
        )
    return rows


def _metrics_rows(metrics: Mapping[str, Any] | None) -> list[list[str]]:
    rows = []
    for name, value in (metrics or {}).items():
        if isinstance(value, tuple | list) and len(value) == 2:
            val, unit = value
        else:
            val, unit = value, ""
        rows.append([str(name), f"{val:.6g}" if isinstance(val, float | int) else str(val), unit])
    return rows


def report_html(
    res: SimResult,
    *,
    title: str | None = None,
    channels: Sequence[str] | None = None,
    metrics: Mapping[str, Any] | None = None,
    road: Any = None,
    speed: float | None = None,
    geometry: Mapping[str, float] | None = None,
    variant: int = 0,
    max_variants: int = 10,
) -> str:
    """The report page as a string (see module docstring and :func:`write_report`)."""
    require("plotly.offline", "report")
    from vehdyn.io.results import flat_channels

    if channels:
        names = list(channels)
    else:
        names = [s.name for lay in (res.states, res.outputs) for s in lay.signals][:16]
    columns = {c[0]: c for lay in (res.states, res.inputs, res.outputs) for c in flat_channels(lay)}
    bodies = find_poses(res, variant=variant, speed=speed, geometry=geometry)
    t = np.asarray(res.t, dtype=float)
    panels = []
    flat_names: list[str] = []
    for n in names:
        res[n]
        entries = [n] if n in columns else [c for c in columns if c.startswith(n + "[")]
        structured = entries != [n]
        traces = []
        for col in entries:
            v = np.asarray(res[col], dtype=float).reshape(-1, t.size)
            order = [variant] + [i for i in range(v.shape[0]) if i != variant]
            keep = order[:1] if structured else order[:max_variants]
            traces.append({"label": col, "values": [_clean(v[i]) for i in keep]})
        flat_names += entries
        panels.append({"name": n, "unit": columns[entries[0]][1], "traces": traces})
    data = {
        "title": title or res.model_name,
        "model": res.model_name,
        "t": t.tolist(),
        "panels": panels,
        "n_variants": int(np.prod(res.batch_shape)) if res.is_batch else 1,
        "variant": variant,
        "bodies": [b.as_json() for b in bodies],
        "road": _road_json(road, bodies),
        "metrics": _metrics_rows(metrics),
        "summary": _summary(res.variant(variant) if res.is_batch else res, flat_names),
        "info": (
            f"model {res.model_name}, method {res.method}, dt = {res.dt:g} s, "
            f"{t.size} samples, t = {t[0]:g} … {t[-1]:g} s"
        ),
    }
    return _page(data)


def _page(data: Mapping[str, Any]) -> str:
    """The self-contained page for the payload ``data`` (keys as built by :func:`report_html`)."""
    po = require("plotly.offline", "report")
    payload = json.dumps(data, allow_nan=False).replace("</", "<\\/")
    return _TEMPLATE.format(
        title=html.escape(data["title"]),
        plotlyjs=po.get_plotlyjs(),
        payload=payload,
        script=_SCRIPT,
    )


def _clean(v: np.ndarray) -> list[float | None]:
    """Values for JSON: non-finite samples (a failed run) become gaps (``null``)."""
    return [float(a) if np.isfinite(a) else None for a in v]


def write_report(
    res: SimResult, path: str | Path, *, overwrite: bool = False, **options: Any
) -> Path:
    """Write the report of ``res`` to ``path`` (``.html``); returns the path.

    Parameters
    ----------
    res
        A single run or a batch (histories overlay up to ``max_variants`` runs; the animation
        shows run ``variant``).
    path
        Output file; an existing file is replaced only with ``overwrite=True``.
    **options
        ``title``, ``channels`` (default: states and outputs, at most 16), ``metrics``
        (mapping name -> value or ``(value, unit)``), ``road`` (a ``RoadSurface`` or ``Track``),
        ``speed`` [m/s] and ``geometry`` for :func:`find_poses`, ``variant``, ``max_variants``.
    """
    path = Path(path)
    check_writable_file(path, overwrite=overwrite)
    return _write_page(path, report_html(res, **options))


_MANOEUVRE_CHANNELS = (
    "delta_sw", "delta", "v", "a_x", "a_y", "yaw_rate", "beta", "roll", "y", "F_z",
)  # fmt: skip
"""Default panels of a manoeuvre report, in this order, where the runs have them."""


def manoeuvre_report_html(
    result: Any,
    *,
    run: str | None = None,
    channels: Sequence[str] | None = None,
    road: Any = None,
    geometry: Mapping[str, float] | None = None,
    max_variants: int = 10,
) -> str:
    """The report page of a :class:`~vehdyn.manoeuvres.result.ManoeuvreResult`.

    The run ``run`` (default: the first) is shown and animated; the other runs of the same
    length (a speed or amplitude series) are overlaid in the time histories, at most
    ``max_variants`` in all.  The metrics table holds the manoeuvre's characteristic values and
    its verdict; channels and units are the standard ones of :mod:`vehdyn.manoeuvres.vehicle`.
    """
    from vehdyn.core.signals import CORNERS
    from vehdyn.manoeuvres.vehicle import STANDARD_UNITS

    require("plotly.offline", "report")
    labels = list(result.runs)
    if not labels:
        raise ConfigError(f"report of manoeuvre {result.name!r}: it has no runs")
    label = labels[0] if run is None else run
    if label not in result.runs:
        raise ConfigError(
            f"report: run {label!r} not in manoeuvre {result.name!r}; runs: {', '.join(labels)}"
        )
    main = result.runs[label]
    t = np.asarray(main["t"], dtype=float)
    same = [label] + [k for k in labels if k != label and np.shape(result.runs[k]["t"]) == t.shape]
    same = same[:max_variants]
    names = list(channels) if channels else [c for c in _MANOEUVRE_CHANNELS if c in main]
    missing = [n for n in names if n not in main]
    if missing:
        raise ConfigError(
            f"report: channel {missing[0]!r} not in run {label!r}; channels: {', '.join(main)}"
        )
    panels, summary = [], []
    for n in names:
        a = np.asarray(main[n], dtype=float)
        unit = STANDARD_UNITS.get(n, "")
        if a.ndim == 2:
            cols = CORNERS if a.shape[1] == len(CORNERS) else tuple(map(str, range(a.shape[1])))
            traces = [
                {"label": f"{n}[{c}]", "values": [_clean(a[:, j])]} for j, c in enumerate(cols)
            ]
            series = [(f"{n}[{c}]", a[:, j]) for j, c in enumerate(cols)]
        else:
            values = [_clean(np.asarray(result.runs[k][n], dtype=float)) for k in same]
            traces = [{"label": n, "values": values}]
            series = [(n, a)]
        panels.append({"name": n, "unit": unit, "traces": traces})
        for col, v in series:
            summary.append(
                [col, unit, f"{v[-1]:.6g}", f"{np.nanmin(v):.6g}", f"{np.nanmax(v):.6g}",
                 f"{np.sqrt(np.nanmean(v**2)):.6g}"]
            )  # fmt: skip
    bodies = _poses(set(main), main.__getitem__, t, None, geometry)
    metrics: dict[str, Any] = {}
    if result.passed is not None:
        metrics["verdict"] = "passed" if result.passed else "failed"
    for k, v in result.metrics.items():
        if isinstance(v, bool | str):
            metrics[k] = str(v)
        elif isinstance(v, int | float | np.floating | np.integer) and np.isfinite(v):
            metrics[k] = float(v)
    data = {
        "title": f"{result.name}: {result.vehicle}",
        "model": result.vehicle,
        "t": t.tolist(),
        "panels": panels,
        "n_variants": len(same),
        "variant": 0,
        "bodies": [b.as_json() for b in bodies],
        "road": _road_json(road, bodies),
        "metrics": _metrics_rows(metrics),
        "summary": summary,
        "info": (
            f"manoeuvre {result.name}, vehicle {result.vehicle}, run {label!r} "
            f"({len(same)} of {len(labels)} runs overlaid), {t.size} samples, "
            f"t = {t[0]:g} … {t[-1]:g} s"
        ),
    }
    return _page(data)


def write_manoeuvre_report(
    result: Any, path: str | Path, *, overwrite: bool = False, **options: Any
) -> Path:
    """Write :func:`manoeuvre_report_html` of ``result`` to ``path`` (``.html``)."""
    path = Path(path)
    check_writable_file(path, overwrite=overwrite)
    return _write_page(path, manoeuvre_report_html(result, **options))


def _write_page(path: Path, page: str) -> Path:
    """Write ``page`` to ``path`` through a ``.part`` file (never a half-written report)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".part")
    tmp.write_text(page, encoding="utf-8")
    tmp.replace(path)
    return path


_TEMPLATE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title} – vehdyn report</title>
<style>
body {{ font-family: system-ui, sans-serif; margin: 0 1.2em; color: #222; }}
h1 {{ font-size: 1.3em; margin: .6em 0 .1em; }} h2 {{ font-size: 1.05em; margin: .8em 0 .3em; }}
#info {{ color: #666; font-size: .85em; }}
#controls {{ position: sticky; top: 0; background: #fff; padding: .4em 0; z-index: 5;
  display: flex; gap: .8em; align-items: center; border-bottom: 1px solid #ddd; }}
#cursor {{ flex: 1; }} #tlabel {{ font-variant-numeric: tabular-nums; min-width: 9em; }}
#grid {{ display: grid; grid-template-columns: minmax(0, 3fr) minmax(0, 2fr); gap: 1em; }}
table {{ border-collapse: collapse; font-size: .85em; }}
td, th {{ padding: .15em .6em; border-bottom: 1px solid #eee; text-align: right; }}
td:first-child, th:first-child {{ text-align: left; }}
.note {{ color: #888; font-size: .85em; }}
</style>
<script>{plotlyjs}</script>
</head><body>
<h1 id="title"></h1><div id="info"></div>
<div id="controls"><button id="play" type="button">play</button>
<input id="cursor" type="range" min="0" value="0" step="1" aria-label="time cursor">
<span id="tlabel"></span></div>
<div id="grid">
<div><h2>Time histories</h2><div id="histories"></div></div>
<div><h2 id="viewtitle">Vehicle</h2><div id="view"></div><div id="view3d"></div>
<h2>At the cursor</h2><table id="readout"></table>
<h2>Metrics</h2><table id="metrics"></table>
<h2>Channel summary</h2><table id="summary"></table>
<div id="roadbox"><h2>Road</h2><div id="road"></div></div></div>
</div>
<script type="application/json" id="vehdyn-data">{payload}</script>
<script>{script}</script>
</body></html>
"""

_SCRIPT = r"""
"use strict";
const D = JSON.parse(document.getElementById("vehdyn-data").textContent);
const t = D.t, n = t.length;
const $ = (id) => document.getElementById(id);
const CONFIG = {responsive: true, displaylogo: false};
const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];
$("title").textContent = D.title;
$("info").textContent = D.info + (D.n_variants > 1 ?
  `; batch of ${D.n_variants} runs (animation: run ${D.variant})` : "");

function table(el, head, rows) {
  const esc = (s) => String(s).replace(/[&<>]/g, (c) => ({"&": "&amp;", "<": "&lt;", ">": "&gt;"}[c]));
  el.innerHTML = "<tr>" + head.map((h) => `<th>${esc(h)}</th>`).join("") + "</tr>" +
    rows.map((r) => "<tr>" + r.map((c) => `<td>${esc(c)}</td>`).join("") + "</tr>").join("");
}
table($("summary"), ["channel", "unit", "final", "min", "max", "RMS"], D.summary);
if (D.metrics.length) table($("metrics"), ["metric", "value", "unit"], D.metrics);
else $("metrics").outerHTML = '<p class="note">no metrics given for this result</p>';

// ---- time histories: one panel per channel, one shared x axis (zoom one = zoom all)
const nc = D.panels.length, gap = 0.02, h = (1 - gap * (nc - 1)) / nc;
const traces = [], layout = {height: Math.max(260, 150 * nc), margin: {l: 70, r: 10, t: 10, b: 40},
  showlegend: false, hovermode: "x", xaxis: {title: {text: "t [s]"}, anchor: "y" + (nc > 1 ? nc : "")},
  shapes: [{type: "line", xref: "x", yref: "paper", x0: t[0], x1: t[0], y0: 0, y1: 1,
            line: {color: "#444", width: 1.5, dash: "dot"}}]};
const channels = [];   // one per trace of variant 0: label, unit, values (cursor read-out)
D.panels.forEach((c, k) => {
  const ax = k === 0 ? "" : String(k + 1);
  const top = 1 - k * (h + gap);
  layout["yaxis" + ax] = {domain: [top - h, top], title: {text: `${c.name} [${c.unit}]`, font: {size: 11}},
    anchor: "x", zeroline: false};
  const many = c.traces.length > 1;
  c.traces.forEach((tr, m) => {
    channels.push({name: tr.label, unit: c.unit, values: tr.values[0]});
    tr.values.forEach((v, j) => traces.push({x: t, y: v, type: "scatter", mode: "lines", name: tr.label,
      yaxis: "y" + ax, line: {width: j === 0 ? 1.8 : 0.8,
        color: j > 0 ? "#aaa" : (many ? COLORS[m % COLORS.length] : COLORS[0])},
      hovertemplate: `${tr.label} = %{y:.5g} ${c.unit}<extra></extra>`}));
  });
});
const H = $("histories");
Plotly.newPlot(H, traces, layout, CONFIG);

// ---- vehicle views
function outline(b, i) {   // rectangle + nose mark in the view plane
  const c = Math.cos(b.angle[i]), s = Math.sin(b.angle[i]), w = b.width / 2;
  const pts = [[b.rear, -w], [b.front, -w], [b.front + 0.3 * w, 0], [b.front, w], [b.rear, w], [b.rear, -w]];
  return {x: pts.map(([u, v]) => b.x[i] + c * u - s * v), y: pts.map(([u, v]) => b.y[i] + s * u + c * v)};
}
function box3d(b, i) {    // 8 corners of the body box, R = Rz(psi) Ry(theta) Rx(phi), ISO 8855
  const [cf, sf] = [Math.cos(b.roll[i]), Math.sin(b.roll[i])];
  const [ct, st] = [Math.cos(b.pitch[i]), Math.sin(b.pitch[i])];
  const [cp, sp] = [Math.cos(b.angle[i]), Math.sin(b.angle[i])];
  const R = [[cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
             [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
             [-st, ct * sf, ct * cf]];
  const w = b.width / 2, hh = 0.7, X = [], Y = [], Z = [];
  for (const u of [b.rear, b.front]) for (const v of [-w, w]) for (const q of [-hh / 2, hh / 2]) {
    X.push(b.x[i] + R[0][0] * u + R[0][1] * v + R[0][2] * q);
    Y.push(b.y[i] + R[1][0] * u + R[1][1] * v + R[1][2] * q);
    Z.push(b.z[i] + R[2][0] * u + R[2][1] * v + R[2][2] * q);
  }
  return {x: X, y: Y, z: Z};
}
const views = {};
const plane = D.bodies.filter((b) => b.view !== "3d");
if (plane.length) {
  const side = plane[0].view === "side";
  $("viewtitle").textContent = side ? "Side view (x-z)" : "Plan view (x-y, from above)";
  const vt = [];
  if (D.road && D.road.kind === "surface" && !side)
    vt.push({type: "heatmap", x: D.road.x, y: D.road.y, z: D.road.z, colorscale: "Greys", opacity: 0.6,
             colorbar: {title: {text: "road z [m]"}, len: 0.6}, hoverinfo: "skip"});
  plane.forEach((b, k) => vt.push({x: b.x, y: b.y, mode: "lines", type: "scatter",
    name: `${b.name} path`, line: {color: COLORS[k + 2], width: 1, dash: "dot"}}));
  const first = vt.length;
  plane.forEach((b, k) => { const o = outline(b, 0);
    vt.push({x: o.x, y: o.y, mode: "lines", type: "scatter", fill: "toself", name: b.name,
             line: {color: COLORS[k], width: 2}}); });
  Plotly.newPlot($("view"), vt, {height: 380, margin: {l: 50, r: 10, t: 10, b: 40},
    xaxis: {title: {text: "x [m]"}}, yaxis: {title: {text: side ? "z [m]" : "y [m]"},
    scaleanchor: "x", scaleratio: 1}, legend: {orientation: "h", y: 1.02, yanchor: "bottom"}}, CONFIG);
  views.plane = {bodies: plane, first};
} else {
  $("view").innerHTML = '<p class="note">no vehicle pose in this result (no position and yaw ' +
    'channels; single-track results need the forward speed: vehdyn report --speed V)</p>';
}
const solid = D.bodies.filter((b) => b.view === "3d");
if (solid.length) {
  const b = solid[0], c = box3d(b, 0);
  Plotly.newPlot($("view3d"), [
    {type: "mesh3d", x: c.x, y: c.y, z: c.z, alphahull: 0, opacity: 0.7, color: COLORS[0], name: b.name},
    {type: "scatter3d", mode: "lines", x: b.x, y: b.y, z: b.z, line: {color: COLORS[2]}, name: "path"}],
    {height: 380, margin: {l: 0, r: 0, t: 0, b: 0}, scene: {aspectmode: "data"}}, CONFIG);
  views.solid = b;
}
if (D.road && D.road.kind === "track")
  Plotly.newPlot($("road"), [{x: D.road.s, y: D.road.z, mode: "lines", type: "scatter", name: "z_R"}],
    {height: 220, margin: {l: 60, r: 10, t: 10, b: 40}, xaxis: {title: {text: "s [m]"}},
     yaxis: {title: {text: "z_R [m]"}}}, CONFIG);
else if (!D.road) $("roadbox").innerHTML = '<h2>Road</h2><p class="note">no road given with this result</p>';
else $("roadbox").style.display = "none";

// ---- the cursor
const slider = $("cursor");
slider.max = n - 1;
let cursor = 0;
function setCursor(i) {
  i = Math.max(0, Math.min(n - 1, Math.round(i)));
  cursor = i;
  slider.value = i;
  $("tlabel").textContent = `t = ${t[i].toFixed(4)} s`;
  Plotly.relayout(H, {"shapes[0].x0": t[i], "shapes[0].x1": t[i]});
  if (views.plane) {
    const xs = [], ys = [], idx = [];
    views.plane.bodies.forEach((b, k) => { const o = outline(b, i); xs.push(o.x); ys.push(o.y);
      idx.push(views.plane.first + k); });
    Plotly.restyle($("view"), {x: xs, y: ys}, idx);
  }
  if (views.solid) { const c = box3d(views.solid, i); Plotly.restyle($("view3d"), {x: [c.x], y: [c.y], z: [c.z]}, [0]); }
  table($("readout"), ["channel", "value", "unit"],
        channels.map((c) => [c.name, c.values[i] === null ? "–" : c.values[i].toPrecision(6), c.unit]));
}
slider.addEventListener("input", () => setCursor(+slider.value));
H.on("plotly_hover", (e) => { if (e.points && e.points.length) setCursor(e.points[0].pointIndex); });
let timer = null;
$("play").addEventListener("click", () => {
  if (timer) { clearInterval(timer); timer = null; $("play").textContent = "play"; return; }
  $("play").textContent = "pause";
  const stride = Math.max(1, Math.round(n / 300));
  timer = setInterval(() => { if (cursor >= n - 1) setCursor(0); else setCursor(cursor + stride); }, 30);
});
setCursor(0);
// for scripted checks (tests) and the browser console
window.vehdynReport = {setCursor, cursor: () => cursor, data: D,
  outline: (k) => (views.plane ? outline(views.plane.bodies[k], cursor) : null)};
"""
