"""Running a study: in process or on Dask, checkpointed, resumable, with progress.

:func:`run_study` groups the points by aerodynamic parameters, builds each group's models
once (a Dask task whose result stays on the workers: a worker fetches it once and keeps it
for every batch of points that needs it, and a lost copy is rebuilt from the task), sends the
points in batches, and appends each batch's records to the checkpoint as it completes
(:func:`distributed.as_completed`). Schedulers:

* ``"local"`` (default): an embedded :class:`distributed.LocalCluster` of worker *processes*,
  one thread each, one per core available to this process; nothing to start beforehand;
* ``"sync"``: everything in this process, no Dask needed (debugging, small studies);
* an address such as ``"tcp://10.0.0.5:8786"``, or a :class:`distributed.Client`: an existing
  cluster (``dask scheduler`` / ``dask worker``, Kubernetes, SLURM via dask-jobqueue...), whose
  workers must have aerorom installed.

Dask reschedules the tasks of a worker that dies; each batch is a single future, read once,
so each point is recorded exactly once. Evaluation errors are part of a point's record;
a batch that fails as a whole (a worker killed more often than Dask's ``allowed-failures``)
is reported as failed but not checkpointed, so a rerun computes it again.
"""

from __future__ import annotations

import math
import os
import sys
import time
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from aerorom.studies.evaluate import build_models, evaluate_batch
from aerorom.studies.spec import ESTIMATE_BLOCK, Study
from aerorom.studies.store import Checkpoint, checkpoint_path, records_frame, write_frame

__all__ = ["StudyResult", "machine_workers", "run_study"]

_NEEDS_MODELS = ("reduced", "full")


