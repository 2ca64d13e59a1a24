"""Where the dataset lives: a directory every worker mounts, or any fsspec URL.

The layout is the CLI's (plan.toml, signals/run-NNNNNN.npy, runs/run-NNNNNN.json, the table
files); a run is complete when its row exists. A LocalDir is written by the CLI itself. A Remote
target is written only through `upload_*` here, each file put under a hidden name and then moved
into place, signal before row, so a reader (or a resumed sweep) never sees a row whose signal is
missing or a half-uploaded row. Hidden names (".…") are never part of the dataset.

A run the engine could not finish (its model stopped with an error) is complete too: its row
says `status = "failed: why"` and it has no signal."""

from __future__ import annotations

import csv
import io
import json
import os
import re
import uuid
from pathlib import Path
from typing import Iterable, Optional, Set

from .engine import SweepError

TABLE_FILES = ("runs.csv", "dataset.json", "README.md")
_ROW = re.compile(r"^run-(\d+)\.json$")


def run_name(i: int) -> str:
    """The file stem of run `i`, as the CLI names it."""
    return f"run-{i:06d}"


def _complete(names: Iterable[str]) -> Set[int]:
    out = set()
    for name in names:
        m = _ROW.match(name)
        if m:
            out.add(int(m.group(1)))
    return out


def _refuse_other_plan(where: str) -> SweepError:
    """The CLI's own words for it (its Dataset::open), with the target's name."""
    return SweepError(f"{where}: the folder holds another plan (its plan.toml differs from this "
                      "one); give a new --out, or delete the folder to start over")


def _hidden(name: str) -> str:
    """A hidden temporary sibling name, in the CLI's pattern `.NAME.partial-…`."""
    return f".{name}.partial-{uuid.uuid4().hex}"


def _failed_in_table(text: str) -> Set[int]:
    return {int(r["run_id"]) for r in csv.DictReader(io.StringIO(text))
            if r["status"] != "ok"}


def _failed_in_row(text: str) -> bool:
    return json.loads(text).get("status") != "ok"


def _one_line(e: BaseException) -> str:
    """An exception as one line: its type when its text says nothing, its first line else."""
    text = str(e).strip().splitlines()
    return f"{type(e).__name__}: {text[0]}" if text else type(e).__name__


class LocalDir:
    """DIR on a file system that the client and every worker see at the same path.

    Tasks run the CLI straight into it; the path is made absolute here because workers do not
    share the client's working directory."""

    staged = False

    def __init__(self, path: str | os.PathLike):
        self.path = os.path.abspath(os.fspath(path))

    def __str__(self) -> str:
        return self.path

    def complete(self) -> Set[int]:
        try:
            return _complete(os.listdir(os.path.join(self.path, "runs")))
        except FileNotFoundError:
            return set()

    def has_table(self) -> bool:
        return all(os.path.isfile(os.path.join(self.path, f)) for f in TABLE_FILES)

    def claim(self, plan: bytes) -> None:
        """Refuses a DIR holding another plan, before any task starts (`--dry-run` does not
        look at DIR), so a wrong --out fails once instead of in every task. The CLI itself
        writes plan.toml on its first run into DIR."""
        try:
            with open(os.path.join(self.path, "plan.toml"), "rb") as f:
                if f.read() != plan:
                    raise _refuse_other_plan(self.path)
        except FileNotFoundError:
            pass

    def failed(self) -> Set[int]:
        """Runs whose row says the engine failed: from runs.csv when written, else the rows."""
        try:
            with open(os.path.join(self.path, "runs.csv"), encoding="utf-8", newline="") as f:
                return _failed_in_table(f.read())
        except FileNotFoundError:
            pass
        out = set()
        for i in self.complete():
            p = os.path.join(self.path, "runs", f"{run_name(i)}.json")
            with open(p, encoding="utf-8") as f:
                if _failed_in_row(f.read()):
                    out.add(i)
        return out


