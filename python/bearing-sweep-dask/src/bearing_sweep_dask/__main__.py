"""python -m bearing_sweep_dask PLAN --out URL [--scheduler ADDR | --local-workers N] ...

Prints the summary line on stdout; errors and incomplete runs are one line on stderr with exit
code 2, as the `bearing` CLI does. Runs the engine recorded as failed are part of a complete
dataset (as with `bearing sweep`, exit code 0): the summary counts them."""

from __future__ import annotations

import argparse
import sys

from .engine import SweepError
from .runner import run_plan


def _positive(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a positive whole number")
    return n


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m bearing_sweep_dask",
        description="Execute a `bearing sweep` plan on a dask.distributed cluster. Re-running "
                    "the same command resumes: complete runs are skipped.")
    p.add_argument("plan", metavar="PLAN", help="the sweep plan (TOML), as for `bearing sweep`")
    p.add_argument("--out", required=True, metavar="URL",
                   help="dataset: a path every worker sees (or file://...), or an fsspec URL "
                        "(s3://..., gs://...) that every worker can write")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDR",
                       help="address of a running scheduler, e.g. tcp://host:8786")
    where.add_argument("--local-workers", type=_positive, metavar="N",
                       help="start a LocalCluster of N worker processes (default: one per core)")
    p.add_argument("--shard-size", type=_positive, metavar="K",
                   help="runs per task (default: about 4 tasks per worker thread)")
    p.add_argument("--bearing", metavar="PATH",
                   help="the `bearing` CLI, at this path on the client and every worker "
                        "(default: $BEARING_EXE, then PATH, on each machine)")
    p.add_argument("--stage", action="store_true",
                   help="for a path: run each shard in a worker's temporary directory and upload "
                        "it, as for an object store")
    p.add_argument("--quiet", action="store_true", help="no progress line")
    return p


def main(argv=None) -> int:
    a = parser().parse_args(argv)
    try:
        s = run_plan(a.plan, a.out, scheduler=a.scheduler, local_workers=a.local_workers,
                     shard_size=a.shard_size, bearing=a.bearing, stage=a.stage or None,
                     progress=False if a.quiet else None)
    except SweepError as e:
        print(f"bearing-sweep-dask: {e}", file=sys.stderr)
        return 2
    except OSError as e:  # the target's file system failing under us: one line, as the CLI
        print(f"bearing-sweep-dask: {a.out}: {e.strerror or e}", file=sys.stderr)
        return 2
    print(s)
    if s.incomplete:
        first = s.errors[0] if s.errors else "no shard reported an error"
        print(f"bearing-sweep-dask: {len(s.incomplete)} runs incomplete ({first}); run the same "
              "command again to resume", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
