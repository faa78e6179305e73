#include "symbolic/functions.h"

#include "symbolic/matrix_ops.h"

#include <algorithm>
#include <string_view>

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

const ex &scalar(const std::string &fn, const ex &e)
{
    if (!is_scalar(e)) throw ShapeError(fn + "() takes a scalar, not a " + shape_name(e));
    return e;
}
const matrix &vec3(const std::string &fn, const ex &e)
{
    if (!is_vector3(e)) throw ShapeError(fn + "() takes a 3-vector [x, y, z], not a " + shape_name(e));
    return GiNaC::ex_to<matrix>(e);
}
const matrix &transform(const std::string &fn, const ex &e)
{
    if (!is_transform(e)) throw ShapeError(fn + "() takes a frame (a 4x4 transform), not a " + shape_name(e));
    return GiNaC::ex_to<matrix>(e);
}

matrix homogeneous(const matrix &R, const matrix &r)
{
    matrix T(4, 4);
    for (unsigned i = 0; i < 3; ++i) {
        for (unsigned j = 0; j < 3; ++j) T(i, j) = R(i, j);
        T(i, 3) = r(i, 0);
    }
    T(3, 3) = 1;
    return T;
}

matrix axis_rotation(int axis, const ex &a)
{
    ex c = GiNaC::cos(a), s = GiNaC::sin(a);
    matrix R(3, 3);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    R(static_cast<unsigned>(axis), static_cast<unsigned>(axis)) = 1;
    R(static_cast<unsigned>(i), static_cast<unsigned>(i)) = c;
    R(static_cast<unsigned>(i), static_cast<unsigned>(j)) = -s;
    R(static_cast<unsigned>(j), static_cast<unsigned>(i)) = s;
    R(static_cast<unsigned>(j), static_cast<unsigned>(j)) = c;
    return homogeneous(R, matrix(3, 1));
}

matrix translation(const ex &x, const ex &y, const ex &z)
{
    matrix r(3, 1);
    r(0, 0) = x, r(1, 0) = y, r(2, 0) = z;
    matrix I(3, 3);
    I(0, 0) = I(1, 1) = I(2, 2) = 1;
    return homogeneous(I, r);
}

// Rotation by angle a about the unit vector k (Rodrigues): I + sin(a) K + (1 - cos(a)) K^2.
matrix rodrigues(const matrix &axis, const ex &a)
{
    ex n2 = axis(0, 0) * axis(0, 0) + axis(1, 0) * axis(1, 0) + axis(2, 0) * axis(2, 0);
    if (n2.is_zero()) throw ShapeError("rot(): the axis is the zero vector");
    ex inv = GiNaC::is_a<GiNaC::numeric>(n2) && n2.is_equal(1) ? ex(1) : 1 / GiNaC::sqrt(n2);
    ex k[3] = {axis(0, 0) * inv, axis(1, 0) * inv, axis(2, 0) * inv};
    ex c = GiNaC::cos(a), s = GiNaC::sin(a), v = 1 - c;
    matrix R(3, 3);
    R(0, 0) = c + k[0] * k[0] * v, R(0, 1) = k[0] * k[1] * v - k[2] * s, R(0, 2) = k[0] * k[2] * v + k[1] * s;
    R(1, 0) = k[1] * k[0] * v + k[2] * s, R(1, 1) = c + k[1] * k[1] * v, R(1, 2) = k[1] * k[2] * v - k[0] * s;
    R(2, 0) = k[2] * k[0] * v - k[1] * s, R(2, 1) = k[2] * k[1] * v + k[0] * s, R(2, 2) = c + k[2] * k[2] * v;
    return homogeneous(R, matrix(3, 1));
}

using Args = std::vector<ex>;
using Builder = ex (*)(const Args &);
struct Entry {
    size_t min_arity, max_arity;
    Builder build;
};

struct NamedEntry {
    std::string_view name;  // compared by length first: most identifiers a model declares are no function's
    Entry entry;
};

