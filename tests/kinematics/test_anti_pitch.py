"""Anti-dive / anti-lift / anti-squat channels of the travel sweep (section 3.4.5)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.kinematics.conftest import TRAVEL
from vehdyn.core.errors import ParameterError
from vehdyn.kinematics import AntiPitchParams, ArmHardpoints, sweep_travel, with_anti_pitch
from vehdyn.kinematics.tables import lookup_channel, table_from_sweep

R = 0.3  # static tire radius [m]
L, H = 2.7, 0.55  # wheelbase, centre-of-gravity height [m]


def _trailing_arm(pivot_x: float) -> ArmHardpoints:
    """Trailing arm about a y-axis through (pivot_x, 0.35) m, wheel centre (0, 0.75, 0.3) m."""
    return ArmHardpoints(
        pivot_a=[pivot_x, 0.2, 0.35],
        pivot_b=[pivot_x, 0.6, 0.35],
        wheel_center=[0.0, 0.75, R],
        spring_body=[0.0, 0.5, 0.6],
        spring_arm=[0.0, 0.5, 0.3],
        damper_body=[0.05, 0.5, 0.6],
        damper_arm=[0.05, 0.5, 0.3],
        toe0=0.0,
        camber0=0.0,
        r_static=R,
        kind="trailing_arm",
    )


def _anti(axle: str, brake: float, drive: float) -> AntiPitchParams:
    return AntiPitchParams(
        axle=axle,
        wheelbase=L,
        cg_height=H,
        brake_fraction=brake,
        drive_fraction=drive,
        brake_point="contact_point",
        drive_point="wheel_centre",
    )


def test_rear_trailing_arm_by_hand() -> None:
    """Rear arm pivoting 0.4 m ahead of the wheel at 0.35 m height: the pitch pole is the
    pivot.  A point r = (x, z) - pivot moves with dx/dz = -z/x, so at the design position
    dx_P/dz = -(-0.35)/(-0.4) = -0.875, dx_C/dz = -(-0.05)/(-0.4) = -0.125, and with
    σ = -1 (rear): anti-lift = 100·0.875·(2.7/0.55)·0.3 = 128.86 %, anti-squat (half-shaft
    drive, all wheels' drive on this axle) = 100·0.125·(2.7/0.55)·1.0 = 61.36 %."""
    s = sweep_travel(_trailing_arm(0.4), TRAVEL, anti=_anti("rear", 0.3, 1.0))
    i0 = TRAVEL.size // 2
    assert s["anti_brake"][i0] == pytest.approx(100 * 0.875 * L / H * 0.3, rel=1e-12)
    assert s["anti_drive"][i0] == pytest.approx(100 * 0.125 * L / H * 1.0, rel=1e-12)
    # over the travel: the same construction with the moved wheel centre (the arm keeps the
    # disc vertical, so the contact point stays R below the wheel centre)
    dx = s["wc_x"] - 0.4
    tan_p = -(s["wc_z"] - R - 0.35) / dx
    tan_c = -(s["wc_z"] - 0.35) / dx
    # (tolerance: Newton closure 1e-13 m over 0.4 m lever arms; anti_drive crosses zero where
    # the wheel centre passes the pivot height, hence an absolute 1e-9 % as well)
    np.testing.assert_allclose(s["anti_brake"], -100 * tan_p * L / H * 0.3, rtol=1e-10)
    np.testing.assert_allclose(s["anti_drive"], -100 * tan_c * L / H * 1.0, rtol=1e-10, atol=1e-9)
    # slopes: the same linear map of the tan_pitch slopes; channels go into tables
    k = -100 * L / H * 0.3
    np.testing.assert_allclose(s.slopes["anti_brake"], k * s.slopes["tan_pitch_P"], rtol=1e-14)
    table = table_from_sweep(s)
    assert "anti_brake" in table.names
    assert float(lookup_channel(table, "anti_drive", 0.0)) == pytest.approx(
        s["anti_drive"][i0], rel=1e-12
    )
    assert table.units.split(", ")[table.names.index("anti_brake")] == "%"


def test_front_axle_sign_and_zero_fraction() -> None:
    """The mirrored layout on a front axle (pivot 0.4 m behind): anti-dive is positive with
    the same magnitude; a zero drive share gives no anti-lift in driving."""
    s = sweep_travel(_trailing_arm(-0.4), TRAVEL)
    a = with_anti_pitch(s, _anti("front", 0.7, 0.0))
    i0 = TRAVEL.size // 2
    assert a["anti_brake"][i0] == pytest.approx(100 * 0.875 * L / H * 0.7, rel=1e-12)
    np.testing.assert_array_equal(a["anti_drive"], 0.0)
    assert a.channels[-2:] == ("anti_brake", "anti_drive")
    assert "anti_brake" not in s.channels  # the input sweep is unchanged


def test_validation() -> None:
    with pytest.raises(ParameterError, match=r"AntiPitchParams\.axle"):
        _anti("middle", 0.5, 0.5)
    with pytest.raises(ParameterError, match=r"AntiPitchParams\.brake_fraction"):
        _anti("front", 1.5, 0.5)


def test_cli_anti_channels(tmp_path, capsys) -> None:
    from vehdyn.cli.main import main
    from vehdyn.kinematics import load_table

    anti = tmp_path / "anti.yaml"
    anti.write_text(
        "type: AntiPitchParams\nprovenance: test vehicle\nparams:\n  axle: rear\n"
        "  wheelbase: 2.7\n  cg_height: 0.55\n  brake_fraction: 0.3\n  drive_fraction: 1.0\n"
        "  brake_point: contact_point\n  drive_point: wheel_centre\n"
    )
    out = tmp_path / "kin"
    name = "sedan_rear_semi_trailing_arm"
    args = ["kinematics", name, "--out", str(out), "--points", str(TRAVEL.size)]
    assert main([*args, "--anti", str(anti)]) == 0
    table = load_table(out / f"{name}_travel")
    assert table.names[-2:] == ("anti_brake", "anti_drive")
    assert "anti_drive" in capsys.readouterr().out
