#!/usr/bin/env bash
# Units from the model (docs/language.md, Units) through the emitted descriptor into eomsim's
# --columns sidecar and scripts/eom-plot's labels, against the model text itself: each
# declaration's [..] as models.def writes it (read here by sed, spaces collapsed), a coordinate's
# rate in its unit per s, J and m for the energies and positions of a model in coherent SI units
# (the helicopter) and none for one in gw cm s (the gyrocompass).
#   units_test.sh EOMSIM EOM_PLOT MODELS_DEF
set -u
eomsim=$1 plot=$2 models=$3
. "$(dirname "$0")/test_lib.sh"

# declared MODEL NAME: the unit on NAME's declaration line in MODEL's block, "" when none.
declared() {
    sed -n "/^model $1 /,/^end/p" "$models" |
        sed -n "s/^ *\(parameter\|input\|state\|coordinate\|output\) $2 = [^#]*\[\([^]]*\)\] *\(#.*\)\{0,1\}$/\2/p" |
        tr -s ' ' | head -n 1
}
# sidecar_unit FILE NAME: the unit line of column NAME.
sidecar_unit() {
    local n
    n=$(awk -v name="$2" '$1 == "column" && $3 == name { print $2 }' "$1")
    awk -v n="$n" '$1 == "unit" && $2 == n { sub(/^unit [0-9]+ /, ""); print }' "$1"
}

for model in helicopter tank damped_pendulum gyrocompass; do
    # the gyrocompass is stiff for rk4 at the default step: a short run with a small one
    "$eomsim" "$model" --t-end 0.01 --h 1e-5 --every 100 --extra --columns "$model.columns" > "$model.csv"
    check $? "eomsim $model --columns"
    for kind in coordinate state input output; do
        for name in $(awk -v k="$kind" '$1 == "column" && $4 == k { print $3 }' "$model.columns"); do
            want=$(declared "$model" "$name")
            got=$(sidecar_unit "$model.columns" "$name")
            [ "$got" = "$want" ]
            check $? "$model: $name has unit '$got' in the sidecar, '$want' in models.def"
            if [ "$kind" = coordinate ]; then
                rate=$(sidecar_unit "$model.columns" "${name}_dot")
                [ "$rate" = "$([ -n "$want" ] && echo "$want/s")" ]
                check $? "$model: ${name}_dot has unit '$rate', not the unit of $name per s"
            fi
        done
    done
done
# Parameters declared with units all over the catalogue: at least the helicopter's coordinates
# and the tank's states must have been found, or the checks above compared nothing.
[ "$(declared helicopter epsilon)" = rad ] && [ "$(declared tank h)" = m ] && [ "$(declared tank C)" = "kg/(s*m^0.5)" ]
check $? "the transcription of models.def found no units"

for c in T U; do
    [ "$(sidecar_unit helicopter.columns $c)" = J ]
    check $? "helicopter: $c is not in J"
    [ -z "$(sidecar_unit gyrocompass.columns $c)" ]
    check $? "gyrocompass (gw cm s): $c has a unit"
done
[ "$(sidecar_unit helicopter.columns front_rotor.x)" = m ] && [ "$(sidecar_unit helicopter.columns t)" = s ]
check $? "helicopter: positions not in m or t not in s"

# The plot's labels: curve titles "name [unit]", the shared unit on the y axis, the energies in J.
EOM_PLOT_KEEP=1 "$plot" helicopter.csv > /dev/null
check $? "eom-plot helicopter.csv"
gp=helicopter.png.gp.tmp
for want in "title 'epsilon [rad]'" "title 'epsilon_dot [rad/s]'" "set ylabel '[rad]'" "title 'F_f [N]'" \
    "set ylabel 'T, U, T + U [J]'" "set xlabel 't [s]'" "set xlabel 'x [m]'" "title 'travel_rate [rad/s]'"; do
    grep -qF "$want" "$gp"
    check $? "helicopter's plot has no $want"
done
EOM_PLOT_KEEP=1 "$plot" gyrocompass.csv > /dev/null
grep -qF "set ylabel 'T, U, T + U'" gyrocompass.png.gp.tmp
check $? "gyrocompass's energy panel is not unlabelled"
finish units_test
