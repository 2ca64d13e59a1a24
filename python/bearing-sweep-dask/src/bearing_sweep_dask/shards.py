"""Run ids into shards, and shards into the `--runs` SPEC of `bearing sweep`.

A shard is the unit the cluster schedules and retries: large enough that starting the engine is
a small part of it, small enough that a lost worker costs little and the last shards do not leave
threads idle. Only ids are handled here; what a run is belongs to the engine."""

from __future__ import annotations

import math
from typing import Iterable, List, Sequence

#: Shards per worker thread when no size is given: with several shards a thread, a slow or lost
#: shard near the end is a small part of the wall time, and each engine start stays amortised.
SHARDS_PER_THREAD = 4


def default_shard_size(n_runs: int, n_threads: int) -> int:
    """Runs per shard for about SHARDS_PER_THREAD shards a worker thread, at least 1 run each."""
    if n_runs <= 0:
        return 1
    return max(1, math.ceil(n_runs / (SHARDS_PER_THREAD * max(1, n_threads))))


def split(ids: Sequence[int], shard_size: int) -> List[List[int]]:
    """Consecutive groups of `shard_size` ids (the last may be shorter), in the given order."""
    if shard_size < 1:
        raise ValueError(f"shard size {shard_size} is not a positive number of runs")
    return [list(ids[i:i + shard_size]) for i in range(0, len(ids), shard_size)]


def spec(ids: Iterable[int]) -> str:
    """The SPEC of `bearing sweep --runs` for these ids: single ids and half-open ranges.

    Consecutive ids become `A..B` (B excluded), a lone id stays a number, so a shard of the
    missing runs of a resumed dataset is as short as its gaps allow: [0, 1, 2, 5, 7, 8] gives
    "0..3,5,7..9"."""
    parts = []
    run = []
    for i in sorted(set(ids)):
        if run and i == run[-1] + 1:
            run.append(i)
            continue
        if run:
            parts.append(_part(run))
        run = [i]
    if run:
        parts.append(_part(run))
    if not parts:
        raise ValueError("a shard needs at least one run")
    return ",".join(parts)


def _part(run: List[int]) -> str:
    return str(run[0]) if len(run) == 1 else f"{run[0]}..{run[-1] + 1}"
