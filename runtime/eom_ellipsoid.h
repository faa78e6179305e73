/* eom_ellipsoid.h - the solid of uniform density that draws a rigid body: the ellipsoid with the
 * body's mass and its inertia about the centre of mass.
 *
 * The principal moments J1, J2, J3 and axes are the eigenvalues and eigenvectors of the symmetric
 * inertia tensor (cyclic Jacobi rotations). A solid ellipsoid of mass m and semi-axes a, b, c along
 * its principal axes has J1 = m (b^2 + c^2)/5, J2 = m (a^2 + c^2)/5, J3 = m (a^2 + b^2)/5, so
 *   a^2 = 5 (J2 + J3 - J1) / (2 m),  b^2 = 5 (J1 + J3 - J2) / (2 m),  c^2 = 5 (J1 + J2 - J3) / (2 m).
 * Real bodies satisfy the triangle inequality J1 <= J2 + J3 (with equality only for a flat body),
 * so a square that comes out negative or zero (a flat body, a point-like one, rounding) is drawn at
 * EOM_ELLIPSOID_MIN_AXIS times the largest semi-axis, and a body with no positive mass or no
 * positive semi-axis has no ellipsoid (EOM_ERR_BAD_ARGUMENT): it is drawn as its centre's point.
 */
#ifndef EOM_ELLIPSOID_H
#define EOM_ELLIPSOID_H

#define EOM_ELLIPSOID_MIN_AXIS 0.05

/* From mass m and inertia I = (I11, I22, I33, I12, I13, I23) in body axes: the semi-axes
 * axes[0..2] and the principal axes as the columns of E (row-major 3x3, a rotation: det E = +1),
 * body axes -> principal axes, so the ellipsoid in body axes is E diag(axes)^2 E^T.
 * EOM_OK, EOM_ERR_BAD_ARGUMENT (m or every square not positive, or not finite). */
int eom_ellipsoid_axes(double m, const double *I, double *axes, double *E);

#endif
