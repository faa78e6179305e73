#!/usr/bin/python3
"""SymPy physics.mechanics peer benchmark: the Quanser 3-DOF helicopter (problem 3 of the
"Exam in TTK4130 Modeling and Simulation, May 20 2015", "the exam" below).

Model (bench/README.md has it in full): generalized coordinates q = (lambda, epsilon, p) =
(travel, elevation, pitch), three point masses on massless rods, built from the exam's
transforms (NOT from its printed positions, which carry a sign error in y_b):

  A = N rotated by lambda about N.z;  B = A rotated by epsilon about A.x;  D = B rotated by p about B.y
  pitch axis  C  = O + La*B.y
  front rotor Pf = C + Lh*D.x (mass m_f, lift F_f*D.z)
  back rotor  Pb = C - Lh*D.x (mass m_b, lift F_b*D.z)
  counterweight Pc = O - Lw*B.y (mass m_c)
  gravity: potential energy g * sum m_k z_k (N.z up), no friction.

Measured with LagrangesMethod (Lagrangian T - U, rotor lifts in the forcelist), like
bench/sympy_nlink.py: derive_s, cse_c_s, ops, ns_per_call of the mass-matrix form M qdd = f
(M, f and a 3x3 Cholesky), and of the explicit form qdd = M^-1 f (M.LUsolve(f), row
"lagrange_explicit"); jac_f_s is the Jacobian w.r.t. [q; qdot] of f (mass-matrix row) or of the
explicit qdd (explicit row). The emitted C is also checked against the hand-written reference
tests/reference/helicopter_ref.c when that file exists.

Run with Debian's python (python3-sympy): /usr/bin/python3 bench/sympy_helicopter.py --help
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

import sympy as sp
import sympy.physics.mechanics as me

sys.dont_write_bytecode = True    # importing the shared machinery leaves no __pycache__ in bench/
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sympy_nlink import (CC, CFLAGS, Timeout, compile_and_time, cse_and_c,  # noqa: E402
                         dynamic_to_plain, harness_c, plain_symbols, print_table, test_state,
                         time_limit, write_csv)

HERE = os.path.dirname(os.path.abspath(__file__))
REF_DIR = os.path.join(HERE, "..", "tests", "reference")

# Parameters in C order (the field order of heli_ref_params), with the reference defaults.
PARAM_NAMES = ["La", "Lh", "Lw", "m_f", "m_b", "m_c", "g"]
PARAM_VALUES = [0.66, 0.18, 0.47, 0.7, 0.7, 1.9, 9.81]
INPUT_NAMES = ["F_f", "F_b"]
INPUT_VALUES = [4.0, 3.5]   # rotor lifts [N] at the benchmark state


def helicopter_system():
    """Frames, points and loads of the helicopter. Returns (q, L, forces, N, params, inputs, pts)."""
    lam, eps, p = q = me.dynamicsymbols("lambda epsilon p")
    La, Lh, Lw, m_f, m_b, m_c, g = params = sp.symbols(" ".join(PARAM_NAMES), positive=True)
    F_f, F_b = inputs = sp.symbols(" ".join(INPUT_NAMES), real=True)

    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [lam, N.z])      # T_a^i: travel about z_i
    B = A.orientnew("B", "Axis", [eps, A.x])      # T_b^a: elevation about the rotated x
    D = B.orientnew("D", "Axis", [p, B.y])        # T_d^c: pitch about the arm's y
    O = me.Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", La * B.y)                # T_c^b: La along y_b
    Pf = C.locatenew("Pf", Lh * D.x)              # T_f^d: +Lh along x_d
    Pb = C.locatenew("Pb", -Lh * D.x)             # back rotor: -Lh
    Pc = O.locatenew("Pc", -Lw * B.y)             # counterweight: -Lw along y_b
    C.v2pt_theory(O, N, B)
    Pf.v2pt_theory(C, N, D)
    Pb.v2pt_theory(C, N, D)
    Pc.v2pt_theory(O, N, B)

    parts = []
    for name, P, m in (("front", Pf, m_f), ("back", Pb, m_b), ("counterweight", Pc, m_c)):
        pa = me.Particle(name, P, m)
        pa.potential_energy = m * g * P.pos_from(O).dot(N.z)
        parts.append(pa)
    L = me.Lagrangian(N, *parts)
    forces = [(Pf, F_f * D.z), (Pb, F_b * D.z)]
    return q, L, forces, N, list(params), list(inputs), (O, Pf, Pb, Pc)


def check_printed_positions():
    """Compare the derived positions with the exam's printed r_f, r_b, r_c (outside timing)."""
    q, _, _, N, params, _, (O, Pf, Pb, Pc) = helicopter_system()
    lam, eps, p = q
    La, Lh, Lw = params[:3]
    cl, sl, ce, se, cp, s_p = sp.cos(lam), sp.sin(lam), sp.cos(eps), sp.sin(eps), sp.cos(p), sp.sin(p)
    printed = {
        "r_f": [Lh * cl * cp - Lh * sl * se * s_p - La * sl * ce,
                Lh * sl * cp + Lh * cl * se * s_p + La * cl * ce,
                -Lh * ce * s_p + La * se],
        "r_b": [-Lh * cl * cp + Lh * sl * se * s_p - La * sl * ce,
                Lh * sl * cp - Lh * cl * se * s_p + La * cl * ce,
                Lh * ce * s_p + La * se],
        "r_c": [Lw * sl * ce, -Lw * cl * ce, -Lw * se],
    }
    notes = []
    for name, P in (("r_f", Pf), ("r_b", Pb), ("r_c", Pc)):
        r = P.pos_from(O).to_matrix(N)
        for k, axis in enumerate("xyz"):
            d = sp.simplify(sp.expand(sp.expand_trig(r[k] - printed[name][k])))
            if d != 0:
                notes.append(f"printed {name} {axis}-component differs from the transforms by {d}")
    return notes


