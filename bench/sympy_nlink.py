#!/usr/bin/python3
"""SymPy physics.mechanics peer benchmark: n-link pendulum, planar and 3-D.

For every (model, n, method) this measures, in a fresh Python process (so SymPy's cache holds
nothing from a previous case):

  derive_s     wall time from building frames/points to having M(q) and f(q, u) of M*udot = f
               (KanesMethod.kanes_equations or LagrangesMethod.form_lagranges_equations, then the
               mass_matrix and forcing properties)
  cse_c_s      wall time of one joint sympy.cse over all n^2 entries of M and the n of f, plus
               printing that as a C99 function (C99CodePrinter)
  ops          sympy.count_ops of the cse replacements plus the reduced outputs
  ns_per_call  one call of that C function (gcc -O2) plus a small dense Cholesky solve of
               M a = f, in a timing harness (best of 50 rounds of >= 2 ms)
  jac_f_s      (--jacobian) wall time of f.jacobian([q; u]) on the forcing vector
  compile_s    gcc -O2 -c time of the emitted function
  load1        the machine's 1-minute load average when the case finished (to judge noise)
  runs         how many times the case ran (--repeat K: the row is the run with the least
               derive_s + cse_c_s; cases over --repeat-max-s run once)
  jac_s        (--jacobian) wall time of both Jacobians that eomgen's jac_x and jac_u are made
               of: the bracket G = d(f - M a)/d[q; u] with a the acceleration symbols (formed as
               f.jacobian([q; u]), the jac_f_s step, minus (M a).jacobian([q; u])), and
               B = d f/d inputs, which has no columns: the pendulum has no inputs, as eomgen's
  all_cse_c_s  (--jacobian) wall time of one joint sympy.cse over M, f and G (and the empty B)
               plus printing that as one C99 function; derive_s + jac_s + all_cse_c_s is the
               peer of eomgen's whole run (derivation, M, f, both Jacobians, C)
  all_ops      (--jacobian) sympy.count_ops of that joint cse, as ops

Models (exact definitions in bench/README.md): point masses m_i at the ends of massless rods of
length l_i, relative joint angles, generalized speeds u = qdot, uniform gravity g.
  planar  one coordinate per link: A_i = A_{i-1} rotated by q_i about z, mass at
          P_i = P_{i-1} - l_i*A_i.y, gravity -g*N.y (y up)
  3d      two coordinates per link: A_i = B_{i-1} rotated by q_{2i-1} about B_{i-1}.x, then
          B_i = A_i rotated by q_{2i} about A_i.y, mass at P_i = P_{i-1} - l_i*B_i.z,
          gravity -g*N.z (z up)

Run with Debian's python (python3-sympy): /usr/bin/python3 bench/sympy_nlink.py --help
No network access; scratch files go to a temporary directory (or --emit-dir).
"""

import argparse
import contextlib
import csv
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import sympy as sp
import sympy.physics.mechanics as me
from sympy.printing.c import C99CodePrinter

CSV_COLUMNS = ["model", "n", "method", "derive_s", "cse_c_s", "ops", "ns_per_call",
               "jac_f_s", "compile_s", "status", "load1", "runs", "jac_s", "all_cse_c_s",
               "all_ops"]
CC = os.environ.get("CC", "gcc")
CFLAGS = ["-O2", "-std=c99"]


# --------------------------------------------------------------------------------------------
# Common machinery (also imported by bench/sympy_helicopter.py)
# --------------------------------------------------------------------------------------------

class Timeout(Exception):
    """Raised inside a time_limit() block when its wall-clock budget runs out."""


@contextlib.contextmanager
def time_limit(seconds):
    """Interrupt the enclosed (pure-Python, i.e. SymPy) work after `seconds` of wall time."""
    if not seconds or seconds <= 0:
        yield
        return

    def on_alarm(signum, frame):
        raise Timeout()

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def plain_symbols(prefix, count, start=1):
    """Plain (non-function) symbols prefix1..prefixN used in the emitted C."""
    return [sp.Symbol(f"{prefix}{i}", real=True) for i in range(start, start + count)]


def dynamic_to_plain(q_dyn, u_dyn, q_sym, u_sym):
    """xreplace map from q_i(t), u_i(t) and q_i'(t) (Lagrange's speeds) to plain symbols."""
    t = me.dynamicsymbols._t
    rep = {}
    for qd, qs, us in zip(q_dyn, q_sym, u_sym):
        rep[sp.Derivative(qd, t)] = us
        rep[qd] = qs
    if u_dyn is not None:
        for ud, us in zip(u_dyn, u_sym):
            rep[ud] = us
    return rep


