"""CLI smoke tests: help, list, run, demo, figures; bad input exits 2 with one line."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from vehdyn.cli import main


def test_help_lists_commands(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--help"]) == 0  # argparse's exit is caught: main returns the status
    out = capsys.readouterr().out
    for cmd in ("run", "demo", "figures", "list"):
        assert cmd in out


def test_list(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    assert "single_track_lag" in out
    assert "step_steer" in out


def test_run_builtin_scenario(tmp_path: Path) -> None:
    out = tmp_path / "o"
    assert main(["run", "step_steer", "--out", str(out)]) == 0
    for name in ("step_steer.csv", "step_steer.json", "step_steer.png", "summary.txt"):
        assert (out / name).is_file()
    # never overwritten silently
    assert main(["run", "step_steer", "--out", str(out)]) == 2
    assert main(["run", "step_steer", "--out", str(out), "--overwrite"]) == 0


def test_bad_scenario_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(tmp_path / "missing.yaml"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].startswith("vehdyn run: error:")
    assert not (tmp_path / "o").exists()


def test_figures_unknown_chapter(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["figures", "--chapter", "99", "--out", str(tmp_path / "f")]) == 2
    assert "chapter 99: nothing implemented" in capsys.readouterr().err
    assert not (tmp_path / "f").exists()


def test_demo_step_steer_module(tmp_path: Path) -> None:
    from vehdyn.demos import step_steer

    lines = step_steer.run(tmp_path)
    assert any("steady yaw rate" in s for s in lines)
    assert (tmp_path / "step_steer.png").is_file()


def test_console_script_entry_point() -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "vehdyn.cli.main", "--help"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0
    assert "figures" in proc.stdout


def _interrupt(tmp_path: Path, argv: list[str], wait_s: float) -> tuple[int, str, float]:
    """Start ``vehdyn ARGV`` (the console entry point), wait until its temporary output folder
    exists and ``wait_s`` more, send SIGINT; (exit code, stderr, seconds to exit)."""
    import os
    import signal
    import time

    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2] / "src")}
    cmd = [sys.executable, "-c", "from vehdyn.cli import console_main; console_main()", *argv]
    proc = subprocess.Popen(
        cmd, cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        deadline = time.monotonic() + 120.0  # start-up and loading on a busy 2-core machine
        while not list(tmp_path.glob(".out.*.partial")):  # the work is under way
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "the command did not start"
            time.sleep(0.05)
        time.sleep(wait_s)
        t0 = time.monotonic()
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
        reaction = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
    return proc.returncode, err, reaction


def test_ctrl_c_during_a_long_run_exits_130_and_leaves_nothing(tmp_path: Path) -> None:
    """SIGINT while ``vehdyn run`` computes (a compiled call that would take minutes): one clear
    line, exit code 130 at once, no output folder and no temporary folder left behind."""
    sc = tmp_path / "long.yaml"
    sc.write_text(
        "model: single_track_lag\npreset: compact_car\n"
        "x0: {v_y: 0.0, r: 0.0, F_y1: 0.0, F_y2: 0.0}\n"
        "inputs: {delta: 0.01}\n"
        # 1e9 steps: minutes of computing on any machine; the result stays small
        "simulation: {t_end: 1000000.0, dt: 0.001, method: rk4, save_every: 1000000}\n"
    )
    argv = ["--no-cache", "run", str(sc), "--out", str(tmp_path / "out")]
    # past the compilation (~2 s): inside the compiled loop, where Ctrl-C used to wait
    rc, err, reaction = _interrupt(tmp_path, [*argv, "--max-steps", "2000000000"], 4.0)
    assert rc == 130, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert lines == ["vehdyn run: interrupted (Ctrl-C); no output was written or moved into place"]
    assert reaction < 10.0  # at once, not after the run (minutes)
    assert not (tmp_path / "out").exists()
    assert not list(tmp_path.glob(".out.*"))  # the temporary folder is removed too


def test_ctrl_c_during_figures_leaves_no_half_written_folder(tmp_path: Path) -> None:
    """Any long command: ``vehdyn figures --chapter 5`` (minutes of optimisations, writing
    figures into its temporary folder as it goes) interrupted after its first seconds."""
    argv = ["--no-cache", "figures", "--chapter", "5", "--out", str(tmp_path / "out")]
    rc, err, reaction = _interrupt(tmp_path, argv, 4.0)
    assert rc == 130, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert lines == [
        "vehdyn figures: interrupted (Ctrl-C); no output was written or moved into place"
    ]
    assert reaction < 10.0
    assert not (tmp_path / "out").exists()
    assert not list(tmp_path.glob(".out.*"))


def test_exists_messages_name_the_cli_option(tmp_path: Path, capsys) -> None:
    """An existing output is refused naming ``--overwrite`` (the CLI's option), not only the
    Python keyword; no message in the package says "pass overwrite=True" first."""
    import re

    src = Path(__file__).resolve().parents[2] / "src" / "vehdyn"
    offenders = [
        f"{p.relative_to(src)}:{i}"
        for p in src.rglob("*.py")
        for i, line in enumerate(p.read_text().splitlines(), 1)
        if re.search(r"pass overwrite=True|use overwrite=True", line)
    ]
    assert offenders == []
    road = tmp_path / "r.csv"
    argv = ["road", "generate", "--class", "A", "--length", "20", "--out", str(road)]
    assert main(argv) == 0
    capsys.readouterr()
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert "--overwrite" in err, err
    assert "\n" not in err, err
    (tmp_path / "o").mkdir()
    (tmp_path / "o" / "x").write_text("x")
    assert main(["run", "step_steer", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert "pass --overwrite" in err, err
    assert "\n" not in err, err
