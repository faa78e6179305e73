# Sourced by the tests that run a one-state model m's rhs: needs $work, $cc, $flags and $runtime.
# prints m_rhs at x = 1 with the default parameters
rhs_at_one() {
  cat > "$work/main.c" <<'CEOF'
#include <stdio.h>
#include "m.h"
int main(void)
{
    m_params p;
    double x = 1, xdot;
    m_default_params(&p);
    if (m_rhs(0, &x, NULL, &p, &xdot) != 0) return 1;
    printf("%.17g\n", xdot);
    return 0;
}
CEOF
  $cc $flags -I"$1" -I"$runtime" "$work/main.c" "$1/m.c" -lm -o "$work/prog" && "$work/prog"
}
close() {  # got want
  awk -v g="$1" -v w="$2" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(d <= 1e-12 * (w < 0 ? -w : w)) }'
}
