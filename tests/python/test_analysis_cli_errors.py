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


def _good_signal(tmp_path, n=4096, fs=8192.0):
    f = tmp_path / "good.csv"
    t = [i / fs for i in range(n)]
    f.write_text("time,a\n" + "".join(f"{ti!r},{(i % 7) - 3}\n" for i, ti in enumerate(t)))
    return f


# Requests that would need absurd memory or wrap an index: refused up front (one line, exit 2,
# no output), never an abort on a failed allocation or a panic.
HOSTILE = {
    "nfft": (["spectrum", "--nfft", 2**40], "--nfft"),
    "start": (["spectrum", "--start", 1e300], "--start 1e300"),
    "cwt_count": (["cwt", "--scales", "1:100000"], "fewer scales"),
    "cwt_scale": (["cwt", "--log-scales", "1:1e12:4"], "scale 1000000000000.0"),
    "cwt_freq": (["cwt", "--frequencies", "1e-300:10:4"], "needs an FFT"),
    "band": (["envelope", "--band", "1e300:1e301"], "band 1e300:1e301"),
    "fs": (["spectrum", "--fs=-1"], "--fs -1"),
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_absurd_request_is_refused_with_one_line_and_no_output(tmp_path, name):
    args, msg = HOSTILE[name]
    f = _good_signal(tmp_path)
    out = tmp_path / "out.csv"
    r = run(args[0], f, *args[1:], "--out", out, check=False)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and msg in lines[0], r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.csv"]


def test_file_over_the_size_limit_is_refused_before_reading(tmp_path):
    # a sparse 1 GiB + 1 byte file: refused from its size, in well under a second
    f = tmp_path / "huge.csv"
    with open(f, "wb") as h:
        h.truncate((1 << 30) + 1)
    out = tmp_path / "out.csv"
    r = run("spectrum", f, "--out", out, check=False)
    assert r.returncode == 2 and "larger than 1073741824 bytes" in r.stderr, r.stderr
    assert not out.exists()


@pytest.mark.parametrize("content", [b"\xff\xfe\x00garbage", b"RIFF\x10\x00\x00\x00WAVEfmt ", b"time,a\n"])
def test_binary_truncated_wav_and_header_only_files_are_refused(tmp_path, content):
    f = tmp_path / "bad.dat"
    f.write_bytes(content)
    out = tmp_path / "out.csv"
    r = run("spectrum", f, "--fs", 1000, "--out", out, check=False)
    assert r.returncode == 2, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and str(f) in r.stderr, r.stderr
    assert not out.exists()
