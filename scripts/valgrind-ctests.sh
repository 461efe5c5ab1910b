#!/bin/sh
# Builds every c-test under c-tests/ against fixedgl and runs each under
# valgrind (memcheck) with --error-exitcode=1 --leak-check=full; a test
# passes with zero errors and zero leaked bytes ("definitely", "indirectly"
# and "possibly" lost all 0). Logs go to target/valgrind/<test>.log.
# scripts/valgrind.supp names the one allocation of the Rust standard library
# it suppresses (a per-thread handle, made once), and why.
#
# Usage: scripts/valgrind-ctests.sh [name-filter]
# Builds the cdylib and our libGLU (c-tests/glu/ dlopen it beside the
# cdylib) in the dev profile first.
set -eu
cd "$(dirname "$0")/.."
filter="${1:-}"
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind)"; exit 2; }
cargo build -q -p fixedgl -p fixedgl-glu
lib=target/debug
out=target/valgrind
mkdir -p "$out/lib"
# The cdylib's soname is libGL.so.1: programs find fixedgl under that name.
ln -sfn "$PWD/$lib/libfixedgl.so" "$out/lib/libGL.so.1"
cc=${CC:-cc}
flags="-std=gnu99 -O1 -g -Wall -Iinclude -Ic-tests"
$cc $flags -c c-tests/harness.c -o "$out/harness.o"
pass=0; fail=0; failed=""
start=$(date +%s)
for src in $(find c-tests -mindepth 2 -name '*.c' | sort); do
    name=$(echo "${src#c-tests/}" | sed 's/\.c$//; s#/#__#g')
    case "$name" in *"$filter"*) ;; *) continue ;; esac
    prog="$out/$name"
    $cc $flags "$src" "$out/harness.o" -o "$prog" -L$lib -lfixedgl -Wl,--disable-new-dtags -Wl,-rpath,"$PWD/$out/lib" -lm
    log="$out/$name.log"
    if valgrind --suppressions=scripts/valgrind.supp --error-exitcode=1 --leak-check=full --show-leak-kinds=definite,indirect,possible \
        --errors-for-leak-kinds=definite,indirect,possible --log-file="$log" "$prog" "$out/$name.png" >/dev/null 2>&1 \
        && grep -q "ERROR SUMMARY: 0 errors" "$log"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1)); failed="$failed $name"
        echo "FAIL $name (see $log)"; grep -E "ERROR SUMMARY|definitely|indirectly|possibly" "$log" | sed 's/^/    /'
    fi
done
echo "valgrind: $pass passed, $fail failed, $(( $(date +%s) - start )) s${failed:+; failed:$failed}"
[ "$fail" -eq 0 ]
