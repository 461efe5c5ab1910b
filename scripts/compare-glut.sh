#!/bin/sh
# usage: scripts/compare-glut.sh prog.c [KEY=VALUE...]
# Renders a GLUT program through our GLUT with Mesa (target/dropin-mesa) and
# with fixedgl (target/dropin) -- only the GL library differs -- and writes
# target/glut-compare/<name>/{mesa.png,fixedgl.png,diff.png}, then prints the
# error figures (pixels off by >1/255, coverage differences, max difference).
# Extra KEY=VALUE arguments are passed as environment (e.g. FIXEDGL_GLUT_FRAMES=10).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
src=$1; shift
name=$(basename "$src" .c)
out=$root/target/glut-compare/$name
mkdir -p "$out"
"$root/scripts/dropin.sh" >/dev/null
cc "$src" -I"$root/include" -L"$root/target/dropin-mesa" -lglut -lGLU -lGL -lm -o "$out/$name"
for side in mesa fixedgl; do
  dir=$root/target/dropin-mesa; [ $side = fixedgl ] && dir=$root/target/dropin
  (cd "$out" && env LD_LIBRARY_PATH="$dir" FIXEDGL_GLUT_OUTPUT="$out/$side.png" "$@" "./$name") \
    || echo "compare-glut: $side run failed (status $?)" >&2
done
"$root/target/debug/glut-compare" "$out/mesa.png" "$out/fixedgl.png" "$out/diff.png"
