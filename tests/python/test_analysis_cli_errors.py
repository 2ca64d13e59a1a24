"""Bad input files: one line on stderr naming the file (and line), exit 2, no output file."""
import pytest

from analysis_helpers import run

CASES = {
    "empty.csv": ("", "the file is empty"),
    "ragged.csv": ("time,a\n0,1\n1,2,3\n", "ragged.csv:3: ragged row"),
    "text.csv": ("time,a\n0,1\n1,abc\n", "text.csv:3: a = \"abc\" is not a number"),
    "nan.csv": ("time,a\n0,1\n1,nan\n", "nan.csv:3: a is NaN"),
    "short.csv": ("time,a\n0,1\n1,2\n2,3\n", "only 3 samples"),
}


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("cmd", ["spectrum", "envelope", "cwt", "diagnose"])
def test_bad_file_is_one_line_exit_2_and_no_output(tmp_path, name, cmd):
    text, msg = CASES[name]
    f = tmp_path / name
    f.write_text(text)
    out = tmp_path / "out.csv"
    extra = {
        "cwt": ["--scales", "2:4"],
        "diagnose": ["--balls", 9, "--ball-diameter", 0.0079, "--pitch-diameter", 0.039,
                     "--shaft-hz", 30],
    }.get(cmd, [])
    r = run(cmd, f, *extra, *(["--out", out] if cmd != "diagnose" else []), check=False)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert msg in lines[0] and str(f) in lines[0], lines[0]
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir()] == [name]


def test_headerless_csv_without_fs_asks_for_it(tmp_path):
    f = tmp_path / "one.csv"
    f.write_text("1\n2\n3\n")
    r = run("spectrum", f, check=False)
    assert r.returncode == 2 and "--fs" in r.stderr
