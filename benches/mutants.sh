#!/bin/bash
# One-token mutations of the seven reference solutions (seeded: deleted, doubled or swapped
# tokens, changed numbers, swapped lines), each checked: every one must end as a pass, a fail
# or one line with exit status 2, with no ERROR line, no crash and no time-out. The test
# `mutants_of_the_solutions_each_end_cleanly` runs 14 of them; this runs COUNT (default 200)
# and prints the counts. Usage: benches/mutants.sh [COUNT]
set -eu
cd "$(dirname "$0")/.."
PHONG_LAB_MUTANTS=${1:-200} cargo test --release --test render mutants_of_the_solutions_each_end_cleanly -- --nocapture 2>&1 |
  grep -E '^mutants:|test result|panicked'
