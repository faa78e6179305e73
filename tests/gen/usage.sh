#!/usr/bin/env bash
# eomgen's command line: every malformed invocation exits 2 with one "eomgen: " line naming the
# problem (and the pointer to --help) on stderr, and writes nothing; a valid --symbol-offset
# generates.
set -u
eomgen=$1 templates=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
cat > "$work/m.def" <<'DEF'
model m "x' = -x"
  state x = 1
  der(x) = -x
end
DEF

# expect_usage MESSAGE_REGEX ARGS...
expect_usage() {
  local re=$1
  shift
  rm -rf "$work/out"
  "$eomgen" --templates "$templates" -o "$work/out" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAIL ($*): exit status $rc, expected 2"; fail=1
  elif ! head -n 1 "$work/stderr" | grep -Eq "^eomgen: $re"; then
    echo "FAIL ($*): stderr does not start with 'eomgen: $re':"; cat "$work/stderr"; fail=1
  elif [ "$(wc -l < "$work/stderr")" -ne 2 ] || ! tail -n 1 "$work/stderr" | grep -q "see eomgen --help"; then
    echo "FAIL ($*): stderr is not the message and the --help pointer:"; cat "$work/stderr"; fail=1
  elif [ -e "$work/out" ]; then
    echo "FAIL ($*): wrote $work/out"; fail=1
  fi
}

m=$work/m.def
for bad in x 1x -1 100001 99999999999999999999 " 5" "+5" "5 " "" 0x10 1e3; do
  expect_usage "--symbol-offset takes a whole number from 0 to 100000, not '" --symbol-offset "$bad" "$m"
done
expect_usage "option --symbol-offset needs a value" "$m" --symbol-offset
expect_usage "unknown option '--bogus'" --bogus "$m"
# the choices of how rhs and jac_x are spelled: a value outside the documented ones, or none
for bad in bogus "" Loops "loops "; do
  expect_usage "--jac-x-form takes auto, straight_line or loops, not '" --jac-x-form "$bad" "$m"
  expect_usage "--spelling takes auto, articulated or mass_matrix, not '" --spelling "$bad" "$m"
done
expect_usage "option --jac-x-form needs a value" "$m" --jac-x-form
expect_usage "more than one model file given" "$m" "$m"
expect_usage "no model file given"
expect_usage "option --model needs a value" "$m" --model
# a subcommand after the generator's options (no file of that name in $work)
cd "$work" || exit 1
for sub in latex linearize stability erk-kernels; do
  expect_usage "the subcommand '$sub' must come first, before any option" "$sub" "$m"
  expect_usage "the subcommand '$sub' must come first, before any option" "$sub"
done

# eomgen stability and erk-kernels: an unreadable tableau file is an I/O error (2), an error in
# its text exits 1 with FILE:LINE
printf 'method x 1 1\nfoo 1\nend\n' > "$work/bad.tab"
for sub in stability erk-kernels; do
  args=(-o "$work/k" --tableaus); [ "$sub" = stability ] && args=(--all --tableaus)
  "$eomgen" "$sub" "${args[@]}" "$work/nonexistent.tab" > /dev/null 2> "$work/stderr"
  [ $? -eq 2 ] && grep -q "nonexistent.tab: cannot open" "$work/stderr" ||
    { echo "FAIL: $sub on a missing tableau file: not exit 2:"; cat "$work/stderr"; fail=1; }
  "$eomgen" "$sub" "${args[@]}" "$work/bad.tab" > /dev/null 2> "$work/stderr"
  [ $? -eq 1 ] && grep -q "bad.tab:2: unknown key 'foo'" "$work/stderr" ||
    { echo "FAIL: $sub on a malformed tableau file: not exit 1 at line 2:"; cat "$work/stderr"; fail=1; }
done

for ok in 0 7 100000; do
  rm -rf "$work/out"
  if ! "$eomgen" --templates "$templates" -o "$work/out" --symbol-offset "$ok" "$m" 2> "$work/stderr" ||
     [ ! -s "$work/out/m.c" ]; then
    echo "FAIL: --symbol-offset $ok did not generate:"; cat "$work/stderr"; fail=1
  fi
done
[ "$fail" -eq 0 ] && echo "all usage errors reported"
exit "$fail"
