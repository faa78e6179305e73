#include "emit/function_splitter.h"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "emit/c_printer.h"

namespace eomgen {

SplitFunction split_function(Dag &dag, const std::vector<Assignment> &outputs, const PrintContext &ctx, long max_operations,
                             const std::string &workspace)
{
    return split_function(dag, std::vector<std::vector<Assignment>>{outputs}, ctx, max_operations, workspace);
}

SplitFunction split_function(Dag &dag, const std::vector<std::vector<Assignment>> &sections, const PrintContext &ctx,
                             long max_operations, const std::string &workspace)
{
    SectionedBody whole = print_function_sections(dag, sections, ctx);
    SplitFunction out;
    out.helpers = whole.helpers;
    if (whole.operations <= max_operations) {
        for (size_t k = 0; k < sections.size(); ++k) {
            out.pieces.push_back({whole.code[k], k == 0 ? whole.operations : 0, k == 0 ? whole.temporaries : 0});
            out.section.push_back(k);
        }
        out.operations = whole.operations;
        return out;
    }
    out.cut = true;
    std::vector<Assignment> outputs;
    for (const auto &sec : sections) outputs.insert(outputs.end(), sec.begin(), sec.end());
    // the run of every statement, in the printed order
    const std::vector<PrintedStatement> &st = whole.statements;
    std::vector<size_t> run_of(st.size());
    size_t runs = 1;
    long in_run = 0;
    std::vector<size_t> section_of_run{st.empty() ? 0 : st[0].section};
    for (size_t i = 0; i < st.size(); ++i) {
        if ((in_run > 0 && in_run + st[i].operations > max_operations) || st[i].section != section_of_run.back()) {
            ++runs, in_run = 0;
            section_of_run.push_back(st[i].section);
        }
        in_run += st[i].operations;
        run_of[i] = runs - 1;
    }
    std::unordered_map<int, size_t> run_of_node;
    for (size_t i = 0; i < st.size(); ++i)
        if (st[i].node >= 0) run_of_node[st[i].node] = run_of[i];
    auto temporary = [&](int id) { return static_cast<size_t>(id) < whole.temporary.size() && whole.temporary[static_cast<size_t>(id)]; };
    // the temporaries each statement's text reads: below its node, down to the next temporaries
    std::unordered_map<int, std::string> stored;  // node -> its workspace element
    std::unordered_map<int, size_t> last_use;     // node -> the last run that reads it
    std::vector<std::vector<int>> stores(runs);   // per run, the nodes it stores, in printed order
    for (size_t i = 0; i < st.size(); ++i) {
        const int root = st[i].node >= 0 ? st[i].node : dag.node_of(outputs[static_cast<size_t>(st[i].output)].value);
        std::vector<int> stack;
        if (st[i].node >= 0)
            stack = dag.at(root).kids;
        else
            stack.push_back(root);
        while (!stack.empty()) {
            const int id = stack.back();
            stack.pop_back();
            if (!temporary(id)) {
                if (dag.at(id).op != NodeOp::Num && dag.at(id).op != NodeOp::Var)
                    stack.insert(stack.end(), dag.at(id).kids.begin(), dag.at(id).kids.end());
                continue;
            }
            const size_t r = run_of_node.at(id);
            if (r == run_of[i]) continue;
            last_use[id] = std::max(last_use[id], run_of[i]);
            if (stored.count(id)) continue;
            stored[id] = "";
            stores[r].push_back(id);
        }
    }
    std::unordered_map<int, size_t> order;
    for (size_t i = 0; i < st.size(); ++i)
        if (st[i].node >= 0) order[st[i].node] = i;
    for (std::vector<int> &r : stores) std::sort(r.begin(), r.end(), [&](int a, int b) { return order.at(a) < order.at(b); });
    // workspace elements: a run's stores take the lowest elements whose values no run from this
    // one on reads (a run reads all it reads before its stores, which come last in its code)
    std::vector<std::vector<long>> freed(runs + 1);  // per run, the elements free from its start on
    std::set<long> free;
    for (size_t r = 0; r < runs; ++r) {
        free.insert(freed[r].begin(), freed[r].end());
        for (int id : stores[r]) {
            long k = out.workspace;
            if (!free.empty()) k = *free.begin(), free.erase(free.begin());
            else ++out.workspace;
            stored[id] = PrintContext::element(workspace, static_cast<size_t>(k));
            freed[last_use.at(id) + 1].push_back(k);
        }
    }
    std::unordered_map<int, std::string> known;
    size_t next = 0;
    for (size_t r = 0; r < runs; ++r) {
        std::vector<Assignment> section;
        for (; next < st.size() && run_of[next] == r; ++next)
            if (st[next].output >= 0) section.push_back(outputs[static_cast<size_t>(st[next].output)]);
        for (int id : stores[r]) section.push_back({stored.at(id), {1, id}});
        SectionedBody b = print_function_sections(dag, {section}, ctx, "t", &known);
        out.pieces.push_back({b.code[0], b.operations, b.temporaries});
        out.section.push_back(section_of_run[r]);
        out.operations += b.operations;
        out.helpers.insert(b.helpers.begin(), b.helpers.end());
        for (int id : stores[r]) known[id] = stored.at(id);
    }
    return out;
}

}  // namespace eomgen
