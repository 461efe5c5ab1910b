#!/bin/sh
# usage: scripts/render.sh prog.c [output.png]
# Builds fixedgl (release) with its GLUT and GLU, compiles a legacy GLUT
# program unmodified with the usual link line against our headers and
# libraries, runs it headless, and says where its PNG is.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
src=$1
name=$(basename "$src" .c)
out=${2:-$PWD/$name.png}
(cd "$root" && cargo build --release -q -p fixedgl -p fixedgl-glut -p fixedgl-glu)
"$root/scripts/dropin.sh" --no-build release >/dev/null
build=$root/target/render
mkdir -p "$build"
cc "$src" -I"$root/include" -L"$root/target/dropin" -lglut -lGLU -lGL -lm -o "$build/$name"
LD_LIBRARY_PATH="$root/target/dropin" FIXEDGL_GLUT_OUTPUT="$out" "$build/$name"
echo "rendered $src -> $out"