def reference_check(workdir, func_name, c_source):
    """Max |M - M_ref|, |f - f_ref| against tests/reference/helicopter_ref.c, or None."""
    ref_c = os.path.join(REF_DIR, "helicopter_ref.c")
    if not os.path.exists(ref_c):
        return None
    q0, u0 = test_state(3)
    x0 = ", ".join(repr(v) for v in q0 + u0)
    uin = ", ".join(repr(v) for v in INPUT_VALUES)
    src = f"""#include <math.h>
#include <stdio.h>
#include "helicopter_ref.h"
void {func_name}(const double *q, const double *u, const double *in, const double *p,
                 double *M, double *f);
int main(void)
{{
    const double x[6] = {{{x0}}}, in[2] = {{{uin}}};
    heli_ref_params rp;
    double M[9], f[3], Mr[9], fr[3], p[7], err = 0.0;
    int i;
    heli_ref_default_params(&rp);
    p[0] = rp.La; p[1] = rp.Lh; p[2] = rp.Lw; p[3] = rp.m_f; p[4] = rp.m_b; p[5] = rp.m_c;
    p[6] = rp.g;
    {func_name}(x, x + 3, in, p, M, f);
    heli_ref_mass_forcing(x, in, &rp, Mr, fr);
    for (i = 0; i < 9; ++i) err = fmax(err, fabs(M[i] - Mr[i]));
    for (i = 0; i < 3; ++i) err = fmax(err, fabs(f[i] - fr[i]));
    printf("%.3g\\n", err);
    return 0;
}}
"""
    fn_c = os.path.join(workdir, "heli_refcheck_fn.c")
    chk_c = os.path.join(workdir, "heli_refcheck.c")
    exe = os.path.join(workdir, "heli_refcheck")
    with open(fn_c, "w") as fh:
        fh.write(c_source)
    with open(chk_c, "w") as fh:
        fh.write(src)
    r = subprocess.run([CC, *CFLAGS, "-I", REF_DIR, chk_c, fn_c, ref_c, "-o", exe, "-lm"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        return f"reference check did not build: {r.stderr[-300:]}"
    return float(subprocess.run([exe], capture_output=True, text=True).stdout)


def main(argv=None):
    ap = argparse.ArgumentParser(
        description="SymPy LagrangesMethod benchmark of the Quanser 3-DOF helicopter.")
    ap.add_argument("--timeout", type=float, default=600.0,
                    help="seconds allowed for each symbolic step")
    ap.add_argument("--no-jacobian", action="store_true", help="skip the Jacobians")
    ap.add_argument("--no-explicit", action="store_true", help="skip the explicit form")
    ap.add_argument("--csv", metavar="FILE", help="write the machine-readable table here")
    ap.add_argument("--emit-dir", metavar="DIR", help="keep the emitted C and harnesses here")
    args = ap.parse_args(argv)
    print(f"# SymPy {sp.__version__}, Python {sys.version.split()[0]}, {CC} {' '.join(CFLAGS)}",
          flush=True)

    workdir = args.emit_dir or tempfile.mkdtemp(prefix="sympy_heli_")
    os.makedirs(workdir, exist_ok=True)
    q_sym, u_sym = plain_symbols("q", 3), plain_symbols("u", 3)
    q0, u0 = test_state(3)
    rows = []
    try:
        # --- derivation (timed from building the frames) ---
        base = {"model": "helicopter", "n": 3, "method": "lagrange", "status": "ok"}
        rows.append(base)
        try:
            with time_limit(args.timeout):
                t0 = time.perf_counter()
                q, L, forces, N, params, inputs, _ = helicopter_system()
                lm = me.LagrangesMethod(L, q, forcelist=forces, frame=N)
                lm.form_lagranges_equations()
                M, f = lm.mass_matrix, lm.forcing
                base["derive_s"] = time.perf_counter() - t0
        except Timeout:
            base.update(status="derive_timeout", derive_s=f">{args.timeout:g}")
            raise

        rep = dynamic_to_plain(q, None, q_sym, u_sym)
        c_args = [("q", q_sym), ("u", u_sym), ("in", inputs), ("p", params)]
        comment = ("Quanser 3-DOF helicopter, SymPy lagrange: M (row-major 3x3) and f of "
                   "M*qdd = f; q = (lambda, epsilon, p), in = (F_f, F_b), "
                   "p = (La, Lh, Lw, m_f, m_b, m_c, g)")
        with time_limit(args.timeout):
            t0 = time.perf_counter()
            Mp, fp = M.xreplace(rep), f.xreplace(rep)
            src, ops = cse_and_c("helicopter_lagrange_mf", [("M", list(Mp)), ("f", list(fp))],
                                 c_args, comment)
            base["cse_c_s"] = time.perf_counter() - t0
            base["ops"] = ops
        if not args.no_jacobian:
            try:
                with time_limit(args.timeout):
                    t0 = time.perf_counter()
                    fp.jacobian(q_sym + u_sym)
                    base["jac_f_s"] = time.perf_counter() - t0
            except Timeout:
                base["jac_f_s"] = f">{args.timeout:g}"
        h = harness_c("helicopter_lagrange_mf", 3, q0, u0, INPUT_VALUES, PARAM_VALUES)
        base.update(compile_and_time(workdir, "helicopter_lagrange", src, h))
        ref_err = reference_check(workdir, "helicopter_lagrange_mf", src)

        # --- explicit form qdd = M^-1 f ---
        if not args.no_explicit:
            ex = {"model": "helicopter", "n": 3, "method": "lagrange_explicit", "status": "ok"}
            rows.append(ex)
            try:
                with time_limit(args.timeout):
                    t0 = time.perf_counter()
                    qdd = Mp.LUsolve(fp)
                    ex["derive_s"] = base["derive_s"] + time.perf_counter() - t0
                with time_limit(args.timeout):
                    t0 = time.perf_counter()
                    src_x, ops_x = cse_and_c(
                        "helicopter_lagrange_qdd", [("a", list(qdd))], c_args,
                        "Quanser 3-DOF helicopter, SymPy lagrange, explicit qdd = M^-1 f "
                        "(M.LUsolve(f))")
                    ex["cse_c_s"] = time.perf_counter() - t0
                    ex["ops"] = ops_x
                if not args.no_jacobian:
                    try:
                        with time_limit(args.timeout):
                            t0 = time.perf_counter()
                            qdd.jacobian(q_sym + u_sym)
                            ex["jac_f_s"] = time.perf_counter() - t0
                    except Timeout:
                        ex["jac_f_s"] = f">{args.timeout:g}"
                hx = harness_c("helicopter_lagrange_qdd", 3, q0, u0, INPUT_VALUES,
                               PARAM_VALUES, explicit=True)
                ex.update(compile_and_time(workdir, "helicopter_lagrange_explicit", src_x, hx))
            except Timeout:
                ex["status"] = "timeout"
    except Timeout:
        ref_err = None
    finally:
        if not args.emit_dir:
            shutil.rmtree(workdir, ignore_errors=True)

    for r in rows:
        r.setdefault("load1", os.getloadavg()[0])
    print_table(rows)
    if len(rows) == 2 and rows[0].get("qdd") and rows[1].get("qdd"):
        d = max(abs(a - b) for a, b in zip(rows[0]["qdd"], rows[1]["qdd"]))
        print(f"mass-matrix vs explicit form: max |qdd difference| = {d:.3g}")
    if ref_err is not None:
        print(f"vs tests/reference/helicopter_ref.c: max |M - M_ref|, |f - f_ref| = {ref_err}")
    for note in check_printed_positions():
        print("note: " + note)
    if args.csv:
        write_csv(args.csv, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
