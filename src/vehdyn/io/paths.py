"""Input files and output folders: strict text, atomic outputs, never overwrite unasked.

* :func:`read_text` reads a text file as strict UTF-8 and refuses binary files (NUL bytes) and
  files above :data:`MAX_TEXT_BYTES`, in one line naming the file.
* :func:`atomic_output_dir` / :func:`atomic_output_file` write into a temporary folder/file next
  to the target and move it into place only when the block succeeds: a failing command leaves
  neither a new folder nor a half-written file behind.
* The checks name the CLI option (``--out``, ``--overwrite``) when the caller passes ``option``.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from vehdyn.core.errors import ConfigError
from vehdyn.core.textfile import MAX_TEXT_BYTES, printable, read_text

__all__ = [
    "MAX_TEXT_BYTES",
    "atomic_output_dir",
    "atomic_output_file",
    "check_output_path",
    "check_writable_file",
    "prepare_output_dir",
    "printable",
    "read_text",
    "remove_partial_outputs",
]

#: Temporary outputs of the atomic writers still open (removed by :func:`remove_partial_outputs`
#: when a command is interrupted while its work goes on in another thread).
_PARTIAL: set[Path] = set()


def remove_partial_outputs() -> list[Path]:
    """Remove every temporary folder/file of an :func:`atomic_output_dir` or
    :func:`atomic_output_file` block not finished yet; returns them.  For an interrupted CLI
    command (Ctrl-C) whose work still runs in a worker thread (the block's own cleanup would
    come only when that work ends)."""
    removed = []
    for tmp in sorted(_PARTIAL):
        if tmp.is_dir():
            shutil.rmtree(tmp, ignore_errors=True)
        elif tmp.exists():
            tmp.unlink(missing_ok=True)
        removed.append(tmp)
        _PARTIAL.discard(tmp)
    return removed


def _bad_ancestor(path: Path) -> Path | None:
    """The first existing ancestor of ``path`` that is not a directory, else None."""
    for parent in reversed(path.absolute().parents):
        if parent.exists() and not parent.is_dir():
            return parent
    return None


def check_output_path(path: str | Path, *, kind: str, option: str = "--out") -> Path:
    """Refuse an output path that cannot hold a ``kind`` (``"folder"`` or ``"file"``)."""
    p = Path(path)
    if str(p) == "" or str(p).strip() == "":
        raise ConfigError(f"{option} = '': expected a {kind} name")
    bad = _bad_ancestor(p)
    if bad is not None:
        raise ConfigError(
            f"{option} = {printable(p)}: {printable(bad)} is a file, not a folder; choose another"
        )
    if kind == "file" and p.is_dir():
        raise ConfigError(f"{option} = {printable(p)}: is a directory, expected a file name")
    if kind == "folder" and p.exists() and not p.is_dir():
        raise ConfigError(f"{option} = {printable(p)}: exists and is not a directory")
    return p


def prepare_output_dir(path: str | Path, *, overwrite: bool = False) -> Path:
    """Create ``path``; refuse an existing non-empty folder unless ``overwrite`` is set.

    With ``overwrite=True`` files of the same name are replaced; other files are left alone.
    Prefer :func:`atomic_output_dir`, which leaves nothing behind when the writer fails.
    """
    out = check_output_path(path, kind="folder")
    if out.is_dir() and any(out.iterdir()) and not overwrite:
        raise ConfigError(
            f"output directory {printable(out)} exists and is not empty; pass --overwrite "
            "(overwrite=True in Python) or choose another"
        )
    out.mkdir(parents=True, exist_ok=True)
    return out


@contextlib.contextmanager
def atomic_output_dir(path: str | Path, *, overwrite: bool = False) -> Iterator[Path]:
    """Yield a temporary folder; on success its files move to ``path``, on failure it is removed.

    A new ``path`` appears only complete.  An existing non-empty ``path`` is refused unless
    ``overwrite``; then files of the same name are replaced and other files left alone.
    """
    out = check_output_path(path, kind="folder")
    if out.is_dir() and any(out.iterdir()) and not overwrite:
        raise ConfigError(
            f"output directory {printable(out)} exists and is not empty; pass --overwrite "
            "(overwrite=True in Python) or choose another"
        )
    anchor = next(p for p in out.absolute().parents if p.is_dir())
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name or 'out'}.", suffix=".partial", dir=anchor))
    _PARTIAL.add(tmp)
    try:
        yield tmp
        out.parent.mkdir(parents=True, exist_ok=True)
        if not out.exists():
            os.replace(tmp, out)
        else:
            for item in sorted(tmp.rglob("*")):
                rel = item.relative_to(tmp)
                dest = out / rel
                if item.is_dir():
                    if dest.exists() and not dest.is_dir():
                        raise ConfigError(f"output {printable(dest)}: exists and is not a folder")
                    dest.mkdir(exist_ok=True)
                else:
                    if dest.is_dir():
                        raise ConfigError(f"output {printable(dest)}: a folder is in the way")
                    os.replace(item, dest)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
        _PARTIAL.discard(tmp)


def check_writable_file(path: Path, *, overwrite: bool, option: str = "--out") -> None:
    """Refuse to replace an existing file unless ``overwrite`` is set (and a folder at all)."""
    check_output_path(path, kind="file", option=option)
    if path.exists() and not overwrite:
        raise ConfigError(
            f"file {printable(path)} exists; pass --overwrite (overwrite=True in Python) to "
            "replace it"
        )


@contextlib.contextmanager
def atomic_output_file(path: str | Path, *, overwrite: bool = False) -> Iterator[Path]:
    """Yield a temporary file name next to ``path``; it replaces ``path`` only on success.

    The temporary name keeps the suffix of ``path`` (writers choose the format by suffix).
    """
    p = Path(path)
    check_writable_file(p, overwrite=overwrite)
    anchor = next(a for a in p.absolute().parents if a.is_dir())
    fd, name = tempfile.mkstemp(prefix=f".{p.stem}.", suffix=f".partial{p.suffix}", dir=anchor)
    os.close(fd)
    tmp = Path(name)
    _PARTIAL.add(tmp)
    try:
        yield tmp
        p.parent.mkdir(parents=True, exist_ok=True)
        os.replace(tmp, p)
    finally:
        if tmp.exists():
            tmp.unlink()
        _PARTIAL.discard(tmp)
