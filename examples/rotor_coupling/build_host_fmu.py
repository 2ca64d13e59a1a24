"""Builds RigidRaceHost.fmu (host_fmu/: C source + modelDescription.xml) with the system C compiler
and fmpy's copy of the FMI 2.0 headers; the FMU-only master (libcosimpy) needs the host model as an
FMU.

    python examples/rotor_coupling/build_host_fmu.py [--out DIR]   (default target/fmu)
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def build(out_dir: Path | str = ROOT / "target" / "fmu") -> Path:
    import fmpy

    headers = Path(fmpy.__file__).parent / "c-code"
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    cc = os.environ.get("CC", "cc")
    with tempfile.TemporaryDirectory() as tmp:
        so = Path(tmp) / "RigidRaceHost.so"
        subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-shared", "-fPIC",
                        "-fvisibility=hidden", "-I", str(headers), "-o", str(so),
                        str(HERE / "host_fmu" / "rigid_race_host.c")], check=True)
        fmu = out_dir / "RigidRaceHost.fmu"
        with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
            z.write(HERE / "host_fmu" / "modelDescription.xml", "modelDescription.xml")
            z.write(so, "binaries/linux64/RigidRaceHost.so")
    return fmu


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "target" / "fmu"))
    args = ap.parse_args(argv)
    print(build(args.out))


if __name__ == "__main__":
    sys.exit(main())