def cse_and_c(func_name, outputs, args, comment):
    """One joint CSE over all outputs, then a C99 function.

    outputs: list of (c_array_name, [expr, ...]) written as name[k] = expr_k.
    args:    list of (c_array_name, [Symbol, ...]) read as const double sym = name[k].
    Returns (c_source, ops) with ops = count_ops(replacements) + count_ops(reduced outputs).
    """
    flat = [e for _, exprs in outputs for e in exprs]
    repl, reduced = sp.cse(flat, symbols=sp.numbered_symbols("w"))
    ops = sum(sp.count_ops(rhs) for _, rhs in repl) + sum(sp.count_ops(e) for e in reduced)

    pr = C99CodePrinter()
    arg_decl = ", ".join([f"const double *restrict {a}" for a, _ in args]
                         + [f"double *restrict {o}" for o, _ in outputs])
    lines = [f"/* {comment} */",
             f"/* Emitted by SymPy {sp.__version__} (C99CodePrinter after one joint cse): "
             f"{ops} operations (count_ops). */",
             "#include <math.h>", "",
             f"void {func_name}({arg_decl});", "",
             f"void {func_name}({arg_decl})", "{"]
    for a, syms in list(args) + list(outputs):
        if not syms:
            lines.append(f"    (void){a};")
    for a, syms in args:
        for k, s in enumerate(syms):
            lines.append(f"    const double {pr.doprint(s)} = {a}[{k}];")
    for sym, rhs in repl:
        lines.append(f"    const double {sym} = {pr.doprint(rhs)};")
    k = 0
    for o, exprs in outputs:
        for j in range(len(exprs)):
            lines.append(f"    {o}[{j}] = {pr.doprint(reduced[k])};")
            k += 1
    lines.append("}")
    return "\n".join(lines) + "\n", ops


def _c_array(values):
    return "{" + ", ".join(repr(float(v)) for v in values) + "}"


def harness_c(func_name, nq, q0, u0, inputs, params, explicit=False):
    """A timing harness for `func_name(q, u, in, p, M, f)` (or `(q, u, in, p, a)` if explicit).

    Prints the accelerations at the base state (one per line, 'qdd k value') and then
    'ns_per_call X': the best of 50 rounds (each >= 2 ms) of (evaluate, Cholesky-solve M a = f),
    with q[0] jiggled by 1e-9 every other call so that nothing can be hoisted out of the loop.
    Many short rounds and the minimum: on a shared, loaded machine some rounds run unpreempted.
    """
    nin = max(1, len(inputs))
    if explicit:
        proto = (f"void {func_name}(const double *restrict q, const double *restrict u, "
                 "const double *restrict in, const double *restrict p, double *restrict a);")
        body = f"    {func_name}(q, u, in, p, a);\n    return 0;"
    else:
        proto = (f"void {func_name}(const double *restrict q, const double *restrict u, "
                 "const double *restrict in, const double *restrict p, "
                 "double *restrict M, double *restrict f);")
        body = f"    {func_name}(q, u, in, p, M, f);\n    return chol_solve(M, f, a);"
    return f"""/* timing harness for {func_name} (bench/sympy_nlink.py) */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <time.h>

#define NQ {nq}
{proto}

static const double q_base[NQ] = {_c_array(q0)};
static const double u_base[NQ] = {_c_array(u0)};
static const double in[{nin}] = {_c_array(inputs or [0.0])};
static const double p[{max(1, len(params))}] = {_c_array(params or [0.0])};

/* Solve M a = f in place by Cholesky (M symmetric positive definite, row-major). */
static int chol_solve(double *M, double *f, double *a)
{{
    int i, j, k;
    for (j = 0; j < NQ; ++j) {{
        double d = M[j * NQ + j];
        for (k = 0; k < j; ++k) d -= M[j * NQ + k] * M[j * NQ + k];
        if (!(d > 0.0)) return 1;
        d = sqrt(d);
        M[j * NQ + j] = d;
        for (i = j + 1; i < NQ; ++i) {{
            double s = M[i * NQ + j];
            for (k = 0; k < j; ++k) s -= M[i * NQ + k] * M[j * NQ + k];
            M[i * NQ + j] = s / d;
        }}
    }}
    for (i = 0; i < NQ; ++i) {{          /* L y = f */
        double s = f[i];
        for (k = 0; k < i; ++k) s -= M[i * NQ + k] * a[k];
        a[i] = s / M[i * NQ + i];
    }}
    for (i = NQ - 1; i >= 0; --i) {{     /* L^T a = y */
        double s = a[i];
        for (k = i + 1; k < NQ; ++k) s -= M[k * NQ + i] * a[k];
        a[i] = s / M[i * NQ + i];
    }}
    return 0;
}}

static double M[NQ * NQ], f[NQ], a[NQ], q[NQ], u[NQ];

static int step(void)
{{
    (void)M; (void)f;
{body}
}}

static double now(void)
{{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}}

static double run(long iters, double *sink)
{{
    long i;
    double t0 = now();
    for (i = 0; i < iters; ++i) {{
        q[0] = q_base[0] + ((i & 1) ? 1e-9 : 0.0);
        step();
        *sink += a[NQ - 1];
    }}
    return now() - t0;
}}

int main(void)
{{
    int i, r, err;
    long iters;
    double sink = 0.0, best = 1e300;
    for (i = 0; i < NQ; ++i) {{ q[i] = q_base[i]; u[i] = u_base[i]; }}
    err = step();
    if (err) {{ printf("error %d\\n", err); return 1; }}
    for (i = 0; i < NQ; ++i) printf("qdd %d %.17g\\n", i, a[i]);
    for (iters = 16; run(iters, &sink) < 0.002 && iters < (1L << 40); iters *= 2) {{}}
    for (r = 0; r < 50; ++r) {{
        double t = run(iters, &sink);
        if (t < best) best = t;
    }}
    printf("ns_per_call %.2f\\n", 1e9 * best / iters);
    printf("sink %g\\n", sink);
    return 0;
}}
"""


