"""scripts/mat_to_csv.py, the documented way from a CWRU .mat record to a CSV that `bearing` reads
(examples/data/README.md): the commands of that README on a .mat file laid out like CWRU's."""
import subprocess
import sys

import numpy as np
import scipy.io

from analysis_helpers import ROOT, run

SCRIPT = ROOT / "scripts" / "mat_to_csv.py"
RECORDING = ROOT / "examples" / "data" / "cwru_105_IR007_DE12_1s.csv"


def mat_to_csv(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True)


def cwru_mat(path):
    """A .mat with CWRU's variables: X105_DE_time, X105_FE_time (column vectors, g), X105RPM."""
    x = np.loadtxt(RECORDING)
    scipy.io.savemat(path, {"X105_DE_time": x[:, None], "X105_FE_time": 0.5 * x[:, None],
                            "X105RPM": np.array([[1797]])})
    return x


def test_a_cwru_record_becomes_a_csv_that_diagnose_reads_as_its_fault(tmp_path):
    x = cwru_mat(tmp_path / "105.mat")
    csv = tmp_path / "105_DE.csv"
    r = mat_to_csv(tmp_path / "105.mat", "--fs", 12000, "--out", csv)
    assert r.returncode == 0, r.stderr
    assert "X105_DE_time, 12000 samples at 12000 Hz" in r.stderr
    assert "1797 rpm = 29.95 Hz" in r.stderr
    header, *rows = csv.read_text().splitlines()
    assert header == "time,X105_DE_time"
    data = np.array([[float(v) for v in row.split(",")] for row in rows])
    assert np.array_equal(data[:, 1], x), "values as stored"
    assert data[1, 0] == 1 / 12000
    d = run("diagnose", csv, "--bearing", "6205", "--shaft-hz", "29.95")
    assert d.stdout.startswith("verdict: inner_race\n"), d.stdout


def test_list_names_the_signals_and_the_shaft_speed(tmp_path):
    cwru_mat(tmp_path / "105.mat")
    r = mat_to_csv(tmp_path / "105.mat", "--list")
    assert r.returncode == 0, r.stderr
    assert "X105_DE_time: 12000 samples" in r.stdout and "X105_FE_time: 12000 samples" in r.stdout
    assert "1797 rpm" in r.stdout


def test_another_channel_is_chosen_with_variable(tmp_path):
    x = cwru_mat(tmp_path / "105.mat")
    csv = tmp_path / "fe.csv"
    r = mat_to_csv(tmp_path / "105.mat", "--variable", "X105_FE_time", "--fs", 12000, "--out", csv)
    assert r.returncode == 0, r.stderr
    assert float(csv.read_text().splitlines()[1].split(",")[1]) == 0.5 * x[0]


def test_bad_input_is_one_line_and_exit_code_2(tmp_path):
    cwru_mat(tmp_path / "105.mat")
    (tmp_path / "junk.mat").write_bytes(b"not a mat file")
    for args, needle in [
        ((tmp_path / "105.mat", "--out", tmp_path / "a.csv"), "--fs HZ"),
        ((tmp_path / "105.mat", "--fs", 12000), "--out FILE.csv"),
        ((tmp_path / "105.mat", "--variable", "X1_DE_time", "--fs", 12000, "--out", tmp_path / "a.csv"),
         "no signal 'X1_DE_time'"),
        ((tmp_path / "junk.mat", "--fs", 12000, "--out", tmp_path / "a.csv"), "not a readable .mat file"),
        ((tmp_path / "105.mat", "--fs", 12000, "--out", tmp_path / "no" / "a.csv"), "a.csv"),
    ]:
        r = mat_to_csv(*args)
        assert r.returncode == 2, (args, r.stderr)
        assert len(r.stderr.strip().splitlines()) == 1 and needle in r.stderr, (args, r.stderr)
    assert not (tmp_path / "a.csv").exists()


def test_the_commands_of_examples_data_readme_run_as_written(tmp_path):
    """The sh block of examples/data/README.md, on a CWRU-shaped 105.mat, with out/ in tmp_path."""
    from analysis_helpers import bearing_bin

    text = (ROOT / "examples" / "data" / "README.md").read_text()
    block = text.split("```sh\n", 1)[1].split("```", 1)[0]
    cwru_mat(tmp_path / "105.mat")
    (tmp_path / "out").mkdir()
    script = (block.replace("venv/bin/python", sys.executable)
              .replace("scripts/", f"{ROOT}/scripts/")
              .replace("target/release/bearing", bearing_bin()))
    r = subprocess.run(["sh", "-e", "-c", script], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "X105_DE_time: 12000 samples" in r.stdout
    assert "verdict: inner_race" in r.stdout
