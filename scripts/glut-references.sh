#!/bin/sh
# Renders every GLUT program of glut-tests/programs through our GLUT + GLU on
# Mesa's OSMesa (target/dropin-mesa) and stores the images as the references
# in glut-tests/reference/. References always come from Mesa, never fixedgl.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/dropin.sh" >/dev/null
work=$root/target/glut-tests
mkdir -p "$work" "$root/glut-tests/reference"
for src in "$root"/glut-tests/programs/*.c; do
  name=$(basename "$src" .c)
  cc "$src" -I"$root/include" -L"$root/target/dropin-mesa" -lglut -lGLU -lGL -lm -o "$work/$name"
  envfile=$root/glut-tests/programs/$name.env
  (
    if [ -f "$envfile" ]; then set -a; . "$envfile"; set +a; fi
    cd "$work"
    LD_LIBRARY_PATH=$root/target/dropin-mesa FIXEDGL_GLUT_OUTPUT=$root/glut-tests/reference/$name.png "./$name"
  )
  echo "reference: glut-tests/reference/$name.png"
done
