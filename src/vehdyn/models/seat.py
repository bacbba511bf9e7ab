"""Seat with a seated occupant on the seat rail (ride comfort, notes section 5.5.1).

The seat frame is rigid with the seat rail (a chassis attachment point); the occupant sits on a
cushion and leans against a backrest.  Coordinates are displacements **relative to the rail**, in
chassis axes (x forward, y left, z up), measured from the unloaded geometry; the rail moves with
the kinematic acceleration ``a_rail`` (input, chassis axes) and gravity ``g`` acts along ``-z``
(small body roll and pitch: the tilt of gravity in chassis axes and the Coriolis/centripetal terms
of the rotating chassis frame are neglected -- they are below 1e-2 of the vertical forces at
ride-comfort body rates).

Vertical chain, from the rail up (five masses)::

    rail --cushion(k_c, k_c3, c_c)-- seat surface m_s --k4,c4-- pelvis/thighs m4
         --k3,c3-- lower torso m3 --k2,c2-- upper torso m2 --k1,c1-- head/neck m1

The occupant (``m1 .. m4``, ``k1 .. k4``, ``c1 .. c4``) is the 4-DOF seated-driver model of
Boileau & Rakheja (1998) [BR98], fitted to the synthesised vertical apparent mass, driving-point
impedance and seat-to-head transmissibility of seated drivers without backrest (hands on the
wheel, feet supported): masses 5.31, 28.49, 8.62, 12.78 kg (head-neck, chest-upper torso, lower
torso, thighs-pelvis), stiffnesses 310 000, 183 000, 162 800, 90 000 N/m and dampers 400, 4750,
4585, 2064 N s/m (head-upper torso ... pelvis-seat).  The legs rest on the floor and are not part
of the model (their mass is carried by the vehicle).  The cushion is a hardening foam
``F = k_c u + k_c3 u^3 + c_c u'`` (``u`` = compression) under a seat-surface mass ``m_s`` (cover
and top foam layer; its acceleration is the ISO 2631-1 "seat surface" signal).

Horizontal (x and y, two masses each): the lower body ``m3 + m4`` on the cushion shear
(``k_sx, c_sx`` / ``k_sy, c_sy``), the upper body ``m1 + m2`` on the lower body through the trunk
(``k_tx, c_tx`` / ``k_ty, c_ty``) and against the backrest (x, hardening ``k_b, k_b3, c_b``) and
the side bolsters (y, ``k_by, c_by``).  These horizontal values are engineering estimates (no
published lumped model couples them to [BR98]); :func:`car_seat` documents them.

Force on the rail ``F_rail`` (output, chassis axes) is the reaction of every element attached to
the rail: at rest it is the occupant's weight ``-(m_s + sum m_i) g`` in z.  It depends on the
states only (no feed-through), so the seat can feed ``vehicle.F_attach`` while reading the rail
acceleration without an algebraic loop.

[BR98] P.-E. Boileau, S. Rakheja: Whole-body vertical biodynamic response characteristics of the
seated vehicle driver: measurement and model development.  Int. J. Industrial Ergonomics 22
(1998) 449-472.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.block import Block
from vehdyn.core.errors import ParameterError
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import Signal, SignalLayout
from vehdyn.core.units import G_NOTES
from vehdyn.models.attachment import effective_base_acceleration, to_chassis

__all__ = [
    "HORIZONTAL",
    "VERTICAL",
    "OccupantParams",
    "SeatParams",
    "SeatState",
    "boileau_rakheja_1998",
    "car_seat",
    "linearised",
    "seat_derivatives",
    "seat_energy",
    "seat_outputs",
    "seat_static_state",
]

VERTICAL = ("surface", "pelvis", "lower_torso", "upper_torso", "head")
"""Labels of the vertical coordinates ``z`` (5,)."""
HORIZONTAL = ("lower", "upper")
"""Labels of the horizontal coordinates ``x``, ``y`` (2,): lower body (m3 + m4), upper (m1 + m2)."""


@parameters
class OccupantParams(ParamsBase):
    """Seated occupant as a 4-mass vertical chain (default data: [BR98], see module doc)."""

    m1: float = param("kg", "head and neck", gt=0)
    m2: float = param("kg", "chest and upper torso", gt=0)
    m3: float = param("kg", "lower torso", gt=0)
    m4: float = param("kg", "thighs and pelvis", gt=0)
    k1: float = param("N/m", "head - upper torso", gt=0)
    k2: float = param("N/m", "upper - lower torso", gt=0)
    k3: float = param("N/m", "lower torso - pelvis", gt=0)
    k4: float = param("N/m", "pelvis - seat surface (buttock tissue)", gt=0)
    c1: float = param("N s/m", "head - upper torso", ge=0)
    c2: float = param("N s/m", "upper - lower torso", ge=0)
    c3: float = param("N s/m", "lower torso - pelvis", ge=0)
    c4: float = param("N s/m", "pelvis - seat surface", ge=0)

    @property
    def mass(self) -> Any:
        return self.m1 + self.m2 + self.m3 + self.m4


@parameters
class SeatParams(ParamsBase):
    """Seat cushion, backrest and bolsters with an occupant (see module doc)."""

    occupant: OccupantParams = param("", "seated occupant")
    m_s: float = param("kg", "seat-surface mass (cover, top foam layer)", gt=0)
    k_c: float = param("N/m", "cushion stiffness at zero compression", gt=0)
    k_c3: float = param("N/m^3", "cushion cubic hardening", ge=0)
    c_c: float = param("N s/m", "cushion damping", ge=0)
    k_sx: float = param("N/m", "cushion shear stiffness, x", gt=0)
    c_sx: float = param("N s/m", "cushion shear damping, x", ge=0)
    k_sy: float = param("N/m", "cushion shear stiffness, y", gt=0)
    c_sy: float = param("N s/m", "cushion shear damping, y", ge=0)
    k_tx: float = param("N/m", "trunk (upper - lower body) stiffness, x", gt=0)
    c_tx: float = param("N s/m", "trunk damping, x", ge=0)
    k_ty: float = param("N/m", "trunk stiffness, y", gt=0)
    c_ty: float = param("N s/m", "trunk damping, y", ge=0)
    k_b: float = param("N/m", "backrest stiffness (upper body, x)", gt=0)
    k_b3: float = param("N/m^3", "backrest cubic hardening", ge=0)
    c_b: float = param("N s/m", "backrest damping", ge=0)
    k_by: float = param("N/m", "side-bolster stiffness (upper body, y)", gt=0)
    c_by: float = param("N s/m", "side-bolster damping", ge=0)
    g: float = param("m/s^2", "gravitational acceleration", gt=0)
    on: float = param(
        "-",
        "1: the seat acts on the rail; 0: it passes no force (occupant merged rigidly into "
        "the chassis, see vehdyn.models.attachment.merge_rigid_masses)",
        ge=0,
        le=1,
    )

    @property
    def mass(self) -> Any:
        """Sprung mass carried by the rail through the seat [kg]."""
        return self.m_s + self.occupant.mass


class SeatState(NamedTuple):
    """Seat states (relative to the rail, chassis axes) [m, m/s]."""

    z: Any  # (5,) VERTICAL
    vz: Any
    x: Any  # (2,) HORIZONTAL
    vx: Any
    y: Any  # (2,)
    vy: Any


def boileau_rakheja_1998() -> OccupantParams:
    """The 4-DOF seated-driver model of Boileau & Rakheja (1998), their identified values."""
    return OccupantParams(
        m1=5.31, m2=28.49, m3=8.62, m4=12.78,
        k1=310_000.0, k2=183_000.0, k3=162_800.0, k4=90_000.0,
        c1=400.0, c2=4750.0, c3=4585.0, c4=2064.0,
    )  # fmt: skip


def car_seat(occupant: OccupantParams | None = None, *, g: float = G_NOTES) -> SeatParams:
    """A passenger-car front seat (engineering estimates) with the [BR98] occupant.

    Cushion: ``k_c = 25 kN/m``, ``k_c3 = 3e7 N/m^3``, ``c_c = 1000 N s/m`` under a 3 kg seat
    surface: 17 mm static compression under the occupant, tangent stiffness 51 kN/m there.
    Horizontal: cushion shear 25 kN/m, trunk 8 kN/m, backrest 15 kN/m (+ 1e7 N/m^3), bolsters
    5 kN/m.  The seated occupant's apparent mass on this seat (linearised,
    ``tests/comfort/test_seat.py``) peaks at 3.3 Hz (x 2.3 of the static mass) vertically, 3.6 Hz
    fore-aft and 2.6 Hz laterally -- car seats with an occupant resonate at 3 - 4.5 Hz vertically.
    """
    return SeatParams(
        occupant=boileau_rakheja_1998() if occupant is None else occupant,
        m_s=3.0, k_c=25_000.0, k_c3=3.0e7, c_c=1000.0,
        k_sx=25_000.0, c_sx=500.0, k_sy=25_000.0, c_sy=500.0,
        k_tx=8_000.0, c_tx=300.0, k_ty=8_000.0, c_ty=300.0,
        k_b=15_000.0, k_b3=1.0e7, c_b=300.0, k_by=5_000.0, c_by=200.0,
        g=g, on=1.0,
    )  # fmt: skip


def _masses_z(p: SeatParams) -> Any:
    o = p.occupant
    return jnp.stack([p.m_s, o.m4, o.m3, o.m2, o.m1])


def _masses_h(p: SeatParams) -> Any:
    o = p.occupant
    return jnp.stack([o.m3 + o.m4, o.m1 + o.m2])


def _element_forces(s: SeatState, p: SeatParams) -> dict[str, Any]:
    """Forces of every element, positive when the element pushes its two ends apart (z: the
    upper mass up), or (horizontal) acts on the mass in ``+`` direction."""
    o = p.occupant
    z, vz = jnp.asarray(s.z), jnp.asarray(s.vz)
    u_c, v_c = -z[0], -vz[0]  # cushion compression (surface below its unloaded position)
    F_c = p.k_c * u_c + p.k_c3 * u_c**3 + p.c_c * v_c
    k = jnp.stack([o.k4, o.k3, o.k2, o.k1])
    c = jnp.stack([o.c4, o.c3, o.c2, o.c1])
    # chain springs between z[i] (below) and z[i+1] (above): compression z[i] - z[i+1]
    F_chain = k * (z[:-1] - z[1:]) + c * (vz[:-1] - vz[1:])
    x, vx, y, vy = (jnp.asarray(a) for a in (s.x, s.vx, s.y, s.vy))
    # horizontal: forces ON the masses [lower, upper]
    F_sx = -(p.k_sx * x[0] + p.c_sx * vx[0])  # cushion shear on the lower body
    F_tx = -(p.k_tx * (x[1] - x[0]) + p.c_tx * (vx[1] - vx[0]))  # trunk on the upper body
    F_bx = -(p.k_b * x[1] + p.k_b3 * x[1] ** 3 + p.c_b * vx[1])  # backrest on the upper body
    F_sy = -(p.k_sy * y[0] + p.c_sy * vy[0])
    F_ty = -(p.k_ty * (y[1] - y[0]) + p.c_ty * (vy[1] - vy[0]))
    F_by = -(p.k_by * y[1] + p.c_by * vy[1])
    return {
        "cushion": F_c,
        "chain": F_chain,
        "x": (F_sx, F_tx, F_bx),
        "y": (F_sy, F_ty, F_by),
    }


def seat_derivatives(s: SeatState, a_rail: Any, p: SeatParams) -> SeatState:
    """Time derivatives of the seat states for the rail acceleration ``a_rail`` (3,) [m/s^2].

    ``m_i (r_i'' + a_rail) = F_i - m_i g e_z`` for every mass (relative coordinates ``r``).
    """
    a_rail = jnp.asarray(a_rail)
    f = _element_forces(s, p)
    F_c, F_chain = f["cushion"], f["chain"]
    zeros = jnp.zeros((1,), dtype=F_chain.dtype)
    # net vertical force: the element below pushes up, the element above pushes down
    below = jnp.concatenate([jnp.reshape(F_c, (1,)), F_chain])
    above = jnp.concatenate([F_chain, zeros])
    az = (below - above) / _masses_z(p) - p.g - a_rail[2]
    F_sx, F_tx, F_bx = f["x"]
    F_sy, F_ty, F_by = f["y"]
    m_h = _masses_h(p)
    ax = jnp.stack([F_sx - F_tx, F_tx + F_bx]) / m_h - a_rail[0]
    ay = jnp.stack([F_sy - F_ty, F_ty + F_by]) / m_h - a_rail[1]
    return SeatState(z=s.vz, vz=az, x=s.vx, vx=ax, y=s.vy, vy=ay)


def seat_outputs(s: SeatState, a_rail: Any, p: SeatParams) -> dict[str, Any]:
    """``F_rail`` (3,) [N] force of the seat on the rail (chassis axes; no feed-through),
    ``a_surface`` (3,) [m/s^2] absolute seat-surface acceleration (z: surface mass, x, y: lower
    body) and ``a_head`` [m/s^2] absolute vertical head acceleration (feed-through of
    ``a_rail``), ``u_cushion`` [m] cushion compression."""
    a_rail = jnp.asarray(a_rail)
    f = _element_forces(s, p)
    F_sx, _, F_bx = f["x"]
    F_sy, _, F_by = f["y"]
    # the rail feels the reaction of the elements attached to it
    F_rail = jnp.stack([-(F_sx + F_bx), -(F_sy + F_by), -f["cushion"]])
    d = seat_derivatives(s, a_rail, p)
    a_surface = jnp.stack([d.vx[0], d.vy[0], d.vz[0]]) + a_rail
    return {
        "F_rail": F_rail,
        "a_surface": a_surface,
        "a_head": d.vz[4] + a_rail[2],
        "u_cushion": -jnp.asarray(s.z)[0],
    }


def seat_energy(s: SeatState, p: SeatParams) -> Any:
    """Mechanical energy [J] relative to the rail: kinetic + elastic + gravitational.

    With the rail at rest (``a_rail = 0``) it can only decrease (all elements are passive).
    """
    o = p.occupant
    z, vz, x, vx, y, vy = (jnp.asarray(a) for a in s)
    T = 0.5 * (jnp.sum(_masses_z(p) * vz**2) + jnp.sum(_masses_h(p) * (vx**2 + vy**2)))
    u_c = -z[0]
    k = jnp.stack([o.k4, o.k3, o.k2, o.k1])
    V = 0.5 * p.k_c * u_c**2 + 0.25 * p.k_c3 * u_c**4 + 0.5 * jnp.sum(k * (z[:-1] - z[1:]) ** 2)
    V = V + 0.5 * (p.k_sx * x[0] ** 2 + p.k_tx * (x[1] - x[0]) ** 2 + p.k_b * x[1] ** 2)
    V = V + 0.25 * p.k_b3 * x[1] ** 4
    V = V + 0.5 * (p.k_sy * y[0] ** 2 + p.k_ty * (y[1] - y[0]) ** 2 + p.k_by * y[1] ** 2)
    return T + V + p.g * jnp.sum(_masses_z(p) * z)


def seat_static_state(p: SeatParams) -> SeatState:
    """Static equilibrium on a rail at rest (Newton on the cushion cubic; chain in closed form)."""
    o = p.occupant
    m_z = np.asarray(_masses_z(p))
    g = float(p.g)
    W = g * float(np.sum(m_z))  # cushion carries everything
    k_c, k_c3 = float(p.k_c), float(p.k_c3)
    u = W / k_c
    for _ in range(60):
        r = k_c * u + k_c3 * u**3 - W
        u -= r / (k_c + 3 * k_c3 * u**2)
        if abs(r) < 1e-9 * W:
            break
    else:  # pragma: no cover - the cubic is monotone, Newton converges from W / k_c
        raise ParameterError(f"SeatParams: cushion equilibrium not found for load {W:g} N")
    z = np.empty(5)
    z[0] = -u
    k = [float(o.k4), float(o.k3), float(o.k2), float(o.k1)]
    for i in range(4):
        load = g * float(np.sum(m_z[i + 1 :]))  # weight above spring i
        z[i + 1] = z[i] - load / k[i]
    zeros2 = jnp.zeros(2)
    return SeatState(z=jnp.asarray(z), vz=jnp.zeros(5), x=zeros2, vx=zeros2, y=zeros2, vy=zeros2)


_SIZES = (5, 5, 2, 2, 2, 2)


def _split(v: Any) -> SeatState:
    parts, i = [], 0
    for n in _SIZES:
        parts.append(v[..., i : i + n])
        i += n
    return SeatState(*parts)


@jax.jit
def _jacobians(x0: Any, p: SeatParams) -> tuple[Any, Any, Any, Any]:
    a0 = jnp.zeros(3)

    def f(x: Any, a: Any) -> Any:
        return jnp.concatenate(list(seat_derivatives(_split(x), a, p)))

    def h(x: Any, a: Any) -> Any:
        return seat_outputs(_split(x), a, p)["F_rail"]

    return (
        jax.jacfwd(f, 0)(x0, a0),
        jax.jacfwd(f, 1)(x0, a0),
        jax.jacfwd(h, 0)(x0, a0),
        jax.jacfwd(h, 1)(x0, a0),
    )


def linearised(p: SeatParams) -> tuple[np.ndarray, np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """State matrix ``A``, input matrix ``B`` (rail acceleration) and the ``F_rail`` output
    matrices ``(C, D)`` of the seat linearised about its static equilibrium (flat state order
    of :class:`SeatState`)."""
    x0 = jnp.concatenate(list(seat_static_state(p)))
    A, B, C, D = _jacobians(x0, p)
    return np.asarray(A), np.asarray(B), (np.asarray(C), np.asarray(D))


# -- block ----------------------------------------------------------------------------------------

_XYZ = ("x", "y", "z")
_VERT_LABELS = (VERTICAL,)
_HOR_LABELS = (HORIZONTAL,)


def _block_rhs(t: Any, x: Any, u: Any, p: SeatParams) -> dict[str, Any]:
    s = SeatState(z=x.z, vz=x.vz, x=x.x, vx=x.vx, y=x.y, vy=x.vy)
    a = effective_base_acceleration(u.a_rail, u.roll, u.pitch, u.psi, p.g)
    return seat_derivatives(s, a, p)._asdict()


def _block_out(t: Any, x: Any, u: Any, p: SeatParams) -> dict[str, Any]:
    s = SeatState(z=x.z, vz=x.vz, x=x.x, vx=x.vx, y=x.y, vy=x.vy)
    a = effective_base_acceleration(u.a_rail, u.roll, u.pitch, u.psi, p.g)
    out = seat_outputs(s, a, p)
    a_c = to_chassis(u.a_rail, u.roll, u.pitch, u.psi)
    return {
        "F_rail": p.on * out["F_rail"],
        "a_surface": out["a_surface"] - a + a_c,
        "a_head": out["a_head"] - a[2] + a_c[2],
        "a_rail_c": a_c,
        "u_cushion": out["u_cushion"],
    }


SEAT_BLOCK = Block(
    name="seat",
    states=SignalLayout.of(
        "SeatStates",
        Signal("z", "m", "vertical displacements rel. to the rail", (5,), _VERT_LABELS),
        Signal("vz", "m/s", "vertical rates rel. to the rail", (5,), _VERT_LABELS),
        Signal("x", "m", "fore-aft displacements rel. to the rail", (2,), _HOR_LABELS),
        Signal("vx", "m/s", "fore-aft rates rel. to the rail", (2,), _HOR_LABELS),
        Signal("y", "m", "lateral displacements rel. to the rail", (2,), _HOR_LABELS),
        Signal("vy", "m/s", "lateral rates rel. to the rail", (2,), _HOR_LABELS),
    ),
    inputs=SignalLayout.of(
        "SeatInputs",
        Signal(
            "a_rail", "m/s^2", "rail acceleration, earth axes (vehicle attach_acc)", (3,), (_XYZ,)
        ),
        Signal("roll", "rad", "chassis roll angle"),
        Signal("pitch", "rad", "chassis pitch angle"),
        Signal("psi", "rad", "chassis yaw angle"),
    ),
    outputs=SignalLayout.of(
        "SeatOutputs",
        Signal("F_rail", "N", "force of the seat on the rail, chassis axes", (3,), (_XYZ,)),
        Signal("a_surface", "m/s^2", "seat-surface acceleration, chassis axes", (3,), (_XYZ,)),
        Signal("a_head", "m/s^2", "vertical head acceleration (chassis z)"),
        Signal("a_rail_c", "m/s^2", "rail acceleration, chassis axes", (3,), (_XYZ,)),
        Signal("u_cushion", "m", "cushion compression"),
    ),
    params_type=SeatParams,
    rhs=_block_rhs,
    output_fn=_block_out,
    feedthrough={
        "a_surface": ("a_rail", "roll", "pitch", "psi"),
        "a_head": ("a_rail", "roll", "pitch", "psi"),
        "a_rail_c": ("a_rail", "roll", "pitch", "psi"),
    },
    description="seat cushion, backrest and a seated occupant (Boileau & Rakheja 1998) on a rail",
)
