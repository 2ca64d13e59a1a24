"""sweep() is `bearing sweep`; load_dataset() reads its folder lazily."""

import numpy as np

import bearing_fmu as bf

PLAN = """
duration = 0.02
outputs = ["sensor.ay", "inner.y"]
seed = 7

[vary]
case = ["healthy", "OR2"]
"""


def test_sweep_writes_what_the_cli_writes_and_load_dataset_reads_it(cli, tmp_path):
    plan = tmp_path / "plan.toml"
    plan.write_text(PLAN)
    out = bf.sweep(plan, tmp_path / "py", jobs=1)
    cli("sweep", plan, "--out", tmp_path / "cli", "--jobs", 2, "--quiet")
    runs, signals = bf.load_dataset(out)
    assert list(runs["label"]) == ["healthy", "outer_race"]
    assert len(signals) == 2 and signals.channels == ["sensor.ay", "inner.y"]
    assert signals.sample_rate_hz == 51200
    for run_id in signals:
        x = signals[run_id]
        assert isinstance(x, np.memmap) and x.shape == (1024, 2)
        # a run's bytes depend only on the plan and its id: the CLI's folder has the same signal
        want = np.load(tmp_path / "cli" / "signals" / f"run-{run_id:06}.npy")
        assert np.array_equal(x, want)
        assert np.array_equal(signals.channel(run_id, "inner.y"), want[:, 1])
    assert (tmp_path / "py" / "runs.csv").read_text() == (tmp_path / "cli" / "runs.csv").read_text()
