/* Prints the reference equilibrium theta gamma alpha phi (rad) of the compass with the paper's
 * constants (gyro_paper_params, damped, xi = 30 deg, v = 0.67 m/s, K = 90 deg: the defaults of
 * the model gyrocompass drafted in docs/gyrocompass.md), for settling_test.sh. */
#include "gyro_ref.h"

#include <stdio.h>

int main(void)
{
    const double pi = 3.14159265358979323846;
    gyro_params p;
    double q[GYRO_NR] = { 0.0 };
    gyro_paper_params(&p, pi / 6.0, 0.67, pi / 2.0, 1);
    if (gyro_equilibrium(&p, q) < 0) {
        fprintf(stderr, "gyro_equilibrium: Newton did not converge\n");
        return 1;
    }
    printf("%.17g %.17g %.17g %.17g\n", q[0], q[1], q[2], q[3]);
    return 0;
}
