#!/usr/bin/env python3
"""Turns one signal of a MATLAB .mat file (a CWRU Bearing Data Center record, or any other) into a
CSV that `bearing` reads: a header `time,<variable>`, the time in seconds from --fs, one row a
sample (values as stored: g for CWRU).

    venv/bin/python scripts/mat_to_csv.py 105.mat --list
    venv/bin/python scripts/mat_to_csv.py 105.mat --fs 12000 --out out/105_DE.csv
    venv/bin/python scripts/mat_to_csv.py 105.mat --variable X105_FE_time --fs 12000 --out out/105_FE.csv

Without --variable, the drive-end channel (`X<record>_DE_time`) is taken, else the only 1-D
signal of the file. A CWRU file's `X<record>RPM` is printed as the shaft speed in Hz, the number
`--shaft-hz` takes. Errors are one line on stderr and exit code 2.
"""
import argparse
import sys

import numpy as np
import scipy.io


def fail(message):
    print(f"mat_to_csv: {message}", file=sys.stderr)
    sys.exit(2)


def signals(mat):
    """The numeric variables with more than one sample, as 1-D arrays, by name."""
    out = {}
    for name, value in mat.items():
        if name.startswith("__") or not isinstance(value, np.ndarray) or value.dtype.kind not in "iuf":
            continue
        flat = value.squeeze()
        if flat.ndim == 1 and flat.size > 1:
            out[name] = flat.astype(float)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mat", help="the .mat file (MATLAB v5/v7; v7.3/HDF5 files are not read by SciPy)")
    ap.add_argument("--variable", help="the signal to write [X<record>_DE_time, else the only signal]")
    ap.add_argument("--fs", type=float, help="sampling rate in Hz (CWRU: 12000 or 48000; not stored in the file)")
    ap.add_argument("--out", help="the CSV to write")
    ap.add_argument("--list", action="store_true", help="list the file's variables and stop")
    args = ap.parse_args(argv)
    try:
        mat = scipy.io.loadmat(args.mat)
    except Exception as e:  # scipy raises several types for unreadable files
        fail(f"{args.mat}: not a readable .mat file ({e})")
    sig = signals(mat)
    rpm = next((float(np.squeeze(v)) for k, v in mat.items() if k.endswith("RPM") and np.size(v) == 1), None)
    if args.list:
        for name, x in sig.items():
            print(f"{name}: {x.size} samples")
        if rpm is not None:
            print(f"shaft speed: {rpm:g} rpm = {rpm / 60:.4g} Hz")
        return
    if args.variable:
        if args.variable not in sig:
            fail(f"{args.mat}: no signal '{args.variable}' (signals: {', '.join(sig) or 'none'})")
        name = args.variable
    else:
        de = [n for n in sig if n.endswith("_DE_time")]
        if len(de) == 1:
            name = de[0]
        elif len(sig) == 1:
            name = next(iter(sig))
        else:
            fail(f"{args.mat}: give --variable, one of: {', '.join(sig) or 'none'}")
    if args.fs is None or not (np.isfinite(args.fs) and args.fs > 0):
        fail("give the sampling rate: --fs HZ (CWRU: 12000 or 48000)")
    if not args.out:
        fail("give the output file: --out FILE.csv")
    x = sig[name]
    t = np.arange(x.size) / args.fs
    try:
        with open(args.out, "w") as f:
            f.write(f"time,{name}\n")
            for ti, xi in zip(t, x):
                f.write(f"{float(ti)!r},{float(xi)!r}\n")
    except OSError as e:
        fail(f"{args.out}: {e.strerror}")
    print(f"mat_to_csv: wrote {args.out}: {name}, {x.size} samples at {args.fs:g} Hz ({x.size / args.fs:.3f} s)",
          file=sys.stderr)
    if rpm is not None:
        print(f"mat_to_csv: shaft speed in the file: {rpm:g} rpm = {rpm / 60:.4g} Hz (--shaft-hz {rpm / 60:.4g})",
              file=sys.stderr)


if __name__ == "__main__":
    main()