def machine_workers() -> int:
    """Cores available to this process (the default number of local workers)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


@dataclass
class StudyResult:
    """The outcome of :func:`run_study`.

    Attributes
    ----------
    study : Study
    records : list of dict
        One record per point, in the study's order (see
        :func:`aerorom.studies.evaluate.evaluate_batch`).
    n_computed, n_resumed : int
        Points computed in this run, and taken from the checkpoint.
    seconds : float
        Wall time of the run.
    out, checkpoint : pathlib.Path or None
        Where the table and the checkpoint were written.
    """

    study: Study
    records: list[dict[str, Any]]
    n_computed: int
    n_resumed: int
    seconds: float
    out: Path | None = None
    checkpoint: Path | None = None

    @property
    def n_points(self) -> int:
        """Number of points."""
        return len(self.records)

    @property
    def failures(self) -> list[tuple[int, str]]:
        """``(index, error)`` of the points that failed."""
        return [(r["index"], r["error"]) for r in self.records if r.get("error")]

    @property
    def n_failed(self) -> int:
        """Number of points that failed."""
        return len(self.failures)

    @property
    def frame(self):
        """The results as a :class:`pandas.DataFrame` (see
        :func:`aerorom.studies.store.records_frame`)."""
        study = self.study
        return records_frame(self.records, study.aero, study.parameters, study.estimate)

    def to_json(self) -> dict[str, Any]:
        """``{"n_points", "n_failed", "n_computed", "n_resumed", "seconds", "points"}``; each
        point holds its parameters, one block per model and, if it failed, ``error``."""
        points = []
        for r in self.records:
            p = dict(r["point"])
            blocks = (*self.study.aero, ESTIMATE_BLOCK) if self.study.estimate else self.study.aero
            p.update({m: r[m] for m in blocks if m in r})
            if r.get("error"):
                p["error"] = r["error"]
            points.append(p)
        return {
            "n_points": self.n_points,
            "n_failed": self.n_failed,
            "n_computed": self.n_computed,
            "n_resumed": self.n_resumed,
            "seconds": self.seconds,
            "aero": list(self.study.aero),
            "points": points,
        }


class _Progress:
    """tqdm on a terminal; plain newline-terminated lines otherwise (only if asked)."""

    def __init__(self, total: int, enabled: bool | None, desc: str = "study") -> None:
        tty = sys.stderr.isatty()
        self.total, self.done, self.failed = total, 0, 0
        self.bar = None
        self.lines = bool(enabled) and not tty
        self.t0 = self.last = time.perf_counter()
        if (enabled or (enabled is None and total >= 10)) and tty and total:
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc=desc, unit="pt", file=sys.stderr, leave=False)

    def update(self, n: int, failed: int) -> None:
        self.done += n
        self.failed += failed
        if self.bar is not None:
            self.bar.update(n)
            if self.failed:
                self.bar.set_postfix(failed=self.failed)
        elif self.lines:
            now = time.perf_counter()
            if now - self.last >= 10.0 or self.done == self.total:
                self.last = now
                print(
                    f"study: {self.done}/{self.total} points, {self.failed} failed, "
                    f"{now - self.t0:.1f} s",
                    file=sys.stderr,
                    flush=True,
                )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _batches(study: Study, todo: Sequence[int], size: int) -> list[tuple[tuple, list[int]]]:
    """``(group key, point indices)`` batches, each within one aerodynamic group."""
    todo_set = set(todo)
    out = []
    for gkey, members in study.groups().items():
        pending = [i for i in members if i in todo_set]
        for start in range(0, len(pending), size):
            out.append((gkey, pending[start : start + size]))
    return out


def _items(study: Study, indices: Sequence[int]) -> list[tuple[int, str, dict]]:
    return [(i, study.keys[i], study.points[i]) for i in indices]


def _failed_records(study: Study, indices: Sequence[int], exc: BaseException) -> list[dict]:
    error = f"task: {type(exc).__name__}: {exc}"
    return [
        {"index": i, "key": study.keys[i], "point": dict(study.points[i]), "error": error}
        for i in indices
    ]


def _need(study: Study) -> list[str]:
    return [m for m in study.aero if m in _NEEDS_MODELS]


def _run_sync(study, batches, on_records) -> None:
    need = _need(study)
    models: dict[tuple, Any] = {}
    for gkey, indices in batches:
        if gkey not in models:
            models.clear()  # one group's models in memory at a time
            values = dict(zip(study.rom_fields(), gkey, strict=True))
            models[gkey] = build_models(values, need, study.model)
        for i in indices:
            items = _items(study, [i])
            on_records(
                evaluate_batch(
                    items, models[gkey], study.aero, study.speeds, study.model, study.estimate
                )
            )


def _connect(scheduler: Any, workers: int | None, blas_threads: int | None):
    """``(client, cluster)``; ``cluster`` is None unless this call started it."""
    try:
        from distributed import Client, LocalCluster
    except ImportError as exc:  # pragma: no cover - the extra is in the test set
        raise ImportError(
            "running a study on Dask needs the 'studies' extra "
            "(pip install 'aerorom[studies]'); scheduler='sync' runs without it"
        ) from exc
    if isinstance(scheduler, Client):
        return scheduler, None
    if scheduler == "local":
        n = machine_workers() if workers is None else workers
        env = {}
        if blas_threads is not None:
            env = {v: str(blas_threads) for v in _BLAS_ENV}
        cluster = LocalCluster(
            n_workers=n,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            env=env,
        )
        return Client(cluster, set_as_default=False), cluster
    client = Client(scheduler, set_as_default=False)
    if workers is not None:
        client.wait_for_workers(workers)
    return client, None


_BLAS_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def _run_dask(study, todo, on_records, scheduler, workers, blas_threads, batch_size) -> None:
    from distributed import as_completed

    client, cluster = _connect(scheduler, workers, blas_threads)
    plugin = None
    try:
        if batch_size is None:  # about eight tasks per worker, for balance
            n_workers = max(1, len(client.scheduler_info()["workers"]))
            batch_size = min(32, max(1, math.ceil(len(todo) / (8 * n_workers))))
        batches = _batches(study, todo, int(batch_size))
        if blas_threads is not None:
            from aerorom.studies.workers import BlasThreads

            plugin = BlasThreads(blas_threads)
            client.register_plugin(plugin)
        token = uuid.uuid4().hex[:10]
        need = _need(study)
        model_futures: dict[tuple, Any] = {}
        remaining: dict[tuple, int] = {}
        batch_of: dict[Any, tuple[tuple, list[int]]] = {}
        for gkey, indices in batches:
            if gkey not in model_futures:
                values = dict(zip(study.rom_fields(), gkey, strict=True))
                model_futures[gkey] = client.submit(
                    build_models,
                    values,
                    need,
                    study.model,
                    key=f"aerorom-models-{token}-{len(model_futures)}",
                )
                remaining[gkey] = 0
            remaining[gkey] += 1
            fut = client.submit(
                evaluate_batch,
                _items(study, indices),
                model_futures[gkey],
                study.aero,
                study.speeds,
                study.model,
                study.estimate,
                key=f"aerorom-points-{token}-{indices[0]}",
            )
            batch_of[fut] = (gkey, indices)
        for fut in as_completed(list(batch_of), loop=client.loop):
            gkey, indices = batch_of.pop(fut)
            try:
                records = fut.result()
            except Exception as exc:  # the task as a whole: not checkpointed
                on_records(_failed_records(study, indices, exc), checkpoint=False)
            else:
                on_records(records)
            fut.release()
            remaining[gkey] -= 1
            if remaining[gkey] == 0:
                model_futures.pop(gkey).release()
    finally:
        if plugin is not None:
            try:
                client.unregister_worker_plugin(plugin.name)
            except Exception:  # pragma: no cover - a cluster going away
                pass
        if cluster is not None:
            client.close()
            cluster.close()


def run_study(
    study: Study,
    scheduler: Any = "local",
    workers: int | None = None,
    out: str | os.PathLike | None = None,
    checkpoint: str | os.PathLike | None = None,
    resume: bool = True,
    retry_failed: bool = False,
    batch_size: int | None = None,
    blas_threads: int | None = 1,
    progress: bool | None = None,
    on_result: Callable[[list[dict[str, Any]]], None] | None = None,
) -> StudyResult:
    """Evaluate every point of ``study``; the results as records and a DataFrame.

    Parameters
    ----------
    study : Study
    scheduler : "local", "sync", str or distributed.Client
        Embedded ``LocalCluster`` (default), in process, the address of a running Dask
        scheduler, or a connected client (module docstring).
    workers : int, optional
        ``"local"``: number of worker processes (default: one per available core); an
        address: wait until that many workers have joined.
    out : path, optional
        Write the table there (``.csv``, ``.parquet`` or ``.pq``), aside then renamed.
    checkpoint : path, optional
        JSON-lines checkpoint (default ``<out>.checkpoint.jsonl`` when ``out`` is given).
    resume : bool
        Skip the points already in the checkpoint (default); ``False`` starts afresh.
    retry_failed : bool
        Recompute checkpointed points whose evaluation failed (default: keep their error).
    batch_size : int, optional
        Points per Dask task (default: about eight tasks per worker, at most 32 points).
    blas_threads : int or None
        BLAS threads of each Dask worker (default 1); ``None`` leaves the workers alone.
        Not applied with ``"sync"`` (the calling process is the caller's business).
    progress : bool or None
        Progress bar on standard error: ``None`` shows it on a terminal for ten points or
        more; ``True`` also prints a plain line every 10 s when standard error is not one.
    on_result : callable, optional
        Called in this process with each list of new records as it arrives.

    Returns
    -------
    StudyResult

    Examples
    --------
    >>> s = Study.grid({"mu": [15.0, 25.0]}, base={"bound": 10, "wake": 100})
    >>> res = run_study(s, scheduler="sync")
    >>> res.n_points, res.n_failed, bool(res.frame["reduced_speed"].is_monotonic_increasing)
    (2, 0, True)
    """
    t0 = time.perf_counter()
    if not isinstance(study, Study):
        raise ValueError(f"study must be an aerorom.studies.Study, got {type(study).__name__}")
    if batch_size is not None and (isinstance(batch_size, bool) or int(batch_size) < 1):
        raise ValueError(f"batch_size must be an integer >= 1, got {batch_size!r}")
    if workers is not None and (isinstance(workers, bool) or int(workers) < 1):
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    if blas_threads is not None and int(blas_threads) < 1:
        raise ValueError(f"blas_threads must be an integer >= 1 or None, got {blas_threads!r}")
    if isinstance(scheduler, str) and not scheduler:
        raise ValueError("scheduler must be 'local', 'sync' or a scheduler address")
    out_path = None if out is None else Path(out)
    if out_path is not None:
        from aerorom.studies.store import _format

        _format(out_path)  # refuse a bad extension before computing anything
    ck_path = Path(checkpoint) if checkpoint is not None else None
    if ck_path is None and out_path is not None:
        ck_path = checkpoint_path(out_path)
    ck = Checkpoint(ck_path) if ck_path is not None else None
    if ck is not None and not resume:
        ck.clear()
    stored = ck.load() if ck is not None else {}

    records: dict[int, dict[str, Any]] = {}
    for i, key in enumerate(study.keys):
        rec = stored.get(key)
        if rec is not None and not (retry_failed and rec.get("error")):
            records[i] = {**rec, "index": i}
    n_resumed = len(records)
    todo = [i for i in range(study.n_points) if i not in records]
    index_of = {k: i for i, k in enumerate(study.keys)}
    bar = _Progress(len(todo), progress)

    def arrive(new: list[dict[str, Any]], checkpoint: bool = True) -> None:
        for r in new:
            records[index_of[r["key"]]] = r
        if ck is not None and checkpoint:
            ck.append(new)
        bar.update(len(new), sum(1 for r in new if r.get("error")))
        if on_result is not None:
            on_result(new)

    try:
        if todo and scheduler == "sync":
            _run_sync(study, _batches(study, todo, 1), arrive)
        elif todo:
            _run_dask(study, todo, arrive, scheduler, workers, blas_threads, batch_size)
    finally:
        bar.close()
    ordered = [records[i] for i in range(study.n_points)]
    result = StudyResult(
        study, ordered, len(todo), n_resumed, time.perf_counter() - t0, out_path, ck_path
    )
    if out_path is not None:
        write_frame(result.frame, out_path)
    result.seconds = time.perf_counter() - t0
    return result
