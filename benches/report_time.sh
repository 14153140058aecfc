#!/bin/bash
# The class report's cost beside the grading it is made from, in one run: a class of STUDENTS
# (default 12) × 7 files made from the project's test sets (the same file handed in by the
# same students each run), then `check --json` of every file, `report` of the class, and
# `report --from` its own grades.jsonl; the report folder's size, and per student.
# Usage: benches/report_time.sh [STUDENTS] [PHONG_LAB]
set -eu
STUDENTS=${1:-12}
BIN=${2:-${CARGO_TARGET_DIR:-target}/release/phong-lab}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
python3 - "$WORK/class" "$STUDENTS" <<'PY'
import glob, os, shutil, sys
root, students = sys.argv[1], int(sys.argv[2])
pool = {}
for f in sorted(glob.glob('tests/exercises/students/*.wgsl') + glob.glob('tests/exercises/heldout-*/*.wgsl')):
    pool.setdefault(int(os.path.basename(f)[:2]), []).append(f)
for s in range(students):
    folder = os.path.join(root, f'student-{s:03d}')
    os.makedirs(folder)
    for n in range(1, 8):
        files = pool[n]
        shutil.copy(files[(s * 5 + n) % len(files)], os.path.join(folder, f'{n:02d}-mine.wgsl'))
PY
time_of() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; e=$(date +%s.%N); echo "$e - $s" | bc; }
check=$(time_of "$BIN" check "$WORK"/class/*/ --json)
report=$(time_of "$BIN" report "$WORK/class" --out "$WORK/report")
from=$(time_of "$BIN" report "$WORK/class" --out "$WORK/again" --from "$WORK/report/grades.jsonl")
kib=$(du -sk "$WORK/report" | cut -f1)
printf 'files\t%d\n' $((STUDENTS * 7))
printf 'check --json (s)\t%.1f\n' "$check"
printf 'report (s)\t%.1f\n' "$report"
printf 'report / check\t%.3f\n' "$(echo "$report / $check" | bc -l)"
printf 'report --from (s)\t%.2f\n' "$from"
printf 'folder (KiB)\t%d\n' "$kib"
printf 'folder per student (KiB)\t%.1f\n' "$(echo "$kib / $STUDENTS" | bc -l)"
