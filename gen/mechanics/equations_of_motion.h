// equations_of_motion.h - the derivation-neutral result of a mechanical model: what Lagrange's and
// Kane's methods produce and what the expect checks, the Jacobians and the emission consume.
//
// States are x = [q; u]: the model's coordinates q (MechModel::coords), then its independent
// generalized speeds u (MechModel::speeds, the first n states after q). The kinematic differential
// equations give qdot(q, u, t); the dynamics are M(q, t) udot = f(q, u, t, inputs). Lagrange's
// equations are the case u = qdot. Nothing downstream of this header assumes u = qdot or
// nx = 2 nq: a consumer reads `kinematic` for the rows of qdot and `n` for the size of M.
#ifndef EOMGEN_EQUATIONS_OF_MOTION_H
#define EOMGEN_EQUATIONS_OF_MOTION_H

#include <ginac/ginac.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/mech_model.h"

namespace eomgen {

// A speed eliminated by a motion constraint: u_dep = value(q, u_ind, t).
struct DependentSpeed {
    std::string name;
    GiNaC::ex value;
};

// M or f of EquationsOfMotion: a vector of expressions, either given or computed on the first
// read of M or f (one computation gives both; copies share it). It reads as a const
// std::vector<GiNaC::ex>; writing to it computes it first.
class DeferredExprs {
public:
    // M and f, computed together once; they may refer to nothing but the model (*model)
    using Compute = std::function<std::array<std::vector<GiNaC::ex>, 2>()>;

    DeferredExprs() = default;
    DeferredExprs(std::vector<GiNaC::ex> v) : values_(std::move(v)) {}
    DeferredExprs &operator=(std::vector<GiNaC::ex> v)
    {
        values_ = std::move(v);
        source_.reset();
        return *this;
    }
    // M (slot 0) and f (slot 1) of one computation
    static std::array<DeferredExprs, 2> pair(Compute compute)
    {
        auto source = std::make_shared<Source>(Source{std::move(compute), nullptr});
        std::array<DeferredExprs, 2> out;
        for (size_t slot = 0; slot < 2; ++slot) out[slot].source_ = source, out[slot].slot_ = slot;
        return out;
    }

    // not yet computed (nothing has read it)
    bool deferred() const { return source_ != nullptr; }
    const std::vector<GiNaC::ex> &values() const
    {
        if (source_) {
            if (!source_->result) source_->result = std::make_unique<std::array<std::vector<GiNaC::ex>, 2>>(source_->compute());
            values_ = (*source_->result)[slot_];
            source_.reset();
        }
        return values_;
    }
    std::vector<GiNaC::ex> &values()
    {
        static_cast<const DeferredExprs &>(*this).values();
        return values_;
    }
    operator const std::vector<GiNaC::ex> &() const { return values(); }
    const GiNaC::ex &operator[](size_t i) const { return values()[i]; }
    GiNaC::ex &operator[](size_t i) { return values()[i]; }
    size_t size() const { return values().size(); }
    bool empty() const { return values().empty(); }
    std::vector<GiNaC::ex>::const_iterator begin() const { return values().begin(); }
    std::vector<GiNaC::ex>::const_iterator end() const { return values().end(); }
    void assign(size_t n, const GiNaC::ex &e) { *this = std::vector<GiNaC::ex>(n, e); }
    void push_back(const GiNaC::ex &e) { values().push_back(e); }

private:
    struct Source {
        Compute compute;
        std::unique_ptr<std::array<std::vector<GiNaC::ex>, 2>> result;
    };
    mutable std::vector<GiNaC::ex> values_;
    mutable std::shared_ptr<Source> source_;
    size_t slot_ = 0;
};

struct EquationsOfMotion {
    const MechModel *model;
    size_t n;                        // independent speeds: M is n x n (Lagrange: n = coordinates)
    // Deferred (DeferredExprs) where the derivation was asked to (derive_lagrange, derive_kane):
    // the emission of a model above kNestedMaxCoordinates (emit/spelling.h) spells M and f from
    // the Newton-Euler residual, and only the expect lines, Routh's reduction, the linearization
    // and LaTeX read these. The nested M of an n-link chain is O(n^3) nodes.
    DeferredExprs M;                 // n*n row-major, symmetric
    DeferredExprs f;                 // n
    GiNaC::ex kinetic, potential;    // T and U (U includes gravity)
    // Generalized active force per speed of the applied forces, torques and genforces (not gravity,
    // potentials or dissipation).
    std::vector<GiNaC::ex> applied;
    // f - M a with a = the model's acceleration symbols (MechModel::accelerations, one per speed),
    // for jac_x. Lagrange: by the recursive Newton-Euler method (newton_euler.h, a stage of its
    // own after the derivation). Empty: the consumer forms it from M and f.
    std::vector<GiNaC::ex> residual;
    // The kinematic differential equations qdot_i(q, u, t), one per coordinate. When
    // speeds_are_rates, kinematic[i] is the symbol of speed i itself (x = [q; qdot]).
    std::vector<GiNaC::ex> kinematic;
    bool speeds_are_rates = true;
    // Each orientation's relative angular velocity w (MechModel::orientations, three entries each)
    // in the independent speeds; the orientation states' rows of `kinematic` are formed from it.
    std::vector<GiNaC::ex> relative;
    std::vector<DependentSpeed> dependent;  // motion constraints solved for the dependent speeds
};

}  // namespace eomgen

#endif