def compile_and_time(workdir, stem, c_source, harness_source, timeout=None, extra_c=()):
    """Compile the emitted function (timed) and the harness, run it.

    Returns dict(compile_s, ns_per_call, qdd) or raises RuntimeError with the compiler/run output.
    extra_c: further C files linked into the harness (e.g. a hand-written reference).
    """
    fn_c = os.path.join(workdir, stem + ".c")
    fn_o = os.path.join(workdir, stem + ".o")
    h_c = os.path.join(workdir, stem + "_harness.c")
    exe = os.path.join(workdir, stem + "_harness")
    with open(fn_c, "w") as fh:
        fh.write(c_source)
    with open(h_c, "w") as fh:
        fh.write(harness_source)

    def cc(cmd):
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{r.stderr[-2000:]}")

    t0 = time.perf_counter()
    cc([CC, *CFLAGS, "-c", fn_c, "-o", fn_o])
    compile_s = time.perf_counter() - t0
    cc([CC, *CFLAGS, h_c, fn_o, *extra_c, "-o", exe, "-lm"])
    r = subprocess.run([exe], capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise RuntimeError(f"harness failed: {r.stdout}{r.stderr}")
    qdd, ns = [], None
    for line in r.stdout.splitlines():
        w = line.split()
        if w[0] == "qdd":
            qdd.append(float(w[2]))
        elif w[0] == "ns_per_call":
            ns = float(w[1])
    return {"compile_s": compile_s, "ns_per_call": ns, "qdd": qdd}


def test_state(nq):
    """The generic state every harness evaluates (documented in bench/README.md)."""
    q0 = [0.5 * math.sin(k + 1) for k in range(nq)]
    u0 = [0.3 * math.cos(k + 1) for k in range(nq)]
    return q0, u0


def fmt(v, digits=3):
    """Human-readable number: 3 significant digits, or the string as it is."""
    if v is None or v == "":
        return "-"
    if isinstance(v, str):
        return v
    if isinstance(v, int):
        return str(v)
    if v == 0:
        return "0"
    return f"{v:.{digits}g}" if abs(v) < 10 ** digits else f"{v:.0f}"


# --------------------------------------------------------------------------------------------
# The n-link pendulum
# --------------------------------------------------------------------------------------------

def nlink_system(model, n):
    """Build the n-link pendulum with SymPy.

    Returns (q_dyn, u_dyn, particles, loads, frame, params) with params the list of parameter
    symbols in C order [m1..mn, l1..ln, g]. Kane uses `loads` for gravity; Lagrange uses the
    particles' potential energies, which this sets too (same gravity, either way).
    """
    nq = n if model == "planar" else 2 * n
    q = me.dynamicsymbols(f"q1:{nq + 1}")
    u = me.dynamicsymbols(f"u1:{nq + 1}")
    m = sp.symbols(f"m1:{n + 1}", positive=True)
    l = sp.symbols(f"l1:{n + 1}", positive=True)
    g = sp.Symbol("g", positive=True)

    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    up = N.y if model == "planar" else N.z
    prev_frame, prev_pt = N, O
    particles, loads = [], []
    for i in range(n):
        if model == "planar":
            # relative angle about the common z axis; rod along -A_i.y
            A = prev_frame.orientnew(f"A{i + 1}", "Axis", [q[i], prev_frame.z])
            rod = -l[i] * A.y
        else:
            # two-axis joint: local x of the previous link, then the new local y; rod along -B_i.z
            A = prev_frame.orientnew(f"A{i + 1}", "Axis", [q[2 * i], prev_frame.x])
            A = A.orientnew(f"B{i + 1}", "Axis", [q[2 * i + 1], A.y])
            rod = -l[i] * A.z
        P = prev_pt.locatenew(f"P{i + 1}", rod)
        P.v2pt_theory(prev_pt, N, A)
        pa = me.Particle(f"pa{i + 1}", P, m[i])
        pa.potential_energy = m[i] * g * P.pos_from(O).dot(up)
        particles.append(pa)
        loads.append((P, -m[i] * g * up))
        prev_frame, prev_pt = A, P
    return q, u, particles, loads, N, list(m) + list(l) + [g]


def derive(model, n, method):
    """Equations of motion in mass-matrix form. Returns (M, f, q_dyn, u_dyn or None, params)."""
    q, u, particles, loads, N, params = nlink_system(model, n)
    if method == "kane":
        kd = [qi.diff(me.dynamicsymbols._t) - ui for qi, ui in zip(q, u)]
        km = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
        km.kanes_equations(particles, loads)
        return km.mass_matrix, km.forcing, q, u, params
    lm = me.LagrangesMethod(me.Lagrangian(N, *particles), q, frame=N)
    lm.form_lagranges_equations()
    return lm.mass_matrix, lm.forcing, q, None, params


def default_params(n):
    """All masses 1, lengths 1, g = 9.81, in the C order of nlink_system()."""
    return [1.0] * n + [1.0] * n + [9.81]


def jacobians(res, stem, n, model, method, Mp, fp, q_sym, u_sym, params, timeout, emit_dir):
    """The --jacobian columns jac_f_s, jac_s, all_cse_c_s, all_ops of one case (into res).

    eomgen's jac_x needs G = d(f - M a)/dx at x = [q; u] (its udot rows are M^-1 G at the solved
    a), its jac_u B = d f/d inputs; this derives both, then one joint cse and C of M, f, G, B.
    """
    x_sym = q_sym + u_sym
    a_sym = plain_symbols("a", len(q_sym))
    inputs = []            # the n-link pendulum has no inputs, in eomgen's model as here
    try:
        with time_limit(timeout):
            t0 = time.perf_counter()
            Jf = fp.jacobian(x_sym)
            res["jac_f_s"] = time.perf_counter() - t0
            G = Jf - (Mp * sp.Matrix(a_sym)).jacobian(x_sym)
            B = fp.jacobian(inputs) if inputs else sp.zeros(len(q_sym), 0)
            res["jac_s"] = time.perf_counter() - t0
    except Timeout:
        res.setdefault("jac_f_s", f">{timeout:g}")
        res["jac_s"] = f">{timeout:g}"
        return
    try:
        with time_limit(timeout):
            t0 = time.perf_counter()
            src, ops = cse_and_c(
                stem + "_all", [("M", list(Mp)), ("f", list(fp)), ("G", list(G)), ("B", list(B))],
                [("q", q_sym), ("u", u_sym), ("a", a_sym), ("in", inputs), ("p", params)],
                f"{n}-link {model} pendulum, SymPy {method}: M, f of M*qdd = f, G = d(f - M a)/d[q; u] "
                f"(row-major {len(q_sym)}x{len(x_sym)}), B = d f/d inputs (no inputs: empty)")
            res["all_cse_c_s"] = time.perf_counter() - t0
            res["all_ops"] = ops
    except Timeout:
        res["all_cse_c_s"] = f">{timeout:g}"
        return
    if emit_dir:
        with open(os.path.join(emit_dir, stem + "_all.c"), "w") as fh:
            fh.write(src)


def worker(model, n, method, timeout, jacobian, emit_dir):
    """Measure one case in this (fresh) process; returns a result dict (see CSV_COLUMNS)."""
    res = {"model": f"nlink_{model}", "n": n, "method": method, "status": "ok"}
    try:
        with time_limit(timeout):
            t0 = time.perf_counter()
            M, f, q_dyn, u_dyn, params = derive(model, n, method)
            res["derive_s"] = time.perf_counter() - t0
    except Timeout:
        res["status"] = "derive_timeout"
        res["load1"] = os.getloadavg()[0]
        return res

    nq = M.shape[0]
    q_sym, u_sym = plain_symbols("q", nq), plain_symbols("u", nq)
    stem = f"nlink_{model}_n{n}_{method}"
    try:
        with time_limit(timeout):
            t0 = time.perf_counter()
            rep = dynamic_to_plain(q_dyn, u_dyn, q_sym, u_sym)
            Mp, fp = M.xreplace(rep), f.xreplace(rep)
            src, ops = cse_and_c(
                stem + "_mf", [("M", list(Mp)), ("f", list(fp))],
                [("q", q_sym), ("u", u_sym), ("in", []), ("p", params)],
                f"{n}-link {model} pendulum, SymPy {method}: M (row-major {nq}x{nq}) and f "
                f"of M*qdd = f; p = [m1..m{n}, l1..l{n}, g]")
            res["cse_c_s"] = time.perf_counter() - t0
            res["ops"] = ops
    except Timeout:
        res["status"] = "cse_timeout"
        return res

    if jacobian:
        jacobians(res, stem, n, model, method, Mp, fp, q_sym, u_sym, params, timeout, emit_dir)

    workdir = emit_dir or tempfile.mkdtemp(prefix="sympy_nlink_")
    try:
        q0, u0 = test_state(nq)
        h = harness_c(stem + "_mf", nq, q0, u0, [], default_params(n))
        res.update(compile_and_time(workdir, stem, src, h, timeout=max(600, timeout)))
    except (RuntimeError, subprocess.TimeoutExpired) as e:
        res["status"] = "c_error"
        res["error"] = str(e)[-500:]
    finally:
        if not emit_dir:
            shutil.rmtree(workdir, ignore_errors=True)
    res["load1"] = os.getloadavg()[0]
    return res


# --------------------------------------------------------------------------------------------
# Driver
# --------------------------------------------------------------------------------------------

def human_row(r):
    cells = [r["model"], str(r["n"]), r["method"]]
    for k in ("derive_s", "cse_c_s", "ops", "ns_per_call", "jac_f_s", "jac_s", "all_cse_c_s",
              "all_ops", "compile_s"):
        cells.append(fmt(r.get(k)))
    cells.append(fmt(r.get("load1"), 2))
    cells.append(r.get("status", ""))
    return cells


HUMAN_HEAD = ["model", "n", "method", "derive s", "cse+C s", "ops", "ns/call", "jac f s",
              "jac s", "all cse+C s", "all ops", "gcc s", "load", "status"]


def print_table(rows, out=sys.stdout):
    cells = [HUMAN_HEAD] + [human_row(r) for r in rows]
    widths = [max(len(c[i]) for c in cells) for i in range(len(HUMAN_HEAD))]
    for k, c in enumerate(cells):
        out.write("  ".join(x.rjust(w) if i not in (0, 2, len(HUMAN_HEAD) - 1) else x.ljust(w)
                            for i, (x, w) in enumerate(zip(c, widths))).rstrip() + "\n")
        if k == 0:
            out.write("  ".join("-" * w for w in widths) + "\n")


def write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            out = {}
            for k in CSV_COLUMNS:
                v = r.get(k, "")
                out[k] = f"{v:.6g}" if isinstance(v, float) else v
            w.writerow(out)


def compare_methods(rows):
    """Kane and Lagrange must give the same accelerations; return warning lines if not."""
    warn = []
    by = {}
    for r in rows:
        if r.get("qdd"):
            by.setdefault((r["model"], r["n"]), {})[r["method"]] = r["qdd"]
    for (model, n), d in sorted(by.items()):
        if len(d) == 2:
            a, b = d["kane"], d["lagrange"]
            err = max(abs(x - y) / max(1.0, abs(x)) for x, y in zip(a, b))
            if err > 1e-8:
                warn.append(f"WARNING {model} n={n}: Kane and Lagrange accelerations differ "
                            f"by {err:.3g}")
    return warn


def run_case(cmd, model, n, method, timeout):
    """One case in a fresh interpreter (SymPy's cache starts empty); its result row."""
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=4 * timeout + 900)
        line = [x for x in r.stdout.splitlines() if x.startswith("RESULT ")]
        if line:
            return json.loads(line[-1][7:])
        return {"model": f"nlink_{model}", "n": n, "method": method,
                "status": "error", "error": r.stderr[-500:]}
    except subprocess.TimeoutExpired:
        return {"model": f"nlink_{model}", "n": n, "method": method, "status": "killed"}


