"""scripts/diagnose_dataset.py: `bearing diagnose` over a `bearing sweep` dataset, the confusion
matrix and the accuracy by a table column. The test dataset is small and clean (noise 1 m/s2,
the level at which the example dataset's diagnosis is right for every fault class at 25 Hz and
400 N), so the verdicts, not only the counts, are checked."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

PLAN = """\
duration = 2.0
outputs = ["sensor.ay"]
dtype = "float32"
seed = 1
[set]
"shaft.speed" = "25Hz"
"load.y" = 400
[vary]
case = ["healthy", "OR2", "IR2"]
"sensor.noise_rms" = [1.0, 3.0]
"""


@pytest.fixture(scope="module")
def bearing_exe(request):
    env = os.environ.get("BEARING_EXE")
    return env if env else str(request.getfixturevalue("built")["bearing"])


@pytest.fixture(scope="module")
def dataset(tmp_path_factory, bearing_exe):
    d = tmp_path_factory.mktemp("diag")
    (d / "plan.toml").write_text(PLAN)
    subprocess.run([bearing_exe, "sweep", str(d / "plan.toml"), "--out", str(d / "data"), "--quiet"],
                   check=True)
    return d / "data"


def run_script(bearing_exe, *args):
    return subprocess.run([sys.executable, str(ROOT / "scripts" / "diagnose_dataset.py"), *map(str, args),
                           "--bearing-exe", bearing_exe], capture_output=True, text=True)


def test_the_confusion_matrix_counts_every_run_once_by_its_true_label(dataset, bearing_exe, tmp_path):
    md = tmp_path / "diag.md"
    r = run_script(bearing_exe, dataset, "--markdown", md)
    assert r.returncode == 0, r.stderr
    rows = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[2:-2]]
            for line in r.stdout.splitlines()
            if line.startswith("| ") and line.split("|")[1].strip() in ("healthy", "outer_race", "inner_race")}
    assert set(rows) == {"healthy", "outer_race", "inner_race"}
    # columns: healthy, outer_race, inner_race, ball; two noise levels per class
    assert [sum(map(int, counts)) for counts in rows.values()] == [2, 2, 2]
    assert rows["outer_race"][1] == "2" and rows["inner_race"][2] == "2", r.stdout
    assert "Accuracy:" in r.stdout
    assert md.read_text().rstrip("\n") == r.stdout.rstrip("\n")


def test_the_accuracy_is_broken_down_by_the_noise_level(dataset, bearing_exe):
    r = run_script(bearing_exe, dataset)
    assert r.returncode == 0, r.stderr
    section = r.stdout.split("## Accuracy by sensor.noise_rms")[1]
    levels = [line.split("|")[1].strip() for line in section.splitlines() if line.startswith("| ") and "runs" not in line]
    assert levels == ["1.0", "3.0"]


def test_an_incomplete_dataset_is_one_line_not_a_traceback(tmp_path, bearing_exe):
    r = run_script(bearing_exe, tmp_path)
    assert r.returncode != 0
    assert "runs.csv not found" in r.stderr and "Traceback" not in r.stderr
