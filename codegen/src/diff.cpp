#include "diff.h"

#include <algorithm>
#include <stdexcept>

namespace climb::codegen {

namespace {

// d(kernel sum)/d(arg i): the same sum with i appended to its multi-index.
int hold_sum_partial(Graph& g, int id, int i) {
    const Node n = g.node(id);
    const HoldReduction red = g.reduction(n.a);
    std::vector<int> mi = g.kernel(red.kernel).multi_index[n.b];
    mi.push_back(i);
    return g.hold_sum(red.kernel, red.args, red.mask_bit, mi);
}

[[noreturn]] void not_differentiable() {
    throw std::invalid_argument("expression graph: fmax is not differentiable");
}

}  // namespace

std::vector<int> forward(Graph& g, const std::vector<int>& outputs,
                         const std::vector<int>& inputs, const std::vector<int>& seeds) {
    if (inputs.size() != seeds.size()) throw std::invalid_argument("forward: one seed per input");
    const std::vector<int> order = g.reachable(outputs);
    std::vector<int> tangent(g.size(), -1);  // indexed by node id of the original graph
    const int zero = g.zero();
    for (std::size_t i = 0; i < inputs.size(); ++i)
        if (inputs[i] < static_cast<int>(tangent.size())) tangent[inputs[i]] = seeds[i];

    for (int id : order) {
        if (tangent[id] >= 0) continue;  // a seeded input
        const Node n = g.node(id);
        int t = zero;
        switch (n.op) {
            case Op::Const:
            case Op::Input: break;
            case Op::Add: t = g.add(tangent[n.a], tangent[n.b]); break;
            case Op::Sub: t = g.sub(tangent[n.a], tangent[n.b]); break;
            case Op::Mul:
                t = g.add(g.mul(tangent[n.a], n.b), g.mul(n.a, tangent[n.b]));
                break;
            case Op::Div:  // d(a/b) = (da - (a/b) db) / b
                t = g.div(g.sub(tangent[n.a], g.mul(id, tangent[n.b])), n.b);
                break;
            case Op::Neg: t = g.neg(tangent[n.a]); break;
            case Op::Sin: t = g.mul(g.cos(n.a), tangent[n.a]); break;
            case Op::Cos: t = g.neg(g.mul(g.sin(n.a), tangent[n.a])); break;
            case Op::Sqrt: t = g.div(tangent[n.a], g.mul(g.constant(2.0), id)); break;
            case Op::Max:
                if (tangent[n.a] != zero || tangent[n.b] != zero) not_differentiable();
                break;
            case Op::HoldSum: {
                const std::vector<int> args = g.reduction(n.a).args;
                for (std::size_t i = 0; i < args.size(); ++i) {
                    if (tangent[args[i]] == zero) continue;
                    t = g.add(t, g.mul(tangent[args[i]], hold_sum_partial(g, id, static_cast<int>(i))));
                }
                break;
            }
        }
        tangent[id] = t;
    }
    std::vector<int> result;
    result.reserve(outputs.size());
    for (int o : outputs) result.push_back(tangent[o]);
    return result;
}

std::vector<int> reverse(Graph& g, const std::vector<int>& outputs,
                         const std::vector<int>& adjoint_seeds, const std::vector<int>& inputs) {
    if (outputs.size() != adjoint_seeds.size()) throw std::invalid_argument("reverse: one seed per output");
    const std::vector<int> order = g.reachable(outputs);
    const int zero = g.zero();
    std::vector<int> adj(g.size(), zero);
    for (std::size_t i = 0; i < outputs.size(); ++i) adj[outputs[i]] = g.add(adj[outputs[i]], adjoint_seeds[i]);
    auto acc = [&](int node, int contribution) { adj[node] = g.add(adj[node], contribution); };

    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const int id = *it;
        const int a = adj[id];
        if (a == zero) continue;
        const Node n = g.node(id);
        switch (n.op) {
            case Op::Const:
            case Op::Input: break;
            case Op::Add: acc(n.a, a); acc(n.b, a); break;
            case Op::Sub: acc(n.a, a); acc(n.b, g.neg(a)); break;
            case Op::Mul: acc(n.a, g.mul(a, n.b)); acc(n.b, g.mul(a, n.a)); break;
            case Op::Div: {
                const int a_over_b = g.div(a, n.b);
                acc(n.a, a_over_b);
                acc(n.b, g.neg(g.mul(a_over_b, id)));
                break;
            }
            case Op::Neg: acc(n.a, g.neg(a)); break;
            case Op::Sin: acc(n.a, g.mul(a, g.cos(n.a))); break;
            case Op::Cos: acc(n.a, g.neg(g.mul(a, g.sin(n.a)))); break;
            case Op::Sqrt: acc(n.a, g.div(a, g.mul(g.constant(2.0), id))); break;
            case Op::Max: not_differentiable();
            case Op::HoldSum: {
                const std::vector<int> args = g.reduction(n.a).args;
                for (std::size_t i = 0; i < args.size(); ++i)
                    acc(args[i], g.mul(a, hold_sum_partial(g, id, static_cast<int>(i))));
                break;
            }
        }
    }
    std::vector<int> result;
    result.reserve(inputs.size());
    for (int in : inputs) result.push_back(in < static_cast<int>(adj.size()) ? adj[in] : zero);
    return result;
}

std::vector<int> gradient(Graph& g, int out, const std::vector<int>& inputs) {
    return reverse(g, {out}, {g.one()}, inputs);
}

std::vector<int> jacobian(Graph& g, const std::vector<int>& outputs, const std::vector<int>& inputs) {
    const std::size_t m = outputs.size(), n = inputs.size();
    std::vector<int> J(m * n, g.zero());
    std::vector<int> seeds(n, g.zero());
    for (std::size_t c = 0; c < n; ++c) {
        seeds[c] = g.one();
        const std::vector<int> col = forward(g, outputs, inputs, seeds);
        seeds[c] = g.zero();
        for (std::size_t r = 0; r < m; ++r) J[r * n + c] = col[r];
    }
    return J;
}

std::vector<int> hessian_of_gradient(Graph& g, const std::vector<int>& grad,
                                     const std::vector<int>& inputs) {
    const std::size_t n = inputs.size();
    std::vector<int> H(n * n, g.zero());
    std::vector<int> seeds(n, g.zero());
    for (std::size_t c = 0; c < n; ++c) {
        // Column c, rows c..n-1 only: the rest is the mirror image.
        const std::vector<int> rows(grad.begin() + static_cast<long>(c), grad.end());
        seeds[c] = g.one();
        const std::vector<int> col = forward(g, rows, inputs, seeds);
        seeds[c] = g.zero();
        for (std::size_t r = c; r < n; ++r) H[r * n + c] = H[c * n + r] = col[r - c];
    }
    return H;
}

std::vector<int> hessian(Graph& g, int out, const std::vector<int>& inputs) {
    return hessian_of_gradient(g, gradient(g, out, inputs), inputs);
}

}  // namespace climb::codegen
