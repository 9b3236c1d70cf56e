"""Files written whole or not at all."""

from __future__ import annotations

import os
import tempfile
import tomllib
from pathlib import Path


def parse_toml(text: str, where: str) -> dict:
    """TOML text as a dict; a syntax error is a ValueError that starts with ``where``."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{where}: not valid TOML: {exc}") from None


def default_mode() -> int:
    """The permissions a plain ``open(path, "w")`` would give: 0o666 less the umask
    (mkstemp's temporary files are 0o600, which a rename would carry over)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def atomic_write(path: str | os.PathLike, data: bytes | str) -> Path:
    """Write to a temporary file beside ``path`` and rename it over: whole or not at all."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, mode) as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, default_mode())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return path


def check_target(path: str | os.PathLike, field: str) -> Path:
    """Refuse, before any work is done, an output path that cannot be written as a file: a
    directory, or a path below an existing file.  The error names ``field`` (the argument)."""
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{field}: {path} is a directory; give a file name")
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"{field}: cannot write {path}: {parent} is not a directory")
            if not os.access(parent, os.W_OK | os.X_OK):
                raise ValueError(f"{field}: cannot write {path}: {parent} is not writable")
            break
    return path


def check_folder(path: str | os.PathLike, field: str) -> Path:
    """Like :func:`check_target` for an output folder: it may exist (as a folder) or not."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ValueError(f"{field}: {path} exists and is not a directory")
    if not path.exists():
        check_target(path, field)
    return path
