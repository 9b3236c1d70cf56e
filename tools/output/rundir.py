"""Result files written whole or not at all: a run folder published as a unit
(:class:`RunDir`), with its run id, content hashes and provenance (code version, machine).
"""

from __future__ import annotations

import hashlib
import os
import platform
import secrets
import shutil
import subprocess
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from .tables import to_json


# ----------------------------------------------------------------------------- run folders
def sha256_file(path: str | os.PathLike) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def sha256_text(text: str | bytes) -> str:
    return hashlib.sha256(text.encode() if isinstance(text, str) else text).hexdigest()


def code_version() -> str:
    """``git describe --always --dirty`` of the source tree when it is a git checkout, else
    the installed package's version."""
    root = Path(__file__).resolve().parents[1]
    if (root / ".git").exists():
        try:
            r = subprocess.run(
                ["git", "describe", "--always", "--dirty", "--tags"],
                cwd=root,
                capture_output=True,
                text=True,
                timeout=10,
            )
            if r.returncode == 0 and r.stdout.strip():
                return "git " + r.stdout.strip()
        except (OSError, subprocess.SubprocessError):
            pass
    try:
        return "stringsense " + version("stringsense")
    except PackageNotFoundError:
        return "unknown"


def machine() -> dict:
    """nproc, CPU model and load averages: the context of any absolute timing."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        load = [round(x, 2) for x in os.getloadavg()]
    except OSError:
        load = None
    return {"nproc": os.cpu_count(), "cpu": cpu, "load_1_5_15": load}


def pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


_ACTIVE: set[Path] = set()  # this process's unfinished run folders (never stale)


def owner_pid(name: str) -> int | None:
    """The pid in ``.<target>.d-<pid>-<token>`` / ``.<target>.link-<pid>-<token>``."""
    try:
        return int(name.rsplit("-", 2)[-2])
    except (ValueError, IndexError):
        return None


def clean_stale(target: Path) -> list[Path]:
    """Remove the temporary folders and links that runs writing ``target`` left behind when
    they were killed (SIGKILL gives no chance to clean up): every ``.<name>.d-*`` and
    ``.<name>.link-*`` beside it that ``target`` does not point to and whose writer process is
    gone.  Returns what was removed."""
    target = Path(target)
    parent = target.parent
    if not parent.is_dir():
        return []
    current = None
    if target.is_symlink():
        current = (parent / os.readlink(target)).resolve()
    removed = []
    for kind in ("d", "link"):
        for p in parent.glob(f".{target.name}.{kind}-*"):
            if p.resolve() == current or p.absolute() in _ACTIVE:
                continue
            pid = owner_pid(p.name)
            if pid is not None and pid != os.getpid() and pid_alive(pid):
                continue  # a concurrent run still writing
            if p.is_symlink() or p.is_file():
                p.unlink(missing_ok=True)
            else:
                shutil.rmtree(p, ignore_errors=True)
            removed.append(p)
    return removed


class RunDir:
    """A run's files, published as a unit.

    Everything is written into a hidden folder ``.<name>.d-<pid>-<token>`` beside the target;
    :meth:`commit` writes ``manifest.json`` (the run id and the sha256 of every result file)
    and then points the symlink ``<name>`` at the folder with one atomic rename, so a reader
    sees the old complete set or the new one, never a mix.  Leaving the ``with`` block
    without a commit (an error, Ctrl-C, SIGTERM through :func:`tools.cli.main`) removes the
    folder; a folder left by SIGKILL is removed by the next run (:func:`clean_stale`).
    Files listed in ``volatile`` (timings, recordings) are listed in the manifest without a
    hash, so re-running a scenario gives bit-identical result files and manifest.
    """

    MANIFEST = "manifest.json"

    def __init__(self, target: str | os.PathLike):
        self.target = Path(target)
        if self.target.name in ("", ".", ".."):
            raise ValueError(f"--out: needs a folder name, got {str(target)!r}")
        if (self.target.exists() or self.target.is_symlink()) and self._ours() is None:
            raise ValueError(
                f"--out: {self.target} exists and is not a run folder made by stringsense "
                "(a symlink to .<name>.d-* beside it); choose another --out or remove it"
            )
        self.files: dict[str, bool] = {}  # name -> hashed (result) or volatile
        self.path: Path | None = None
        self.committed = False

    def _ours(self) -> Path | None:
        """The folder the target links to, if it is one of ours (``.<name>.d-*`` beside it);
        only such a folder is ever removed when a new run replaces it."""
        if not self.target.is_symlink():
            return None
        link = os.readlink(self.target)
        if "/" in link or not link.startswith(f".{self.target.name}.d-"):
            return None
        return (self.target.parent / link).resolve()

    def __enter__(self) -> RunDir:
        self.target.parent.mkdir(parents=True, exist_ok=True)
        clean_stale(self.target)
        token = secrets.token_hex(4)
        self.path = self.target.parent / f".{self.target.name}.d-{os.getpid()}-{token}"
        self.path.mkdir()
        _ACTIVE.add(self.path.absolute())
        return self

    def __exit__(self, *exc) -> None:
        if self.path is not None:
            _ACTIVE.discard(self.path.absolute())
            if not self.committed:
                shutil.rmtree(self.path, ignore_errors=True)

    def file(self, name: str, volatile: bool = False) -> Path:
        """A path inside the run folder for a file another writer fills (a recording)."""
        if "/" in name or name.startswith(".") or name == self.MANIFEST:
            raise ValueError(f"run file name: plain and not hidden, got {name!r}")
        self.files[name] = not volatile
        return self.path / name

    def write(self, name: str, data: str | bytes, volatile: bool = False) -> Path:
        p = self.file(name, volatile)
        # no temporary file per file here: the whole folder is published at once
        with open(p, "wb" if isinstance(data, bytes) else "w") as f:
            f.write(data)
        return self.published(name)

    def published(self, name: str) -> Path:
        """Where ``name`` will be once the run is committed."""
        return self.target / name

    def commit(self, manifest: dict) -> Path:
        """Write the manifest, fsync, and publish the folder by renaming a symlink over the
        target (atomic on POSIX); then remove the previous run's folder."""
        missing = [n for n in self.files if not (self.path / n).exists()]
        if missing:
            raise RuntimeError(f"run folder: expected files were not written: {missing}")
        doc = dict(manifest)
        doc["files"] = {n: sha256_file(self.path / n) for n in sorted(self.files) if self.files[n]}
        doc["volatile_files"] = sorted(n for n in self.files if not self.files[n])
        with open(self.path / self.MANIFEST, "w") as f:
            f.write(to_json(doc) + "\n")
        for n in [*self.files, self.MANIFEST]:
            fd = os.open(self.path / n, os.O_RDONLY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)
        old = self._ours()
        link = self.target.parent / f".{self.target.name}.link-{os.getpid()}-{secrets.token_hex(4)}"
        os.symlink(self.path.name, link)
        try:
            os.replace(link, self.target)
        except BaseException:
            link.unlink(missing_ok=True)
            raise
        self.committed = True
        _ACTIVE.discard(self.path.absolute())
        if old is not None and old != self.path.resolve():
            shutil.rmtree(old, ignore_errors=True)
        return self.target
