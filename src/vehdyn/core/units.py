"""Units and constants.  SI inside; conversions for the edges."""

import math

G_NOTES = 9.81
"""Gravity used throughout Rill's notes [m/s^2]."""

G_STANDARD = 9.80665
"""Standard gravity [m/s^2]."""

DEG = math.pi / 180.0
"""One degree in radians: ``angle_rad = angle_deg * DEG``."""

KMH = 1.0 / 3.6
"""One km/h in m/s: ``v = v_kmh * KMH``."""


def deg(angle_rad: float) -> float:
    """Radians -> degrees (for printing)."""
    return angle_rad / DEG


def rad(angle_deg: float) -> float:
    """Degrees -> radians."""
    return angle_deg * DEG
