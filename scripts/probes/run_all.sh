#!/bin/sh
# Build and run every probe against the system libOSMesa (Mesa's llvmpipe).
# Usage: sh scripts/probes/run_all.sh [outdir]   (default /tmp/mesa-probes)
set -e
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-/tmp/mesa-probes}
mkdir -p "$out"
for src in "$here"/p*.c; do
    name=$(basename "$src" .c)
    cc -O1 -o "$out/$name" "$src" -lOSMesa -lm
    echo "=== $name"
    "$out/$name"
done