def gen_seconds(res):
    """What the generation-time comparison uses: derivation plus cse and C printing."""
    return float(res.get("derive_s") or 0.0) + float(res.get("cse_c_s") or 0.0)


def main(argv=None):
    ap = argparse.ArgumentParser(
        description="SymPy physics.mechanics n-link pendulum benchmark (peer of eomgen).")
    ap.add_argument("--n", default="1,2,3,4,5,6,8,10", help="comma-separated link counts")
    ap.add_argument("--method", choices=["kane", "lagrange", "both"], default="both")
    ap.add_argument("--model", choices=["planar", "3d", "both"], default="both")
    ap.add_argument("--timeout", type=float, default=600.0,
                    help="seconds per derivation (also per cse+C and per Jacobian); once a "
                         "derivation exceeds it, larger n of that model/method are not run")
    ap.add_argument("--jacobian", action="store_true",
                    help="also time the Jacobians eomgen's jac_x and jac_u need (G = d(f - M a)"
                         "/d[q; u], d f/d inputs) and one joint cse + C of M, f and them")
    ap.add_argument("--csv", metavar="FILE", help="write the machine-readable table here")
    ap.add_argument("--emit-dir", metavar="DIR", help="keep the emitted C and harnesses here")
    ap.add_argument("--repeat", type=int, default=1, metavar="K",
                    help="run each case up to K times (fresh processes) and keep the run with the "
                         "least derive + cse/C time; only cases whose first run took under "
                         "--repeat-max-s are repeated")
    ap.add_argument("--repeat-max-s", type=float, default=5.0, metavar="S")
    ap.add_argument("--worker", nargs=3, metavar=("MODEL", "N", "METHOD"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat takes a whole number >= 1")

    if args.emit_dir:
        os.makedirs(args.emit_dir, exist_ok=True)
        args.emit_dir = os.path.abspath(args.emit_dir)

    if args.worker:
        model, n, method = args.worker
        res = worker(model, int(n), method, args.timeout, args.jacobian, args.emit_dir)
        print("RESULT " + json.dumps(res))
        return 0

    ns = sorted({int(x) for x in args.n.split(",") if x.strip()})
    models = ["planar", "3d"] if args.model == "both" else [args.model]
    methods = ["kane", "lagrange"] if args.method == "both" else [args.method]
    print(f"# SymPy {sp.__version__}, Python {sys.version.split()[0]}, {CC} {' '.join(CFLAGS)}; "
          f"timeout {args.timeout:g} s; load average {os.getloadavg()[0]:.2f} "
          f"on {os.cpu_count()} cores", flush=True)

    rows = []
    for model in models:
        for method in methods:
            skip = False
            for n in ns:
                if skip:
                    rows.append({"model": f"nlink_{model}", "n": n, "method": method,
                                 "status": "not run"})
                    print("  " + " ".join(human_row(rows[-1])), flush=True)
                    continue
                cmd = [sys.executable, os.path.abspath(__file__), "--worker", model, str(n),
                       method, "--timeout", str(args.timeout)]
                if args.jacobian:
                    cmd.append("--jacobian")
                if args.emit_dir:
                    cmd += ["--emit-dir", args.emit_dir]
                res = run_case(cmd, model, n, method, args.timeout)
                runs = 1
                while (runs < args.repeat and res["status"] == "ok"
                       and gen_seconds(res) < args.repeat_max_s):
                    again = run_case(cmd, model, n, method, args.timeout)
                    runs += 1
                    if again["status"] == "ok" and gen_seconds(again) < gen_seconds(res):
                        res = again
                res["runs"] = runs
                if res["status"] == "derive_timeout":
                    res["derive_s"] = f">{args.timeout:g}"
                    skip = True
                rows.append(res)
                print("  " + " ".join(human_row(res)), flush=True)
                if res.get("error"):
                    print("    " + res["error"].replace("\n", "\n    "), flush=True)
            if args.csv:       # keep a partial table on disk as the run goes on
                write_csv(args.csv, rows)

    print()
    print_table(rows)
    for w in compare_methods(rows):
        print(w)
    if args.csv:
        write_csv(args.csv, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
