"""OpenCRG: round trip of files written here, reference line geometry, malformed files."""

import numpy as np
import pytest

from vehdyn.core.errors import ConfigError
from vehdyn.road import read_crg, write_crg

V = np.linspace(-1.5, 1.5, 7)
NU, DU = 45, 0.5
U = DU * np.arange(NU)


def smooth_z(u, v):
    return 0.01 * np.sin(u / 3.0) + 0.004 * v**2


# LDFI (20 characters) keeps ~15 significant digits; LRFI (10 characters) resolves about 1e-7 m
# at centimetre heights; KRBI is float32 (7 digits: 1e-7 m at the 0.5 m reference-line
# elevation), KDBI float64: tolerances of the formats
@pytest.mark.parametrize(
    ("fmt", "atol"), [("LDFI", 1e-16), ("LRFI", 1e-6), ("KDBI", 0.0), ("KRBI", 1e-7)]
)
def test_round_trip(tmp_path, fmt, atol):
    rng = np.random.default_rng(0)
    z = rng.normal(0, 0.01, (NU, V.size))
    slope = np.full(NU, 0.02)
    banking = np.full(NU, -0.01)
    path = write_crg(tmp_path / "r.crg", 0.0, DU, V, z, slope=slope, banking=banking, fmt=fmt)
    d = read_crg(path)
    np.testing.assert_allclose(d.z, z, rtol=0, atol=atol)
    np.testing.assert_allclose(d.v, V)
    np.testing.assert_allclose(d.u, U)
    # elevation = grid + ∫ slope du + v · banking
    np.testing.assert_allclose(
        d.elevation(), z + 0.02 * U[:, None] - 0.01 * V[None, :], rtol=0, atol=atol + 1e-15
    )
    hm = d.surface(0.25)  # resampled (slope/banking channels make it a general case)
    x, y = 10.3, 0.4
    ref = d.track(y).z(x)
    assert float(hm.height(x, y)) == pytest.approx(float(ref), abs=0.01)


def test_straight_grid_is_used_as_is(tmp_path):
    z = smooth_z(U[:, None], V[None, :])
    d = read_crg(write_crg(tmp_path / "s.crg", 0.0, DU, V, z, x_start=5.0, y_start=1.0))
    hm = d.surface()
    assert float(hm.x0) == 5.0
    assert float(hm.y0) == pytest.approx(-0.5)
    np.testing.assert_allclose(np.asarray(hm.z), z, rtol=0, atol=1e-16)
    tr = d.track(0.0)
    np.testing.assert_allclose(tr.z(U), smooth_z(U, 0.0), atol=1e-15)


def test_curved_reference_line_is_a_circle(tmp_path):
    # constant curvature κ: heading φ = κ u; the midpoint rule makes chords of length du turning
    # by κ du: a regular polygon inscribed in the circle of radius R' = du/(2 sin(κ du/2))
    # (= 1/κ to 3e-5 here), tangent to the x axis at the start point
    kappa = 1.0 / 20.0
    phi = kappa * U
    z = smooth_z(U[:, None], V[None, :])
    d = read_crg(write_crg(tmp_path / "c.crg", 0.0, DU, V, z, phi=phi, x_start=0.0, y_start=0.0))
    x, y = d.reference_line
    r_poly = DU / (2.0 * np.sin(0.5 * kappa * DU))
    np.testing.assert_allclose(np.hypot(x, y - r_poly), r_poly, rtol=1e-12)
    assert r_poly == pytest.approx(20.0, rel=3e-5)
    hm = d.surface(0.1)
    # on the reference line and 1 m to its left, the resampled map returns the CRG heights
    # (bilinear on a 0.1 m grid of a smooth field: error below 1e-4 m)
    i = np.array([5, 20, 35])
    for v in (0.0, 1.0):
        px = x[i] - v * np.sin(phi[i])
        py = y[i] + v * np.cos(phi[i])
        np.testing.assert_allclose(hm.height(px, py), smooth_z(U[i], v), atol=1e-4)


