"""Scale-out on dask.distributed (optional extra ``.[cluster]``).

:func:`executor` gives a ``map_fn(fn, items) -> list`` for the design sweeps and the scenario
chunks: serial in-process, a LocalCluster of worker processes (``workers=N``), or an existing
scheduler (``scheduler=ADDRESS``).  Chunks are independent and deterministic, so the results
equal the serial run's; a task lost with its worker is re-run by dask on another worker.
"""

from __future__ import annotations

import contextlib
import itertools
from collections.abc import Callable, Iterator, Sequence

MapFn = Callable[[Callable, Sequence], list]


def serial_map(fn: Callable, items: Sequence, progress: Callable[[], None] | None = None) -> list:
    out = []
    for x in items:
        out.append(fn(x))
        if progress is not None:
            progress()
    return out


def _dask():
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - depends on the install
        raise ValueError(
            "--workers/--scheduler: dask.distributed is not installed; "
            "pip install 'stringsense[cluster]'"
        ) from None
    return Client, LocalCluster


def client_map(client) -> MapFn:
    """map_fn over a dask Client: one task per item, results in order; each task may be
    retried twice (a worker that dies takes its running tasks with it).  ``progress()`` is
    called once per finished item."""
    from dask.distributed import as_completed

    def run(fn: Callable, items: Sequence, progress: Callable[[], None] | None = None) -> list:
        futures = client.map(fn, list(items), pure=False, retries=2)
        if progress is not None:
            for _ in as_completed(futures):
                progress()
        return client.gather(futures)

    run.client = client  # for callers that need the cluster itself (tests, dashboards)
    return run


@contextlib.contextmanager
def executor(
    workers: int | None = None, scheduler: str | None = None, timeout: float = 10.0
) -> Iterator[MapFn]:
    """A map_fn: serial, a LocalCluster of ``workers`` processes, or the scheduler at
    ``scheduler`` (e.g. ``tcp://host:8786``).  Closes what it opened."""
    if workers is not None and scheduler is not None:
        raise ValueError("--workers, --scheduler: give one of them, not both")
    if scheduler is not None and not (
        isinstance(timeout, int | float) and not isinstance(timeout, bool) and 0 < timeout < 1e6
    ):
        # dask parses the timeout as a time string: -1 and nan give unrelated errors
        raise ValueError(f"--connect-timeout: must be > 0 s and finite, got {timeout!r}")
    if workers is None and scheduler is None:
        yield serial_map
        return
    Client, LocalCluster = _dask()
    if scheduler is not None:
        try:
            client = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError) as exc:
            raise ValueError(
                f"--scheduler: cannot reach a dask scheduler at {scheduler!r} within "
                f"{timeout:g} s ({type(exc).__name__}: {exc})"
            ) from None
        try:
            yield client_map(client)
        finally:
            client.close()
        return
    if not (isinstance(workers, int) and workers >= 1):
        raise ValueError(f"--workers: must be an integer >= 1, got {workers!r}")
    cluster = LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=40,
    )
    client = Client(cluster)
    try:
        yield client_map(client)
    finally:
        client.close()
        cluster.close()


# ----------------------------------------------------------------------------- scenarios
def split_scenario(sc, n_chunks: int) -> list:
    """The scenario's steps cut into at most ``n_chunks`` scenarios of whole step groups (the
    groups that settle from their own start), in order."""
    import dataclasses

    groups: list[list] = []
    for st in sc.steps:
        if groups and groups[-1][0].group == st.group and st.group:
            groups[-1].append(st)
        else:
            groups.append([st])
    n = max(1, min(int(n_chunks), len(groups)))
    bounds = [round(i * len(groups) / n) for i in range(n + 1)]
    return [
        dataclasses.replace(
            sc, steps=[s for g in groups[a:b] for s in g], variants=[], name=sc.name
        )
        for a, b in itertools.pairwise(bounds)
        if b > a
    ]


class _ScenarioTask:
    """Picklable: runs one chunk of a scenario on a fresh robot (seed + chunk index)."""

    def __init__(self, noise: bool, seed: int):
        self.noise, self.seed = noise, seed

    def __call__(self, item):
        from tools.scenarios.runner import run_scenario

        k, sc = item
        return run_scenario(sc, noise=self.noise, seed=self.seed + k, progress=False)


def run_scenario_chunks(sc, map_fn: MapFn, n_chunks: int, noise: bool = True, seed: int = 0):
    """Run a scenario as independent chunks of step groups (each settles from the unloaded
    robot and warm-starts its estimators afresh) and merge them into one RunResult; the
    same chunks give the same result serially or on a cluster."""
    import dataclasses

    import numpy as np

    parts = split_scenario(sc, n_chunks)
    res = map_fn(_ScenarioTask(noise, seed), list(enumerate(parts)))
    offsets = np.cumsum([0] + [len(part.steps) for part in parts[:-1]])
    return dataclasses.replace(
        res[0],
        index=np.concatenate([r.index + o for r, o in zip(res, offsets, strict=True)]),
        labels=[x for r in res for x in r.labels],
        groups=[x for r in res for x in r.groups],
        errors=np.concatenate([r.errors for r in res]),
        converged=np.concatenate([r.converged for r in res]),
        measured=np.concatenate([r.measured for r in res]),
        skipped=[
            {**sk, "index": sk["index"] + int(o)}
            for r, o in zip(res, offsets, strict=True)
            for sk in r.skipped
        ],
        solve_s=np.concatenate([r.solve_s for r in res]),
    )
