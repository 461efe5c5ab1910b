#!/bin/sh
# Builds the drop-in folders for GLUT programs (see glut/README.md):
#   target/dropin/       libGL.so.1 = fixedgl (target/<profile>/libfixedgl.so)
#   target/dropin-mesa/  libGL.so.1 = Mesa's libOSMesa.so.8
# Both hold our libglut.so.3 / libglut.so.3.12 / libglut.so and libGLU.so.1 /
# libGLU.so (symlinks into target/<profile>), and pkgconfig/{gl,glu,glut}.pc.
# Run a program with LD_LIBRARY_PATH=target/dropin-mesa (or target/dropin).
#
# usage: scripts/dropin.sh [--no-build] [debug|release]
set -eu
build=1
if [ "${1:-}" = "--no-build" ]; then build=0; shift; fi
profile=${1:-debug}
root=$(cd "$(dirname "$0")/.." && pwd)
target=${CARGO_TARGET_DIR:-$root/target}
case $profile in
  debug) flag= ;;
  release) flag=--release ;;
  *) echo "dropin.sh: profile must be debug or release" >&2; exit 2 ;;
esac
if [ $build = 1 ]; then
  (cd "$root" && cargo build $flag -p fixedgl-glut -p fixedgl-glu)
  (cd "$root" && cargo build $flag -p fixedgl) || echo "dropin.sh: note: fixedgl did not build; target/dropin gets no libGL" >&2
fi
libs=$target/$profile
osmesa=/usr/lib/x86_64-linux-gnu/libOSMesa.so.8

fill() { # fill <dir> <libGL.so.1 target> <description>
  dir=$1; gl=$2; desc=$3
  mkdir -p "$dir/pkgconfig"
  for n in libglut.so.3 libglut.so.3.12 libglut.so; do ln -sfn "$libs/libglut.so" "$dir/$n"; done
  for n in libGLU.so.1 libGLU.so; do ln -sfn "$libs/libGLU.so" "$dir/$n"; done
  rm -f "$dir/libGL.so.1" "$dir/libGL.so"
  if [ -e "$gl" ]; then
    ln -sfn "$gl" "$dir/libGL.so.1"
    # A link-time libGL.so only where its soname is libGL.so.1; otherwise
    # programs link against the system's libGL.so (soname libGL.so.1 too).
    if readelf -d "$gl" 2>/dev/null | grep -q 'SONAME.*\[libGL\.so\.1\]'; then
      ln -sfn "$gl" "$dir/libGL.so"
    fi
  else
    echo "dropin.sh: warning: $gl missing; $dir has no libGL.so.1" >&2
  fi
  for pc in gl glu glut; do
    sed -e "s|@LIBDIR@|$dir|" -e "s|@INCLUDEDIR@|$root/include|" -e "s|@GL_DESCRIPTION@|$desc|" \
      "$root/pkgconfig/$pc.pc.in" > "$dir/pkgconfig/$pc.pc"
  done
}

fill "$target/dropin" "$libs/libfixedgl.so" "fixedgl"
fill "$target/dropin-mesa" "$osmesa" "Mesa OSMesa"
if [ -e "$libs/libfixedgl.so" ] && ! readelf -d "$libs/libfixedgl.so" | grep -q 'SONAME.*\[libGL\.so\.1\]'; then
  echo "dropin.sh: note: libfixedgl.so has no soname libGL.so.1 yet (the loader still finds it as libGL.so.1)" >&2
fi
echo "$target/dropin $target/dropin-mesa"
