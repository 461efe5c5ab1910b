#!/bin/sh
# Runs the stress suite (tests/stress.rs, fixed seeds) and writes its table
# of cases, worst errors and outcomes to docs/STRESS-REPORT.md.
set -eu
cd "$(dirname "$0")/.."
STRESS_REPORT="$PWD/docs/STRESS-REPORT.md" cargo test -p fixedgl --test stress -- --nocapture
echo "wrote docs/STRESS-REPORT.md"
