"""Sampled roads: exactness of the interpolants, analytic gradients, files and bad input."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.core.errors import ConfigError, ParameterError
from vehdyn.road import (
    HeightMap,
    ProfileTrack,
    TwoTrackRoad,
    load_height_map,
    load_profile,
    save_height_map,
    save_profile,
)

XG = np.linspace(-2.0, 3.0, 11)  # dx = 0.5
YG = np.linspace(-1.0, 1.0, 9)  # dy = 0.25


def bilinear_fn(x, y):
    return 0.1 + 0.02 * x - 0.03 * y + 0.01 * x * y


def quadratic_fn(x, y):
    return 0.1 + 0.02 * x - 0.03 * y + 0.01 * x * y + 0.004 * x**2 - 0.006 * y**2


@pytest.fixture(scope="module")
def query():
    rng = np.random.default_rng(1)
    # inside the grid, one cell away from the border (Catmull-Rom needs both neighbours)
    return rng.uniform(-1.5, 2.5, 200), rng.uniform(-0.75, 0.75, 200)


def test_bilinear_reproduces_bilinear_functions(query):
    x, y = query
    hm = HeightMap.from_arrays(XG, YG, bilinear_fn(XG[:, None], YG[None, :]), method="bilinear")
    h, gx, gy = hm.height_and_gradient(x, y)
    np.testing.assert_allclose(h, bilinear_fn(x, y), atol=1e-14)
    np.testing.assert_allclose(gx, 0.02 + 0.01 * y, atol=1e-13)
    np.testing.assert_allclose(gy, -0.03 + 0.01 * x, atol=1e-13)


def test_bicubic_reproduces_quadratics(query):
    # Catmull-Rom interpolation is exact for polynomials up to degree 2 (per direction)
    x, y = query
    hm = HeightMap.from_arrays(XG, YG, quadratic_fn(XG[:, None], YG[None, :]), method="bicubic")
    h, gx, gy = hm.height_and_gradient(x, y)
    np.testing.assert_allclose(h, quadratic_fn(x, y), atol=1e-14)
    np.testing.assert_allclose(gx, 0.02 + 0.01 * y + 0.008 * x, atol=1e-13)
    np.testing.assert_allclose(gy, -0.03 + 0.01 * x - 0.012 * y, atol=1e-13)
    n = hm.normal(x, y)
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-14)


@pytest.mark.parametrize("method", ["bilinear", "bicubic"])
def test_analytic_gradient_equals_autodiff(method, query):
    rng = np.random.default_rng(2)
    hm = HeightMap.from_arrays(XG, YG, rng.normal(0, 0.01, (11, 9)), method=method)
    x, y = (jnp.asarray(q) for q in query)
    gx, gy = hm.gradient(x, y)
    ax = jax.vmap(jax.grad(lambda a, b: hm.height(a, b), argnums=0))(x, y)
    ay = jax.vmap(jax.grad(lambda a, b: hm.height(a, b), argnums=1))(x, y)
    np.testing.assert_allclose(gx, ax, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(gy, ay, rtol=1e-10, atol=1e-14)
    _h2, n2 = hm.height_and_normal(x, y)
    np.testing.assert_allclose(n2, hm.normal(x, y), rtol=1e-14)
    # outside the grid: edge value continued, zero slope
    h_out, gx_out, _ = hm.height_and_gradient(10.0, 0.0)
    assert float(gx_out) == 0.0
    assert float(h_out) == pytest.approx(float(hm.height(3.0, 0.0)))


def test_nodes_are_exact():
    rng = np.random.default_rng(3)
    z = rng.normal(0, 0.01, (11, 9))
    for method in ("bilinear", "bicubic"):
        hm = HeightMap.from_arrays(XG, YG, z, method=method)
        np.testing.assert_allclose(hm.height(XG[:, None], YG[None, :]), z, atol=1e-15)


def test_profile_track_and_eq_5_4():
    s = np.linspace(0.0, 10.0, 101)
    tr = ProfileTrack(s0=0.0, ds=0.1, heights=0.01 * s**2, method="cubic")
    q = jnp.linspace(0.5, 9.5, 7)
    np.testing.assert_allclose(tr.z(q), 0.01 * q**2, rtol=1e-12)
    np.testing.assert_allclose(tr.dz_ds(q), 0.02 * q, rtol=1e-12)
    np.testing.assert_allclose(tr.z_dot(q, 15.0), 15.0 * 0.02 * q, rtol=1e-12)
    lin = tr.replace(method="linear")
    np.testing.assert_allclose(jax.vmap(jax.grad(lin.z))(q), lin.dz_ds(q), rtol=1e-12)


def test_two_track_blend():
    road = TwoTrackRoad(
        x0=0.0,
        dx=1.0,
        z_left=np.full(5, 0.1),
        z_right=np.zeros(5),
        y_left=0.75,
        y_right=-0.75,
        mu=1.0,
        method="linear",
    )
    np.testing.assert_allclose(
        road.height(2.0, jnp.array([-2.0, -0.75, 0.0, 0.75, 2.0])), [0, 0, 0.05, 0.1, 0.1]
    )
    _, gy = road.gradient(2.0, 0.0)
    assert float(gy) == pytest.approx(0.1 / 1.5)
    np.testing.assert_allclose(road.track("left").z(1.5), 0.1)


def test_files_round_trip(tmp_path):
    rng = np.random.default_rng(4)
    hm = HeightMap.from_arrays(XG, YG, rng.normal(0, 0.01, (11, 9)), method="bicubic")
    for name in ("m.npz", "m.csv"):
        back = load_height_map(save_height_map(tmp_path / name, hm), method="bicubic")
        np.testing.assert_allclose(np.asarray(back.z), np.asarray(hm.z), rtol=1e-9, atol=1e-15)
        assert float(back.dx) == pytest.approx(0.5)
        assert float(back.y0) == pytest.approx(-1.0)
    np.save(tmp_path / "bare.npy", np.asarray(hm.z))
    bare = load_height_map(tmp_path / "bare.npy", dx=0.5, dy=0.25, x0=-2.0, y0=-1.0)
    np.testing.assert_array_equal(np.asarray(bare.z), np.asarray(hm.z))
    tr = ProfileTrack(s0=2.0, ds=0.05, heights=rng.normal(0, 0.01, 50), method="linear")
    back = load_profile(save_profile(tmp_path / "p.csv", tr, seed=3))
    np.testing.assert_allclose(np.asarray(back.heights), np.asarray(tr.heights), rtol=1e-9)
    two = TwoTrackRoad(
        x0=0.0,
        dx=0.1,
        z_left=rng.normal(0, 0.01, 30),
        z_right=rng.normal(0, 0.01, 30),
        y_left=0.8,
        y_right=-0.7,
        mu=1.0,
        method="linear",
    )
    back2 = load_profile(save_profile(tmp_path / "two.csv", two))
    assert float(back2.y_left) == 0.8
    assert float(back2.y_right) == -0.7
    np.testing.assert_allclose(np.asarray(back2.z_right), np.asarray(two.z_right), rtol=1e-9)


def test_bad_grids(tmp_path):
    z = np.zeros((11, 9))
    z[3, 4] = np.nan
    with pytest.raises(ParameterError, match=r"height z\[3, 4\] at x = -0.5 m, y = 0 m is nan"):
        HeightMap.from_arrays(XG, YG, z)
    with pytest.raises(ParameterError, match=r"HeightMap.z = nan \[m\]: expected a finite number"):
        HeightMap(x0=0.0, y0=0.0, dx=1.0, dy=1.0, z=z, mu=1.0, method="bilinear")
    with pytest.raises(ParameterError, match=r"HeightMap.method = 'nearest': expected one of"):
        HeightMap(x0=0.0, y0=0.0, dx=1.0, dy=1.0, z=np.zeros((3, 3)), mu=1.0, method="nearest")
    with pytest.raises(ParameterError, match=r"y grid lines: expected equally spaced"):
        HeightMap.from_arrays(XG, YG**3, np.zeros((11, 9)))
    (tmp_path / "nan.csv").write_text("x\\y,0,1,2\n0,0,0,0\n1,0,nan,0\n2,0,0,0\n")
    with pytest.raises(ConfigError, match=r"nan.csv: height z\[1, 1\] at x = 1 m, y = 1 m is nan"):
        load_height_map(tmp_path / "nan.csv")
    (tmp_path / "p.csv").write_text("s,q\n0,1\n1,2\n")
    with pytest.raises(ConfigError, match=r"expected 's,z' or 's,z_left,z_right'"):
        load_profile(tmp_path / "p.csv")
    with pytest.raises(ConfigError, match="file not found"):
        load_height_map(tmp_path / "none.npz")
