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
_INTERRUPTED: list[tuple[Path, bool]] = []  # (target, it holds a previous run) left unpublished


def interrupted_targets() -> list[tuple[Path, bool]]:
    """The run folders this process left without publishing (an error or an interrupt), each
    with whether the target keeps a previous complete run."""
    return list(_INTERRUPTED)


_MARK = "stringsense.run/"  # the manifest's "format" of a run folder this project made
_RENAME_EXCHANGE = 2  # renameat2 flag (Linux >= 3.15): swap two paths atomically


def owner_pid(name: str) -> int | None:
    """The pid in ``.<target>.<kind>-<pid>-<token>``."""
    try:
        return int(name.rsplit("-", 2)[-2])
    except (ValueError, IndexError):
        return None


def is_run_folder(path: Path) -> bool:
    """A real folder whose manifest says stringsense made it (only such a folder is ever
    replaced or removed by a new run)."""
    import json

    m = Path(path) / RunDir.MANIFEST
    if Path(path).is_symlink() or not m.is_file():
        return False
    try:
        return str(json.loads(m.read_text()).get("format", "")).startswith(_MARK)
    except (OSError, ValueError, AttributeError):
        return False


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one atomic step (renameat2 RENAME_EXCHANGE); False where the
    system does not offer it (then the caller renames twice).  Written with ctypes because
    neither os nor shutil exposes renameat2."""
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd = -100
    rc = fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), _RENAME_EXCHANGE)
    if rc != 0:
        err = ctypes.get_errno()
        if err in (22, 38, 95):  # EINVAL, ENOSYS, EOPNOTSUPP: not offered here
            return False
        raise OSError(err, os.strerror(err), str(b))
    return True


def clean_stale(target: Path) -> list[Path]:
    """Remove what runs writing ``target`` left behind when they were killed (SIGKILL gives
    no chance to clean up): every ``.<name>.d-*`` (a folder being written), ``.<name>.old-*``
    (a replaced run) and ``.<name>.link-*`` (older releases' links) beside it whose writer
    process is gone.  Returns what was removed."""
    target = Path(target)
    parent = target.parent
    if not parent.is_dir():
        return []
    current = None
    if target.is_symlink():  # a run folder of an older release: a link to .<name>.d-*
        current = (parent / os.readlink(target)).resolve()
    removed = []
    for kind in ("d", "old", "link"):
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
    """A run's files, published as a unit into a real folder.

    Everything is written into a hidden folder ``.<name>.d-<pid>-<token>`` beside the target;
    :meth:`commit` writes ``manifest.json`` (the run id and the sha256 of every result file),
    fsyncs, and puts the folder at ``<name>`` in one atomic step: where the target holds a
    previous run, the two are swapped (renameat2 RENAME_EXCHANGE) and the previous one,
    now hidden, is removed; else a plain rename.  A reader sees the old complete set or the
    new one, never a mix, and the target is a folder that ``cp -r`` and ``tar`` copy whole.
    Leaving the ``with`` block without a commit (an error, Ctrl-C, SIGTERM through
    :func:`tools.cli.main`) removes the folder and any parent folder it had to create; what a
    SIGKILL leaves is removed by the next run (:func:`clean_stale`).  Files listed as
    ``volatile`` (timings, recordings) are in the manifest without a hash, so re-running a
    scenario gives bit-identical result files and manifest.
    """

    MANIFEST = "manifest.json"

    def __init__(self, target: str | os.PathLike):
        self.target = Path(target)
        if self.target.name in ("", ".", ".."):
            raise ValueError(f"--out: needs a folder name, got {str(target)!r}")
        if self._occupied():
            raise ValueError(
                f"--out: {self.target} exists and is not a run folder made by stringsense "
                "(it has no stringsense manifest.json); choose another --out or remove it"
            )
        self.files: dict[str, bool] = {}  # name -> hashed (result) or volatile
        self.path: Path | None = None
        self.committed = False
        self.kept = self.target.exists() or self.target.is_symlink()  # a previous run
        self._made: list[Path] = []  # parent folders this run created

    def _occupied(self) -> bool:
        t = self.target
        if t.is_symlink():  # an older release's run: a link to .<name>.d-* beside it
            link = os.readlink(t)
            return "/" in link or not link.startswith(f".{t.name}.d-")
        return t.exists() and not is_run_folder(t)

    def __enter__(self) -> RunDir:
        missing = [p for p in [self.target.parent, *self.target.parent.parents] if not p.exists()]
        self.target.parent.mkdir(parents=True, exist_ok=True)
        self._made = missing  # innermost first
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
                _INTERRUPTED.append((self.target, self.kept))
                shutil.rmtree(self.path, ignore_errors=True)
                for p in self._made:  # an interrupted first run leaves no empty out/
                    try:
                        p.rmdir()
                    except OSError:
                        break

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
        """Write the manifest, fsync, and put the folder at the target in one atomic step
        (see the class docstring); then remove the previous run."""
        missing = [n for n in self.files if not (self.path / n).exists()]
        if missing:
            raise RuntimeError(f"run folder: expected files were not written: {missing}")
        doc = dict(manifest)
        doc.setdefault("format", _MARK + "1")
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
        t = self.target
        old: Path | None = None
        if t.is_symlink():  # an older release's link: replace it, then remove what it named
            old = (t.parent / os.readlink(t)).resolve()
            os.replace(self.path, t.parent / f".{t.name}.new-{os.getpid()}")
            t.unlink()
            os.replace(t.parent / f".{t.name}.new-{os.getpid()}", t)
        elif t.exists():
            if _exchange(self.path, t):
                old = self.path  # the previous run now sits at the hidden name
            else:
                old = t.parent / f".{t.name}.old-{os.getpid()}-{secrets.token_hex(4)}"
                os.replace(t, old)
                os.replace(self.path, t)
        else:
            os.replace(self.path, t)
        self.committed = True
        _ACTIVE.discard(self.path.absolute())
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        return t
