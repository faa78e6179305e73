#!/bin/sh
# real_line.sh EOMGEN TEMPLATES MODELS.def - the real type of a model: its `real float` line emits
# float, `--real double` overrides it (and --real float a model without the line), a file whose
# models differ in real type without --real is refused (its registry compiles in one type), and float
# emission is deterministic (the same text after making 1000 GiNaC symbols first, as
# tests/gen/determinism.sh checks for double).
set -u
eomgen=$1 templates=$2 models=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
status=0
fail() { echo "FAIL: $*"; status=1; }
cat > "$dir/m.def" <<'DEF'
model lined "a model with a real line"
  real float
  state x = 1.5
  der(x) = -sin(x)
end
model plain "a model without one"
  state x = 1.5
  der(x) = -sin(x)
end
DEF
run() { out=$1; def=$2; shift 2; "$eomgen" --templates "$templates" -o "$dir/$out" "$@" "$dir/$def" || fail "eomgen $*"; }
sed -n '1,5p' "$dir/m.def" > "$dir/lined.def"
sed -n '6,9p' "$dir/m.def" > "$dir/plain.def"
run lined lined.def
run plain plain.def
run double m.def --real double
run float m.def --real float
if "$eomgen" --templates "$templates" -o "$dir/mixed" "$dir/m.def" 2> "$dir/mixed.err"; then
    fail "a file of float and double models without --real is accepted"
fi
grep -q "m.def:6:1: model 'plain' is emitted in double but model 'lined' (line 1) in float" "$dir/mixed.err" ||
    fail "the mixed file's error: $(cat "$dir/mixed.err")"
[ ! -e "$dir/mixed/eom_models.c" ] || fail "the mixed file wrote a registry"
grep -q 'sinf(x\[0\])' "$dir/lined/lined.c" || fail "the real float line does not emit float"
grep -q 'sin(x\[0\])' "$dir/plain/plain.c" || fail "a model without a real line is not double"
grep -q 'sin(x\[0\])' "$dir/double/lined.c" || fail "--real double does not override the real line"
grep -q 'sinf(x\[0\])' "$dir/float/plain.c" || fail "--real float does not apply to a model without a line"
"$eomgen" --templates "$templates" --real float -o "$dir/a" "$models" || fail "float generation"
"$eomgen" --templates "$templates" --real float --symbol-offset 1000 -o "$dir/b" "$models" || fail "float generation"
diff -r "$dir/a" "$dir/b" >/dev/null || fail "float emission depends on the symbol numbering"
[ $status = 0 ] && echo "real lines, --real and float determinism: ok"
exit $status
