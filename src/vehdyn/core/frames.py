"""Rotation helpers: elementary rotations, Cardan angles, skew matrices, rotation vectors.

All functions are pure JAX, jittable and differentiable (including at the zero rotation).
Conventions: right-handed ISO 8855 axes (x forward, y left, z up); a rotation matrix ``A``
maps components in the rotated (body) frame to the reference frame, ``r_ref = A @ r_body``.
"""

from __future__ import annotations

import jax.numpy as jnp
from jax import Array

__all__ = [
    "cardan_from_matrix",
    "matrix_from_cardan",
    "rot_x",
    "rot_y",
    "rot_z",
    "rotation_from_vector",
    "skew",
    "unskew",
]


def skew(v: Array) -> Array:
    """Skew-symmetric matrix ``[v]x`` with ``skew(v) @ w == cross(v, w)``."""
    v = jnp.asarray(v)
    z = jnp.zeros_like(v[0])
    return jnp.array([[z, -v[2], v[1]], [v[2], z, -v[0]], [-v[1], v[0], z]])


def unskew(m: Array) -> Array:
    """Axial vector of the skew-symmetric part of ``m`` (inverse of :func:`skew`)."""
    return 0.5 * jnp.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])


def rot_x(a: Array) -> Array:
    """Rotation about the x axis by ``a`` [rad]."""
    c, s = jnp.cos(a), jnp.sin(a)
    o, z = jnp.ones_like(c), jnp.zeros_like(c)
    return jnp.array([[o, z, z], [z, c, -s], [z, s, c]])


def rot_y(a: Array) -> Array:
    """Rotation about the y axis by ``a`` [rad]."""
    c, s = jnp.cos(a), jnp.sin(a)
    o, z = jnp.ones_like(c), jnp.zeros_like(c)
    return jnp.array([[c, z, s], [z, o, z], [-s, z, c]])


def rot_z(a: Array) -> Array:
    """Rotation about the z axis by ``a`` [rad]."""
    c, s = jnp.cos(a), jnp.sin(a)
    o, z = jnp.ones_like(c), jnp.zeros_like(c)
    return jnp.array([[c, -s, z], [s, c, z], [z, z, o]])


def matrix_from_cardan(alpha: Array, beta: Array, gamma: Array) -> Array:
    """Cardan (x-y-z) rotation ``A = Rx(alpha) Ry(beta) Rz(gamma)`` [rad]."""
    return rot_x(alpha) @ rot_y(beta) @ rot_z(gamma)


def cardan_from_matrix(a: Array) -> Array:
    """Cardan angles ``(alpha, beta, gamma)`` [rad] of ``A = Rx Ry Rz`` (|beta| < pi/2)."""
    beta = jnp.arcsin(jnp.clip(a[0, 2], -1.0, 1.0))
    alpha = jnp.arctan2(-a[1, 2], a[2, 2])
    gamma = jnp.arctan2(-a[0, 1], a[0, 0])
    return jnp.array([alpha, beta, gamma])


def rotation_from_vector(theta: Array) -> Array:
    """Rodrigues' formula: rotation by ``|theta|`` [rad] about ``theta/|theta|``.

    Written with series expansions below ``|theta|^2 = 1e-8`` (double ``where``) so that value
    and derivatives are exact and finite at ``theta = 0``.
    """
    theta = jnp.asarray(theta)
    t2 = jnp.dot(theta, theta)
    small = t2 < 1e-8
    t2s = jnp.where(small, 1.0, t2)
    t = jnp.sqrt(t2s)
    a = jnp.where(small, 1.0 - t2 / 6.0 + t2 * t2 / 120.0, jnp.sin(t) / t)
    b = jnp.where(small, 0.5 - t2 / 24.0 + t2 * t2 / 720.0, (1.0 - jnp.cos(t)) / t2s)
    k = skew(theta)
    return jnp.eye(3) + a * k + b * (k @ k)
