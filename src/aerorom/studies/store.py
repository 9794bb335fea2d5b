"""Where a study's results go: the append-only checkpoint and the final table.

The checkpoint is a JSON-lines file, one complete record per line (the point, its result
blocks, its error, its time and the worker that computed it; see
:func:`aerorom.studies.evaluate.evaluate_batch`), appended as results arrive and flushed and
``fsync``-ed after each arrival, so a crash loses at most the record being written. A torn
last line (a write cut short) is ignored on reading and cut off before the next append.
Rerunning a study with the same checkpoint skips every point whose key is in it.

The final table (:func:`records_frame`) has one row per point and one column per parameter
or result (``<model>_<quantity>``, e.g. ``reduced_speed``); it is written to CSV or Parquet
beside its destination and renamed into place (:func:`write_frame`). Nothing is pickled.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from aerorom.io import append_file, atomic_write, write_target
from aerorom.studies.spec import ESTIMATE_BLOCK, PARAMETERS
from aerorom.util import jsonable

__all__ = [
    "BLOCK_COLUMNS",
    "Checkpoint",
    "checkpoint_path",
    "read_frame",
    "records_frame",
    "write_frame",
]

#: Result columns of each aerodynamic model, in order.
BLOCK_COLUMNS: dict[str, tuple[str, ...]] = {
    "reduced": ("speed", "frequency", "mode", "divergence", "states"),
    "full": ("speed", "frequency", "mode", "divergence", "states"),
    "theodorsen": ("speed", "frequency", "divergence"),
    "strip": ("speed", "frequency", "mode"),
    "exact": ("speed", "frequency", "divergence"),
    # the full model's estimated discretisation error, relative (Study.estimate)
    ESTIMATE_BLOCK: ("speed_error", "frequency_error", "order", "status"),
}
#: The reference blocks: the others are compared with them, ``<block>_speed_vs_<reference>``.
REFERENCES = ("theodorsen", "strip", "exact")
_INTEGER_RESULTS = ("mode", "states")
_TEXT_RESULTS = ("status",)
_FORMATS = {".csv": "csv", ".parquet": "parquet", ".pq": "parquet"}


def _format(path: Path) -> str:
    fmt = _FORMATS.get(path.suffix.lower())
    if fmt is None:
        raise ValueError(f"output file must end in .csv, .parquet or .pq, got {str(path)!r}")
    return fmt


def checkpoint_path(out: str | os.PathLike) -> Path:
    """The checkpoint kept beside the output ``out``: ``<out>.checkpoint.jsonl``.

    Examples
    --------
    >>> checkpoint_path("runs/mu.csv").name
    'mu.csv.checkpoint.jsonl'
    """
    out = Path(out)
    return out.with_name(out.name + ".checkpoint.jsonl")


class Checkpoint:
    """An append-only JSON-lines file of point records.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "c.jsonl"
    >>> ck = Checkpoint(path)
    >>> ck.append([{"key": "a", "reduced": {"speed": 2.0}}])
    >>> list(ck.load())
    ['a']
    """

    def __init__(self, path: str | os.PathLike) -> None:
        self.path = Path(path)
        self._good_size: int | None = None

    def load(self) -> dict[str, dict[str, Any]]:
        """Records by key (the first of a key wins); a torn last line is ignored.

        Raises ``ValueError`` naming the line if a complete line is not a JSON record.
        """
        source = write_target(self.path)  # a regular file (or none), never a device
        if not source.exists():
            self._good_size = 0
            return {}
        data = source.read_bytes()
        end = data.rfind(b"\n") + 1  # bytes up to the last complete line
        self._good_size = end
        out: dict[str, dict[str, Any]] = {}
        for number, line in enumerate(data[:end].splitlines(), start=1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
            except json.JSONDecodeError as exc:
                raise ValueError(
                    f"checkpoint {str(self.path)!r} line {number} is not JSON ({exc.msg}); "
                    "remove the file to start the study afresh"
                ) from None
            if not isinstance(record, dict) or not isinstance(record.get("key"), str):
                raise ValueError(
                    f"checkpoint {str(self.path)!r} line {number} is not a study record"
                )
            out.setdefault(record["key"], record)
        return out

    def append(self, records: Iterable[dict[str, Any]]) -> None:
        """Append records, one JSON line each, then flush and ``fsync``."""
        lines = [
            json.dumps(jsonable(r), allow_nan=False, separators=(",", ":")) + "\n" for r in records
        ]
        if not lines:
            return
        if self._good_size is None:
            self.load()
        with append_file(self.path) as f:  # never through a link to a device
            if f.tell() != self._good_size:  # a torn line from an interrupted write
                f.truncate(self._good_size)
            f.write("".join(lines).encode())
            f.flush()
            os.fsync(f.fileno())
            self._good_size = f.tell()

    def clear(self) -> None:
        """Remove the file (a fresh start)."""
        self.path.unlink(missing_ok=True)
        self._good_size = 0


def records_frame(
    records: Sequence[dict[str, Any]],
    aero: Sequence[str],
    parameters: Sequence[str] = tuple(PARAMETERS),
    estimate: bool = False,
):
    """The table of a study: one row per record (index ``point``), the ``parameters``, then
    ``<block>_<quantity>`` for each block in ``aero``, with the reference's
    ``<block>_speed_vs_<reference> = V_F / V_F,reference - 1`` for the reduced and full
    models (reference ``theodorsen``, ``strip`` or a blade row's ``exact``), then
    ``error``, ``seconds``, ``worker`` and ``key``. Missing results are NaN (``<NA>`` in the
    integer columns). With ``estimate`` the ``discretisation_*`` columns of each point's
    estimated discretisation error follow the blocks.

    Examples
    --------
    >>> rec = {"index": 0, "key": "k", "point": {"mass_ratio": 20.0},
    ...        "reduced": {"speed": 2.0, "frequency": 0.6, "mode": 1, "divergence": 2.5,
    ...                    "states": 4}, "error": None, "seconds": 0.1, "worker": "w"}
    >>> df = records_frame([rec], ["reduced"])
    >>> float(df.loc[0, "reduced_speed"]), df.index.name
    (2.0, 'point')
    """
    import pandas as pd

    parameters = list(parameters)
    blocks = [*aero, ESTIMATE_BLOCK] if estimate else list(aero)
    rows = []
    for r in records:
        row: dict[str, Any] = {"point": r.get("index")}
        point = r.get("point", {})
        row.update({p: point.get(p) for p in parameters})
        for block in blocks:
            values = r.get(block) or {}
            for q in BLOCK_COLUMNS[block]:
                row[f"{block}_{q}"] = values.get(q)
        row.update({c: r.get(c) for c in ("error", "seconds", "worker", "key")})
        rows.append(row)
    columns = ["point", *parameters]
    columns += [f"{b}_{q}" for b in blocks for q in BLOCK_COLUMNS[b]]
    columns += ["error", "seconds", "worker", "key"]
    df = pd.DataFrame(rows, columns=columns).set_index("point")
    for c in df.columns:
        block, _, quantity = c.partition("_")
        if quantity in _TEXT_RESULTS:
            df[c] = df[c].astype(object)
        elif block in BLOCK_COLUMNS and quantity in BLOCK_COLUMNS[block]:
            df[c] = pd.to_numeric(df[c], errors="coerce")
            if quantity in _INTEGER_RESULTS:
                df[c] = df[c].astype("Int64")
    for reference in REFERENCES:  # the check of every point against the reference
        if reference in aero:
            for block in ("reduced", "full"):
                if block in aero:
                    ratio = df[f"{block}_speed"] / df[f"{reference}_speed"]
                    where = df.columns.get_loc("error")
                    df.insert(where, f"{block}_speed_vs_{reference}", ratio - 1.0)
    for c in parameters:
        values = [v for v in df[c] if v is not None]
        if values and all(isinstance(v, bool) for v in values):
            df[c] = df[c].astype(bool)
        elif any(isinstance(v, str) for v in values) or not values:
            df[c] = df[c].astype(object)
    for c in ("error", "worker", "key"):
        df[c] = df[c].astype(object)
    return df


def write_frame(frame, path: str | os.PathLike) -> Path:
    """Write ``frame`` to ``path`` (CSV or Parquet by extension) aside, then rename
    (:func:`aerorom.io.atomic_write`; the folder must exist).

        Examples
        --------
        >>> import tempfile, pathlib, pandas as pd
        >>> p = pathlib.Path(tempfile.mkdtemp()) / "t.csv"
        >>> _ = write_frame(pd.DataFrame({"a": [1.5]}).rename_axis("point"), p)
        >>> float(read_frame(p)["a"].iloc[0])
        1.5
    """
    path = Path(path)
    fmt = _format(path)
    with atomic_write(path, "wb") as f:  # the writer of every aerorom file
        if fmt == "csv":
            frame.to_csv(f, encoding="utf-8")
        else:
            frame.to_parquet(f)
    return path


def read_frame(path: str | os.PathLike):
    """Read a table written by :func:`write_frame` (index ``point``)."""
    import pandas as pd

    path = Path(path)
    if _format(path) == "csv":
        return pd.read_csv(path, index_col="point")
    return pd.read_parquet(path)
