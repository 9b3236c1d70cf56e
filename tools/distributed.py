"""Scale-out on dask.distributed (optional extra ``.[cluster]``).

:func:`executor` gives a ``map_fn(fn, items) -> list`` for the design sweeps and the scenario
chunks: serial in-process, a LocalCluster of worker processes (``workers=N``), or an existing
scheduler (``scheduler=ADDRESS``).  Chunks are independent and deterministic, so the results
equal the serial run's; a task lost with its worker is re-run by dask on another worker.
"""

from __future__ import annotations

import contextlib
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
