"""SimResult: pandas view, save/load round trip, overwrite protection, plotting."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tests.core.models import OSCILLATOR, OscParams
from vehdyn import ConfigError, SimResult, VehdynError, simulate, simulate_batch, vary

P = OscParams(m=1.0, c=100.0, d=2.0)


@pytest.fixture(scope="module")
def result() -> SimResult:
    return simulate(OSCILLATOR, P, [0.01, 0.0], {"F": 1.0}, t_end=0.5, dt=1e-3, save_every=5)


def test_to_pandas(result: SimResult) -> None:
    df = result.to_pandas()
    assert list(df.columns) == ["z", "v", "F", "a", "E"]
    assert df.index.name == "t"
    assert df.attrs["units"]["a"] == "m/s^2"
    np.testing.assert_array_equal(df["v"].to_numpy(), result["v"])


def test_unknown_channel_lists_known(result: SimResult) -> None:
    with pytest.raises(VehdynError, match="known: z, v, F, a, E"):
        result["nope"]


def test_save_load_round_trip_exact(result: SimResult, tmp_path: Path) -> None:
    path = result.save(tmp_path / "run")
    assert path.name == "run.csv"
    assert (tmp_path / "run.json").is_file()
    back = SimResult.load(path)
    for name in ("t", "x", "u", "y"):
        np.testing.assert_array_equal(getattr(back, name), getattr(result, name))
    assert back.states == result.states
    assert back.units == result.units
    assert back.dt == result.dt


def test_save_never_overwrites_silently(result: SimResult, tmp_path: Path) -> None:
    result.save(tmp_path / "a.csv")
    with pytest.raises(ConfigError, match="exists"):
        result.save(tmp_path / "a.csv")
    result.save(tmp_path / "a.csv", overwrite=True)


def test_batch_round_trip(tmp_path: Path) -> None:
    b = simulate_batch(
        OSCILLATOR,
        vary(P, c=[10.0, 20.0]),
        [0.01, 0.0],
        {"F": 0.0},
        t_end=0.2,
        dt=1e-3,
        save_every=10,
        batch_params=True,
    )
    back = SimResult.load(b.save(tmp_path / "batch.csv"))
    np.testing.assert_array_equal(back.x, b.x)
    assert back.batch_shape == (2,)
    np.testing.assert_array_equal(back.success, [True, True])


def test_load_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="not found"):
        SimResult.load(tmp_path / "nothing.csv")


def test_plot(result: SimResult) -> None:
    fig = result.plot(["z", "a"])
    assert len(fig.axes) == 2
    assert fig.axes[1].get_ylabel() == "a [m/s^2]"
    import matplotlib.pyplot as plt

    plt.close(fig)