// The kinematic functions (the scalar ones are builtin_functions.h's). A constant array, not a map
// built on first use: a small model runs this code once, and building 32 map nodes with their
// strings was 6 KB of code and as many allocations.
const NamedEntry kFunctions[] = {
    {"rotx", {1, 1, [](const Args &a) -> ex { return axis_rotation(0, scalar("rotx", a[0])); }}},
    {"roty", {1, 1, [](const Args &a) -> ex { return axis_rotation(1, scalar("roty", a[0])); }}},
    {"rotz", {1, 1, [](const Args &a) -> ex { return axis_rotation(2, scalar("rotz", a[0])); }}},
    {"rot", {2, 2, [](const Args &a) -> ex { return rodrigues(vec3("rot", a[0]), scalar("rot", a[1])); }}},
    {"trans", {1, 3, [](const Args &a) -> ex {
         if (a.size() == 1) {
             const matrix &v = vec3("trans", a[0]);
             return translation(v(0, 0), v(1, 0), v(2, 0));
         }
         if (a.size() != 3) throw ShapeError("trans() takes x, y, z or one 3-vector");
         return translation(scalar("trans", a[0]), scalar("trans", a[1]), scalar("trans", a[2]));
     }}},
    // Denavit-Hartenberg (standard): rotz(theta) * trans(0, 0, d) * trans(a, 0, 0) * rotx(alpha)
    {"dh", {4, 4, [](const Args &a) -> ex {
         matrix T = axis_rotation(2, scalar("dh", a[0]));
         T = product(T, translation(GiNaC::ex(0), GiNaC::ex(0), scalar("dh", a[1])));
         T = product(T, translation(scalar("dh", a[2]), GiNaC::ex(0), GiNaC::ex(0)));
         return product(T, axis_rotation(0, scalar("dh", a[3])));
     }}},
    {"origin", {1, 1, [](const Args &a) -> ex { return origin_of(transform("origin", a[0])); }}},
    {"rotation", {1, 1, [](const Args &a) -> ex { return rotation_of(transform("rotation", a[0])); }}},
    {"dot", {2, 2, [](const Args &a) -> ex { return dot3(vec3("dot", a[0]), vec3("dot", a[1])); }}},
    {"cross", {2, 2, [](const Args &a) -> ex { return cross3(vec3("cross", a[0]), vec3("cross", a[1])); }}},
    {"transpose", {1, 1, [](const Args &a) -> ex {
         if (!is_matrix(a[0])) throw ShapeError("transpose() takes a matrix, not a " + shape_name(a[0]));
         return GiNaC::ex_to<matrix>(a[0]).transpose();
     }}},
    // inertia(Ixx, Iyy, Izz): the principal moments on the diagonal. Six scalars are refused:
    // tools disagree on the order of the off-diagonal entries (SymPy's is xy, yz, zx), and a
    // full tensor is written as a matrix, whose layout says which entry is which.
    {"inertia", {3, 6, [](const Args &a) -> ex {
         if (a.size() != 3)
             throw ShapeError("inertia() takes the 3 principal moments Ixx, Iyy, Izz; write a full tensor as the symmetric "
                              "matrix [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] of its entries (an off-diagonal "
                              "entry is minus the product of inertia, e.g. Ixy = -integral of x*y dm, as in SymPy, "
                              "whose inertia(frame, ixx, iyy, izz, ixy, iyz, izx) takes them in the order xy, yz, zx)");
         matrix I(3, 3);
         I(0, 0) = scalar("inertia", a[0]), I(1, 1) = scalar("inertia", a[1]), I(2, 2) = scalar("inertia", a[2]);
         return I;
     }}},
};

const Entry *find_function(const std::string &name)
{
    const std::string_view wanted(name);
    for (const auto &f : kFunctions)
        if (wanted == f.name) return &f.entry;
    return nullptr;
}

}  // namespace

ex grouped(const ex &e)
{
    if (is_matrix(e)) {
        matrix m = GiNaC::ex_to<matrix>(e);
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) m(i, j) = grouped(m(i, j));
        return m;
    }
    return eom_group(e);
}

namespace {
struct StripGroups : GiNaC::map_function {
    ex operator()(const ex &e) override
    {
        if (GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_serial() == eom_group_SERIAL::serial)
            return (*this)(e.op(0));
        return e.map(*this);
    }
};
}  // namespace

ex without_groups(const ex &e)
{
    StripGroups strip;
    return strip(e);
}

bool is_matrix(const ex &e, unsigned rows, unsigned cols)
{
    if (!GiNaC::is_a<matrix>(e)) return false;
    const matrix &m = GiNaC::ex_to<matrix>(e);
    return (rows == 0 || m.rows() == rows) && (cols == 0 || m.cols() == cols);
}
bool is_scalar(const ex &e) { return !GiNaC::is_a<matrix>(e); }
bool is_transform(const ex &e) { return is_matrix(e, 4, 4); }
bool is_vector3(const ex &e) { return is_matrix(e, 3, 1); }

std::string shape_name(const ex &e)
{
    if (is_scalar(e)) return "scalar";
    if (is_transform(e)) return "frame (4x4 transform)";
    if (is_vector3(e)) return "3-vector";
    const matrix &m = GiNaC::ex_to<matrix>(e);
    return std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + " matrix";
}

matrix rotation_of(const ex &t)
{
    const matrix &T = GiNaC::ex_to<matrix>(t);
    matrix R(3, 3);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) R(i, j) = T(i, j);
    return R;
}

matrix origin_of(const ex &t)
{
    const matrix &T = GiNaC::ex_to<matrix>(t);
    matrix r(3, 1);
    for (unsigned i = 0; i < 3; ++i) r(i, 0) = T(i, 3);
    return r;
}

bool is_language_function(const std::string &name, size_t *min_arity, size_t *max_arity)
{
    if (const BuiltinFunction *b = builtin_named(name)) {
        *min_arity = *max_arity = b->arity;
        return true;
    }
    const Entry *f = find_function(name);
    if (f == nullptr) return false;
    *min_arity = f->min_arity;
    *max_arity = f->max_arity;
    return true;
}

ex apply_language_function(const std::string &name, const std::vector<ex> &args)
{
    if (const BuiltinFunction *b = builtin_named(name)) {
        for (size_t i = args.size(); i-- > 0;) scalar(name, args[i]);  // the last non-scalar is reported
        return b->build(args);
    }
    const Entry *f = find_function(name);
    if (f == nullptr) throw std::out_of_range("no language function " + name);
    return f->build(args);
}

std::string language_function_list()
{
    // alphabetical, whatever the order of the table
    std::vector<std::string> names;
    for (const BuiltinFunction &b : builtin_functions())
        if (!b.name.empty()) names.emplace_back(b.name);
    for (const auto &f : kFunctions) names.emplace_back(f.name);
    std::sort(names.begin(), names.end());
    std::string s;
    for (const auto &n : names) s += (s.empty() ? "" : " ") + n;
    return s;
}

}  // namespace eomgen
