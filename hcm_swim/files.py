"""Outputs written completely or not at all: to a temporary name beside the target, then renamed.

Every file hcm-swim writes (results, time series, plots, videos, rerun logs, MJCF, the assembly
cache) goes through here, so a run that fails or is interrupted never leaves a half-written file
under the target's name, only (at most) nothing.
"""

from __future__ import annotations

import contextlib
import os
import pathlib
import tempfile
from typing import Iterator


def file_mode() -> int:
    """rw for everyone the umask allows (mkstemp creates files 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def temp_beside(path: pathlib.Path, suffix: str | None = None) -> str:
    """A new, empty temporary file in ``path``'s folder (created if needed), ending in ``suffix``
    (default: ``path``'s; writers such as ffmpeg and matplotlib pick the format from it)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.",
                               suffix=path.suffix if suffix is None else suffix)
    os.close(fd)
    return tmp


def commit(tmp: str, path: pathlib.Path) -> None:
    """Gives the finished temporary file the usual permissions and renames it to ``path``."""
    os.chmod(tmp, file_mode())
    os.replace(tmp, path)


def discard(tmp: str) -> None:
    if os.path.exists(tmp):
        os.unlink(tmp)


@contextlib.contextmanager
def atomic_path(path: str | pathlib.Path, suffix: str | None = None) -> Iterator[str]:
    """Yields a temporary path to write; on success it becomes ``path``, on failure it is removed."""
    path = pathlib.Path(path)
    tmp = temp_beside(path, suffix)
    try:
        yield tmp
        commit(tmp, path)
    finally:
        discard(tmp)


def write_bytes(path: str | pathlib.Path, payload: bytes) -> None:
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        f.write(payload)
