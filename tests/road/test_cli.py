"""``vehdyn road`` generate / inspect / plot, and the chapter-6 reproduction rows."""

import numpy as np
import pytest

from vehdyn.cli.main import main
from vehdyn.road import load_height_map, load_profile, read_crg


def test_generate_inspect_plot(tmp_path, capsys):
    track = tmp_path / "t.csv"
    assert (
        main(
            [
                "road",
                "generate",
                "--class",
                "C",
                "--seed",
                "3",
                "--length",
                "200",
                "--out",
                str(track),
            ]
        )
        == 0
    )
    tr = load_profile(track)
    assert np.size(tr.heights) == 4001
    assert main(["road", "inspect", str(track), "--class", "C"]) == 0
    out = capsys.readouterr().out
    assert "ISO 8608 class C" in out
    # same seed, same file content; an existing file needs --overwrite
    assert (
        main(
            [
                "road",
                "generate",
                "--class",
                "C",
                "--seed",
                "3",
                "--length",
                "200",
                "--out",
                str(track),
            ]
        )
        == 2
    )
    assert "exists" in capsys.readouterr().err
    surf = tmp_path / "s.npz"
    assert (
        main(
            [
                "road",
                "generate",
                "--S0",
                "4e-6",
                "--kind",
                "surface",
                "--length",
                "20",
                "--width",
                "2",
                "--spacing",
                "0.1",
                "--out",
                str(surf),
            ]
        )
        == 0
    )
    assert np.shape(load_height_map(surf).z) == (201, 21)
    crg = tmp_path / "s.crg"
    assert (
        main(
            [
                "road",
                "generate",
                "--class",
                "B",
                "--kind",
                "surface",
                "--length",
                "20",
                "--width",
                "2",
                "--spacing",
                "0.1",
                "--out",
                str(crg),
            ]
        )
        == 0
    )
    assert read_crg(crg).z.shape == (201, 21)
    two = tmp_path / "two.csv"
    assert (
        main(
            [
                "road",
                "generate",
                "--class",
                "D",
                "--kind",
                "tracks",
                "--length",
                "100",
                "--out",
                str(two),
            ]
        )
        == 0
    )
    assert main(["road", "plot", str(two), "--out", str(tmp_path / "p")]) == 0
    assert (tmp_path / "p" / "psd.png").is_file()
    assert main(["road", "plot", str(crg), "--class", "B", "--out", str(tmp_path / "q")]) == 0
    assert (tmp_path / "q" / "surface.png").is_file()


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["generate", "--class", "Q", "--out", "x.csv"], "ISO 8608 class = 'Q'"),
        (
            ["generate", "--S0=-1e-6", "--out", "x.csv"],
            "argument --S0: -1e-06 m^3: expected a value in (0, 0.01]",
        ),
        (["generate", "--out", "x.csv"], "expected --class A...H or --S0"),
        (
            ["generate", "--class", "C", "--kind", "tracks", "--out", "x.npz"],
            "expected a .csv output file",
        ),
        (["inspect", "missing.csv"], "file not found"),
    ],
)
def test_cli_errors(tmp_path, monkeypatch, capsys, argv, message):
    monkeypatch.chdir(tmp_path)
    assert main(["road", *argv]) == 2
    assert message in capsys.readouterr().err


def test_chapter6_reproduction(tmp_path, monkeypatch):
    from vehdyn.textbook import ch6_axles, ch6_coach, ch6_handling, run_chapter

    # the random road of 6.1.3.1 only: the 3-D handling runs of 6.1-6.3 (minutes of vehicle
    # compiles) are checked by tests/textbook/test_ch6_handling.py and test_ch6_coach_axles.py
    # (manual; stand-in runs in the suite)
    monkeypatch.setattr(ch6_handling, "reproduce", lambda rep: None)
    monkeypatch.setattr(ch6_axles, "reproduce", lambda rep: None)
    monkeypatch.setattr(ch6_coach, "reproduce", lambda rep: None)
    rep = run_chapter(6, tmp_path)
    rows = {r["item"]: r for r in rep.rows}
    assert float(rows["ISO class C: Gd(n0)"]["computed"]) == pytest.approx(256e-6)
    assert float(rows["ISO class C: S0 (w = 2)"]["computed"]) == pytest.approx(16.1e-6, rel=5e-3)
    ms = rows["mean square, Eq. (6.8), band 0.063-62.8 rad/m"]
    assert float(ms["computed"]) == pytest.approx(float(ms["reference"]), rel=1e-5)
    # fitted from one 1 km realisation: the PSD estimate scatters by a few per cent
    assert float(rows["fitted waviness w"]["computed"]) == pytest.approx(2.0, abs=0.1)
    assert (tmp_path / "fig6_4_track_irregularities.png").is_file()


def _sine_csv(path, wavelength, amplitude=0.01, n=2000, ds=0.05):
    s = ds * np.arange(n)
    z = amplitude * np.sin(2 * np.pi * s / wavelength)
    path.write_text("s,z\n" + "".join(f"{a:.2f},{b:.6f}\n" for a, b in zip(s, z, strict=True)))
    return path


@pytest.mark.parametrize("wavelength", [0.3, 0.5, 10.0])
def test_inspect_accepts_periodic_profiles(tmp_path, capsys, wavelength):
    """A washboard (short wavelength: PSD rising over the fit band, fitted w < 0) is a valid
    profile: inspected, its line fit reported and classified with w = 2, never refused."""
    f = _sine_csv(tmp_path / "p.csv", wavelength)
    assert main(["road", "inspect", str(f)]) == 0
    out = capsys.readouterr().out
    assert "ISO 8608 class" in out
    assert ("rising with the frequency" in out) == (wavelength < 1.0)


def test_inspect_accepts_a_flat_profile(tmp_path, capsys):
    f = _sine_csv(tmp_path / "flat.csv", 1.0, amplitude=0.0)
    assert main(["road", "inspect", str(f)]) == 0
    assert "no PSD fit" in capsys.readouterr().out
