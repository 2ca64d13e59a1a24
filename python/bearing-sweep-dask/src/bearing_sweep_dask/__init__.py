"""Runs a `bearing sweep` plan on a dask.distributed cluster: each task a shard of runs executed
by the `bearing` CLI, into the CLI's dataset layout on a shared path or an fsspec URL.

    from bearing_sweep_dask import run_plan
    summary = run_plan("plan.toml", "s3://bucket/dataset", scheduler="tcp://host:8786")
"""

from .engine import SweepError
from .runner import Summary, run_plan

__all__ = ["run_plan", "Summary", "SweepError"]
