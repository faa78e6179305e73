#!/usr/bin/env bash
# A mechanical model without inputs has B with NX*0 entries: its jac_u computes nothing, so
# eomgen --stats and the header count 0 operations and 0 bytes of stack, the function body holds
# no arithmetic, and its comment says there are no inputs (not M^-1 ...). Checked on an n-link
# pendulum (scripts/nlink.sh) in both spellings of the solve and on models.def's free_body.
set -u
eomgen=$1 templates=$2 nlink=$3 models=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
bash "$nlink" 4 planar chain > "$work/chain.def"
check() {  # def model out [option...]
  local def=$1 model=$2 out=$3
  shift 3
  mkdir -p "$out"
  local stats
  stats=$("$eomgen" --templates "$templates" --model "$model" --stats -o "$out" "$@" "$def") || { echo "FAIL $model: eomgen"; fail=1; return; }
  local line
  line=$(printf '%s\n' "$stats" | grep "^$model jac_u ")
  [ "$line" = "$model jac_u 0 operations 0 stack-bytes" ] || { echo "FAIL $model $*: --stats says '$line'"; fail=1; }
  grep -q "^/\* B\[i\*NU + j\] = d xdot_i / d u_j, NX\*NU row-major; 0 operations; stack about 0 bytes. \*/" "$out/$model.h" \
    || { echo "FAIL $model $*: the header's jac_u comment:"; grep -A1 "B\[i\*NU" "$out/$model.h"; fail=1; }
  # the definition, from its comment to its closing brace
  local body
  body=$(awk -v f="${model}_jac_u(" '/^\/\* d udot\/du/ { c = $0 } index($0, "int " f) == 1 { on = 1; print c } on { print } on && /^}/ { exit }' "$out/$model.c")
  case "$body" in
    *"/* d udot/du: none, the model has no inputs (B has no entries). */"*) ;;
    *) echo "FAIL $model $*: the jac_u comment:"; printf '%s\n' "$body" | head -n 1; fail=1 ;;
  esac
  if printf '%s\n' "$body" | sed 1,3d | grep -qE '[-+*/] |M\^-1|mass_forcing'; then
    echo "FAIL $model $*: jac_u computes something:"; printf '%s\n' "$body"; fail=1
  fi
}
check "$work/chain.def" chain "$work/ldlt" --spelling mass_matrix
check "$work/chain.def" chain "$work/aba" --spelling articulated
check "$models" free_body "$work/free"
[ "$fail" -eq 0 ] && echo "jac_u of models without inputs: 0 operations, no computation"
exit $fail
