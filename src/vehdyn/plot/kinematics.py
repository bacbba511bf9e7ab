"""Plots of suspension and steering kinematics (edge layer; matplotlib imported lazily).

* :func:`plot_travel` -- toe, camber, track change and roll-centre height over wheel travel;
* :func:`plot_steering` -- wheel angles and Ackermann deviation Δδ1 over the steering range;
* :func:`plot_wireframe` -- 3-D wire-frame of a corner's linkage at several wheel travels.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.kinematics.solver import carrier_points
from vehdyn.kinematics.suspensions import (
    ArmHardpoints,
    DoubleWishboneHardpoints,
    McPhersonHardpoints,
    MultiLinkHardpoints,
    SolidAxleHardpoints,
    TwistBeamHardpoints,
    WattAxleHardpoints,
    mechanism_for,
    watt_points,
)
from vehdyn.plot.style import pyplot

__all__ = ["linkage_segments", "plot_steering", "plot_travel", "plot_wireframe"]


def plot_travel(sweeps: dict[str, Any], *, title: str = "") -> Any:
    """Toe, camber [deg], track change [mm] and roll-centre height [mm] vs wheel travel [mm].

    ``sweeps`` maps a label to a travel :class:`~vehdyn.kinematics.sweep.SweepResult`; the
    track change is twice the lateral contact-point motion (symmetric travel of both wheels).
    """
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.5))
    for label, s in sweeps.items():
        x = 1e3 * s.grid
        i0 = int(np.argmin(np.abs(s.grid)))
        side = np.sign(s["wc_y"][i0])
        axes[0, 0].plot(np.degrees(s["toe"]), x, label=label)
        axes[0, 1].plot(np.degrees(s["camber"]), x, label=label)
        axes[1, 0].plot(2e3 * side * (s["cp_y"] - s["cp_y"][i0]), x, label=label)
        axes[1, 1].plot(x, 1e3 * s["roll_center_z"], label=label)
    axes[0, 0].set_xlabel("toe angle δ [deg] (1.2)")
    axes[0, 1].set_xlabel("camber angle γ [deg] (1.4)")
    axes[1, 0].set_xlabel("track change [mm]")
    for ax in (axes[0, 0], axes[0, 1], axes[1, 0]):
        ax.set_ylabel("wheel travel [mm]")
    axes[1, 1].set_xlabel("wheel travel [mm]")
    axes[1, 1].set_ylabel("roll-centre height [mm] (4.2.3)")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(title or "kinematic characteristics over wheel travel")
    return fig


def plot_steering(results: dict[str, Any], *, title: str = "") -> Any:
    """Wheel angles vs steering-wheel angle and Ackermann deviation Δδ1 vs inner wheel angle."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for label, r in results.items():
        axes[0].plot(np.degrees(r.delta_L), np.degrees(r.delta_left), label=f"{label}: left")
        axes[0].plot(
            np.degrees(r.delta_L), np.degrees(r.delta_right), "--", label=f"{label}: right"
        )
        axes[1].plot(np.degrees(r.delta_inner), np.degrees(r.ackermann_deviation), label=label)
    axes[0].set_xlabel("steering-wheel angle δ_L [deg]")
    axes[0].set_ylabel("wheel steering angle [deg]")
    axes[1].set_xlabel("inner wheel angle δ2 [deg]")
    axes[1].set_ylabel("Δδ1 = δ1^a − δ1^A [deg] (4.4)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title or "steering kinematics")
    return fig


def linkage_segments(hp: Any, q: Any) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Line segments ``(name, start, end)`` [m] of the linkage in pose ``q`` (for drawing)."""
    q = np.asarray(q, dtype=float)
    mech = mechanism_for(hp)
    c0 = np.asarray(mech.reference(hp))

    def cp(*pts: Any) -> list[np.ndarray]:
        return [np.asarray(p) for p in carrier_points(q, c0, *[np.asarray(x) for x in pts])]

    segs: list[tuple[str, np.ndarray, np.ndarray]] = []
    if isinstance(hp, DoubleWishboneHardpoints):
        lo, up, tie, wc = cp(hp.lower_outer, hp.upper_outer, hp.tie_outer, hp.wheel_center)
        segs += [
            ("lower arm", np.asarray(hp.lower_front), lo),
            ("lower arm", np.asarray(hp.lower_rear), lo),
            ("upper arm", np.asarray(hp.upper_front), up),
            ("upper arm", np.asarray(hp.upper_rear), up),
            ("tie rod", np.asarray(hp.tie_inner), tie),
            ("carrier", lo, up),
            ("carrier", lo, tie),
            ("carrier", up, wc),
            ("carrier", lo, wc),
        ]
    elif isinstance(hp, McPhersonHardpoints):
        lo, sl, tie, wc = cp(hp.lower_outer, hp.strut_lower, hp.tie_outer, hp.wheel_center)
        segs += [
            ("lower arm", np.asarray(hp.lower_front), lo),
            ("lower arm", np.asarray(hp.lower_rear), lo),
            ("strut", np.asarray(hp.strut_top), sl),
            ("tie rod", np.asarray(hp.tie_inner), tie),
            ("carrier", lo, sl),
            ("carrier", lo, tie),
            ("carrier", sl, wc),
            ("carrier", lo, wc),
        ]
    elif isinstance(hp, MultiLinkHardpoints):
        names = ("upper_front", "upper_rear", "lower_front", "lower_rear", "toe")
        outs = cp(*[getattr(hp, f"{n}_outer") for n in names], hp.wheel_center)
        for n, o in zip(names, outs[:-1], strict=True):
            segs.append((f"{n} link", np.asarray(getattr(hp, f"{n}_inner")), o))
            segs.append(("carrier", o, outs[-1]))
    elif isinstance(hp, ArmHardpoints | TwistBeamHardpoints):
        if isinstance(hp, ArmHardpoints):
            a, b = np.asarray(hp.pivot_a), np.asarray(hp.pivot_b)
        else:
            a, b = np.asarray(hp.bushing), np.asarray(hp.shear_center)
        (wc,) = cp(hp.wheel_center)
        segs += [("axis", a, b), ("arm", a, wc), ("arm", b, wc)]
    elif isinstance(hp, SolidAxleHardpoints):
        mir = np.array([1.0, -1.0, 1.0])
        pts = cp(*np.asarray(hp.link_axle), hp.wheel_center, np.asarray(hp.wheel_center) * mir)
        for i in range(4):
            segs.append((f"link {i + 1}", np.asarray(hp.link_body)[i], pts[i]))
            segs.append(("axle", pts[i], np.array([pts[i][0], 0.0, pts[i][2]])))
        segs.append(("axle", pts[4], pts[5]))
    elif isinstance(hp, WattAxleHardpoints):
        mir = np.array([1.0, -1.0, 1.0])
        pts = cp(*np.asarray(hp.link_axle), hp.wheel_center, np.asarray(hp.wheel_center) * mir)
        for i in range(3):
            segs.append((f"link {i + 1}", np.asarray(hp.link_body)[i], pts[i]))
            segs.append(("axle", pts[i], np.array([pts[i][0], 0.0, pts[i][2]])))
        segs.append(("axle", pts[3], pts[4]))
        w, e1, e2 = (np.asarray(v) for v in watt_points(jnp.asarray(q), hp))
        segs += [
            ("Watt centre link", e1, e2),
            ("Watt rod", np.asarray(hp.watt_body)[0], e1),
            ("Watt rod", np.asarray(hp.watt_body)[1], e2),
            ("axle", w, np.array([pts[3][0], 0.0, pts[3][2]])),
        ]
    if mech.spring is not None:
        top, low = mech.spring(jnp.asarray(q), hp)
        segs.append(("spring", np.asarray(top), np.asarray(low)))
    return segs


def plot_wireframe(hp: Any, poses: dict[str, Any], *, title: str = "") -> Any:
    """3-D wire-frame of the linkage for several poses (label -> pose ``q``), wheel as a circle."""
    from vehdyn.core.frames import rotation_from_vector
    from vehdyn.kinematics.suspensions import design_axis

    plt = pyplot()
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    mech = mechanism_for(hp)
    m0 = np.asarray(mech.wheel_centre(hp))
    side = np.sign(m0[1])
    for k, (label, q) in enumerate(poses.items()):
        col = colors[k % len(colors)]
        for j, (_, a, b) in enumerate(linkage_segments(hp, q)):
            ax.plot(*zip(a, b, strict=True), color=col, lw=1.2, label=label if j == 0 else None)
        q = np.asarray(q, dtype=float)
        c0 = np.asarray(mech.reference(hp))
        (wc,) = [np.asarray(p) for p in carrier_points(q, c0, m0)]
        e = np.asarray(rotation_from_vector(jnp.asarray(q[3:]))) @ np.asarray(
            design_axis(hp.toe0, hp.camber0, side)
        )
        u = np.cross(np.asarray(e), [0.0, 0.0, 1.0])
        u /= np.linalg.norm(u)
        v = np.cross(u, e)
        t = np.linspace(0, 2 * np.pi, 60)
        r = float(hp.r_static)
        ring = wc[:, None] + r * (np.outer(u, np.cos(t)) + np.outer(v, np.sin(t)))
        ax.plot(*ring, color=col, lw=0.6, alpha=0.6)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.legend(fontsize=7)
    ax.set_title(title or mech.name)
    try:
        ax.set_box_aspect((1, 1, 1))
        lim = np.array([ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d()])
        mid, half = lim.mean(axis=1), (lim[:, 1] - lim[:, 0]).max() / 2
        ax.set_xlim3d(mid[0] - half, mid[0] + half)
        ax.set_ylim3d(mid[1] - half, mid[1] + half)
        ax.set_zlim3d(mid[2] - half, mid[2] + half)
    except AttributeError:  # very old matplotlib
        pass
    return fig
