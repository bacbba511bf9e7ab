"""Output folders: never overwrite what a user wrote without being told to."""

from __future__ import annotations

from pathlib import Path

from vehdyn.core.errors import ConfigError

__all__ = ["check_writable_file", "prepare_output_dir"]


def prepare_output_dir(path: str | Path, *, overwrite: bool = False) -> Path:
    """Create ``path``; refuse an existing non-empty folder unless ``overwrite`` is set.

    With ``overwrite=True`` files of the same name are replaced; other files are left alone.
    """
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"output path {out} exists and is not a directory")
    if out.is_dir() and any(out.iterdir()) and not overwrite:
        raise ConfigError(
            f"output directory {out} exists and is not empty; pass --overwrite or choose another"
        )
    out.mkdir(parents=True, exist_ok=True)
    return out


def check_writable_file(path: Path, *, overwrite: bool) -> None:
    """Refuse to replace an existing file unless ``overwrite`` is set."""
    if path.exists() and not overwrite:
        raise ConfigError(f"file {path} exists; pass overwrite=True to replace it")