CRG_HEADER = """$CT
test road
$
$ROAD_CRG
REFERENCE_LINE_INCREMENT = 1.0   ! cross sections every metre
LONG_SECTION_V_INCREMENT = 0.50
$
$KD_Definition
#:LRFI
D:long section 1,m
D:long section 2,m
D:long section 3,m
$
$$$$
"""


def test_numbered_long_sections_centred(tmp_path):
    body = "".join(f"{0.01 * k:10.7f}{0.0:10.7f}{-0.01 * k:10.7f}\n" for k in range(4))
    p = tmp_path / "n.crg"
    p.write_text(CRG_HEADER + body)
    d = read_crg(p)
    np.testing.assert_allclose(d.v, [-0.5, 0.0, 0.5])
    np.testing.assert_allclose(d.z[:, 0], 0.01 * np.arange(4), atol=1e-12)
    # glued fields (no blank between numbers) are read by their fixed width
    p.write_text(CRG_HEADER + " 0.0000000 0.0000000-0.0111111\n 0.0100000 0.0000000-0.0222222\n")
    np.testing.assert_allclose(read_crg(p).z[:, 2], [-0.0111111, -0.0222222])


@pytest.mark.parametrize(
    ("text", "match"),
    [
        (
            CRG_HEADER.replace(
                "REFERENCE_LINE_INCREMENT = 1.0   ! cross sections every metre\n", ""
            )
            + " 0.0 0.0 0.0\n" * 2,
            "must define REFERENCE_LINE_INCREMENT",
        ),
        (CRG_HEADER.replace("#:LRFI", "#:XXXX") + "xx\n", "data format XXXX is not supported"),
        (CRG_HEADER.replace("#:LRFI", "#:KRBI") + "xx\n", "do not hold 2 cross sections"),
        (
            CRG_HEADER + " 0.0000000   abc     0.0000000\n" * 2,
            r"data row 1, channel 2: 'abc' is not a number",
        ),
        (
            CRG_HEADER + " 0.0000000 *missing* 0.0000000\n 0.0000000 0.0000000 0.0000000\n",
            r"1 missing elevation values \(first at cross section 1, v = 0 m\)",
        ),
        (CRG_HEADER.replace("$\n$$$$\n", ""), "is not terminated"),
        ("hello\n", "expected a section keyword"),
        (CRG_HEADER + " 0.0000000 0.0000000 0.0000000\n", "expected at least 2 cross sections"),
    ],
)
def test_malformed_files(tmp_path, text, match):
    p = tmp_path / "bad.crg"
    p.write_text(text)
    with pytest.raises(ConfigError, match=match):
        read_crg(p)


def test_missing_values_filled_from_the_nearest_long_section(tmp_path):
    p = tmp_path / "m.crg"
    p.write_text(
        CRG_HEADER
        + " 0.0100000 0.0200000 *missing*\n *missing* 0.0500000 0.0600000\n"
        + " 0.0100000 0.0200000 0.0300000\n"
    )
    with pytest.raises(ConfigError, match="missing='nearest'"):
        read_crg(p)
    d = read_crg(p, missing="nearest")
    np.testing.assert_allclose(d.z, [[0.01, 0.02, 0.02], [0.05, 0.05, 0.06], [0.01, 0.02, 0.03]])


def test_binary_padding_and_row_count(tmp_path):
    # 3 channels x 5 rows of float32 = 60 bytes: padded with NaN to one 80-byte record; without
    # REFERENCE_LINE_END_U the all-NaN padding is not taken for a cross section
    z = np.arange(15, dtype=float).reshape(5, 3) * 1e-3
    path = write_crg(tmp_path / "b.crg", 0.0, 1.0, [-0.5, 0.0, 0.5], z, fmt="KRBI")
    text = path.read_bytes()
    assert (len(text) - text.index(b"$" * 20 + b"\n") - 21) % 80 == 0
    stripped = text.replace(b"REFERENCE_LINE_END_U = 4.0\n", b"")
    (tmp_path / "c.crg").write_bytes(stripped)
    np.testing.assert_allclose(read_crg(tmp_path / "c.crg").z, z, rtol=1e-7)
