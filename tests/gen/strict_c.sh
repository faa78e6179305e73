#!/usr/bin/env bash
# Emitted C: compiles with every strict warning as an error (with gcc and, where present, clang),
# includes nothing beyond <math.h>, <stddef.h> and the runtime's eom_model.h, calls no allocator,
# and keeps no mutable global state (no objects in .data or .bss).
set -u
cc=$1 generated=$2 runtime=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flags="-std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wdouble-promotion -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wcast-qual -Wfloat-equal"
status=0
compilers="$cc"
command -v clang >/dev/null 2>&1 && compilers="$compilers clang"
for f in "$generated"/*.c; do
  name=$(basename "$f" .c)
  for c in $compilers; do
    for opt in -O0 -O2; do
      if ! $c $flags $opt -I"$generated" -I"$runtime" -c "$f" -o "$work/$name.o"; then
        echo "$name.c does not compile cleanly with $c $opt"; status=1
      fi
    done
  done
  bad_includes=$(grep -E '^[ \t]*#[ \t]*include' "$f" "$generated/$name.h" 2>/dev/null |
                 grep -vE '<math\.h>|<stddef\.h>|"eom_model\.h"|"'"$name"'\.h"' || true)
  [ -z "$bad_includes" ] || { echo "$name: unexpected include: $bad_includes"; status=1; }
  if grep -nE '\b(malloc|calloc|realloc|free|alloca)\b' "$f"; then echo "$name.c allocates"; status=1; fi
  # const tables of pointers live in .data.rel.ro (read-only after relocation); .data/.bss are writable
  mutable=$(objdump -t "$work/$name.o" | grep -E '[[:space:]](\.data|\.bss|\*COM\*)[[:space:]]' | awk '{print $NF}')
  [ -z "$mutable" ] || { echo "$name.c has mutable globals: $mutable"; status=1; }
done
exit $status