class Remote:
    """Any fsspec URL (s3://, gs://, abfs://, or file:// when staging is forced).

    Only the URL and storage options travel to the workers; each process opens its own file
    system object, and listings bypass fsspec's directory cache, which would otherwise hide rows
    that other workers uploaded since."""

    staged = True

    def __init__(self, url: str, storage_options: Optional[dict] = None):
        self.url = url
        self.storage_options = dict(storage_options or {})
        self._fs = None
        self._root = None

    def __str__(self) -> str:
        return self.url

    def __getstate__(self):
        return {"url": self.url, "storage_options": self.storage_options}

    def __setstate__(self, state):
        self.__init__(state["url"], state["storage_options"])

    def _open(self):
        if self._fs is None:
            import fsspec

            try:
                self._fs, root = fsspec.core.url_to_fs(self.url, **self.storage_options)
            except ImportError as e:  # the back end (s3fs, gcsfs, ...) is a separate package
                raise SweepError(f"{self.url}: {e} (on the client and every worker)") from None
            except Exception as e:  # noqa: BLE001 - an unknown protocol, a bad URL, no server
                raise SweepError(f"{self.url}: {_one_line(e)}") from None
            if getattr(self._fs, "read_only", False):
                raise SweepError(f"{self.url}: the file system is read-only")
            self._root = root.rstrip("/")
            if not self._root:
                raise SweepError(f"{self.url}: names no folder in the store")
        return self._fs, self._root

    def check(self) -> None:
        """Opens the store and looks at the target once on the client, so that a URL that
        cannot be reached or is not a folder is one line here, not a traceback later."""
        fs, root = self._open()
        try:
            if fs.exists(root) and not fs.isdir(root):
                raise SweepError(f"{self.url}: is not a folder; a dataset is a folder")
        except SweepError:
            raise
        except Exception as e:  # noqa: BLE001 - the back end's own errors (auth, network)
            raise SweepError(f"{self.url}: {_one_line(e)}") from None

    def _path(self, *parts: str) -> str:
        return "/".join([self._open()[1], *parts])

    def _exists(self, path: str) -> bool:
        fs, _ = self._open()
        fs.invalidate_cache()
        return fs.exists(path)

    def _row_names(self) -> list:
        fs, _ = self._open()
        fs.invalidate_cache()
        try:
            names = fs.ls(self._path("runs"), detail=False)
        except FileNotFoundError:
            return []
        names = (n.rstrip("/").rsplit("/", 1)[-1] for n in names)
        return sorted(n for n in names if _ROW.match(n))

    def complete(self) -> Set[int]:
        return _complete(self._row_names())

    def has_table(self) -> bool:
        return all(self._exists(self._path(f)) for f in TABLE_FILES)

    def claim(self, plan: bytes) -> None:
        """Puts the plan's byte copy at the target, or checks the one there (the CLI cannot:
        it only ever sees the local staging directories)."""
        fs, _ = self._open()
        p = self._path("plan.toml")
        if self._exists(p):
            if fs.cat_file(p) != plan:
                raise _refuse_other_plan(self.url)
            return
        fs.makedirs(self._open()[1], exist_ok=True)
        tmp = self._path(_hidden("plan.toml"))
        fs.pipe_file(tmp, plan)
        fs.mv(tmp, p)

    def _put(self, local: Path, *parts: str) -> None:
        """Uploads under a hidden sibling name, then moves it into place: the final name only
        ever holds a whole file (a rename on a file system; a server-side copy on an object
        store, where a killed upload leaves only the hidden object behind)."""
        fs, _ = self._open()
        final = self._path(*parts)
        tmp = self._path(*parts[:-1], _hidden(parts[-1]))
        fs.put_file(os.fspath(local), tmp)
        fs.mv(tmp, final)

    def upload_runs(self, local: Path, ids: Iterable[int]) -> None:
        """Uploads the runs among `ids` that are complete in the local DIR: signal, then row
        (a failed run has only its row)."""
        fs, _ = self._open()
        fs.makedirs(self._path("signals"), exist_ok=True)
        fs.makedirs(self._path("runs"), exist_ok=True)
        for i in ids:
            row = local / "runs" / f"{run_name(i)}.json"
            if not row.is_file():
                continue
            signal = local / "signals" / f"{run_name(i)}.npy"
            if signal.is_file():
                self._put(signal, "signals", signal.name)
            self._put(row, "runs", row.name)

    def fetch_rows(self, local: Path) -> None:
        """plan.toml and every row into the local DIR, for `--table-only` there."""
        fs, _ = self._open()
        (local / "runs").mkdir(parents=True, exist_ok=True)
        fs.get_file(self._path("plan.toml"), os.fspath(local / "plan.toml"))
        names = self._row_names()
        if names:
            fs.get([self._path("runs", n) for n in names],
                   [os.fspath(local / "runs" / n) for n in names])

    def failed(self) -> Set[int]:
        """Runs whose row says the engine failed: from runs.csv when written, else the rows."""
        fs, _ = self._open()
        try:
            return _failed_in_table(fs.cat_file(self._path("runs.csv")).decode("utf-8"))
        except FileNotFoundError:
            pass
        names = self._row_names()
        if not names:
            return set()
        texts = fs.cat([self._path("runs", n) for n in names])
        return {int(_ROW.match(p.rsplit("/", 1)[-1]).group(1)) for p, t in texts.items()
                if _failed_in_row(t.decode("utf-8"))}

    def upload_table(self, local: Path) -> None:
        for name in TABLE_FILES:
            self._put(local / name, name)
        # the geometry a plan's bearing file gave, recorded beside plan.toml by the CLI
        if (local / "bearing.toml").is_file():
            self._put(local / "bearing.toml", "bearing.toml")


# fsspec protocols that cannot hold a dataset: read-only views of archives, repositories and web
# servers, and in-memory or caching layers that vanish with the process
NOT_WRITABLE = frozenset({"zip", "tar", "github", "git", "http", "https", "libarchive",
                          "reference", "memory", "cached", "blockcache", "filecache",
                          "simplecache", "data", "jlab", "jupyter", "dask"})


def _local_folder(out: str, path: str) -> str:
    """`path` if it can be the dataset folder: not empty, and a folder or not there yet."""
    if not path:
        raise SweepError(f"--out {out!r} names no folder: give a path or a URL")
    if os.path.exists(path) and not os.path.isdir(path):
        raise SweepError(f"{path}: is not a folder; a dataset is a folder (give a new path)")
    return path


def open_target(out: str | os.PathLike, *, stage: Optional[bool] = None,
                storage_options: Optional[dict] = None):
    """The target for `out`: a path or file:// URL is a LocalDir (the CLI writes it directly)
    unless `stage` is true; any other URL is staged (there is no CLI that writes to s3).
    An empty `out`, a path that is not a folder (/dev/null) and a URL of a protocol that
    cannot be written are refused here, as one line, before anything runs."""
    out = os.fspath(out)
    protocol = out.split("://", 1)[0] if "://" in out else None
    if protocol in (None, "file"):
        path = _local_folder(out, out[len("file://"):] if protocol else out)
        if stage:
            return Remote("file://" + os.path.abspath(path), storage_options)
        return LocalDir(path)
    if protocol.lower() in NOT_WRITABLE:
        raise SweepError(f"{out}: a {protocol}:// target cannot be written; give a path or a "
                         "writable store (s3://, gs://, abfs://, ...)")
    if stage is False:
        raise SweepError(f"{out}: the CLI writes only to a local path; a {protocol}:// target "
                         "is always staged")
    target = Remote(out, storage_options)
    target.check()
    return target
