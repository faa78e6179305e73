#include "ir/dag_jacobians.h"

namespace eomgen {

std::vector<Assignment> dag_jacobian(Dag &dag, const std::vector<Scaled> &exprs, const std::vector<int> &vars,
                                     const std::string &array)
{
    std::vector<Assignment> out;
    for (size_t i = 0; i < exprs.size(); ++i)
        for (size_t j = 0; j < vars.size(); ++j)
            out.push_back({array + "[" + std::to_string(i * vars.size() + j) + "]", dag.derivative(exprs[i], vars[j])});
    return out;
}

std::vector<Scaled> residual_of(Dag &dag, const std::vector<Scaled> &M, const std::vector<Scaled> &f, const std::vector<int> &a)
{
    const size_t n = a.size();
    std::vector<Scaled> out;
    for (size_t i = 0; i < n; ++i) {
        std::vector<Scaled> terms{f[i]};
        for (size_t k = 0; k < n; ++k) terms.push_back(dag.product({-1, a[k]}, M[i * n + k]));
        out.push_back(dag.sum(terms));
    }
    return out;
}

std::vector<Assignment> state_bracket(Dag &dag, const std::vector<Scaled> &residual, const std::vector<int> &q,
                                      const std::vector<int> &speeds, const std::string &array, int column)
{
    const size_t nq = q.size(), nx = nq + speeds.size();
    std::vector<Assignment> out;
    for (size_t i = 0; i < residual.size(); ++i)
        for (size_t j = 0; j < nx; ++j) {
            if (column >= 0 && j != static_cast<size_t>(column)) continue;
            Scaled d = dag.derivative(residual[i], j < nq ? q[j] : speeds[j - nq]);
            out.push_back({array + "[" + std::to_string(i * nx + j) + "]", d});
        }
    return out;
}

}  // namespace eomgen
