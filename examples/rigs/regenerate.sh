#!/bin/sh
# Refits the rigs of the development recordings' set-ups (../shared/data/recordings beside the
# repository) with `bearing calibrate`, one rig file per set-up. Each is fitted to the set-up's
# healthy record where the recordings have one, else to its record with the weakest fault
# evidence (the README's hard cases): the fit reads the spectrum's envelope, shaft lines and
# floor, never a label.
#
#   examples/rigs/regenerate.sh [BEARING_BINARY]     (default: target/release/bearing)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
bearing=${1:-"$repo/target/release/bearing"}
data="$repo/../shared/data/recordings"

# set-up, record, bearing arguments (the records' JSON sidecars give the same numbers)
fit() {
    name=$1 record=$2
    shift 2
    meta="$data/$record.json"
    fs=$(sed -n 's/.*"fs_hz": *\([0-9.e+-]*\).*/\1/p' "$meta" | head -1)
    shaft=$(sed -n 's/.*"shaft_hz": *\([0-9.e+-]*\).*/\1/p' "$meta" | head -1)
    "$bearing" calibrate "$data/$record.csv" --fs "$fs" --shaft-hz "$shaft" --unit g "$@" \
        --out "$here/$name.toml"
}

fit cwru_de48 1797_Normal_0_DE12 --bearing 6205   # CWRU drive end, 48 kHz: the healthy record
fit cwru_de12 1797_B_21_DE12 --bearing 6205       # CWRU drive end, 12 kHz: no healthy record at 12 kHz
fit cwru_fe12 1772_B_7_FE12 --bearing 6203        # CWRU fan end, 12 kHz
fit mfpt MFPT_OuterRaceFault_vload_1 --balls 8 --ball-diameter 0.005969 --pitch-diameter 0.031623  # MFPT (NICE bearing)
fit hit_mfs HITMFS_Normal_900 --bearing 6205      # HIT-SM MFS, 51.2 kHz: the healthy record
