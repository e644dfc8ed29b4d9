#include "expr.h"

#include "diff.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace climb::codegen {

std::size_t Graph::KeyHash::operator()(const Key& k) const {
    std::size_t h = std::hash<int>()(static_cast<int>(k.op));
    auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
    mix(std::hash<int>()(k.a));
    mix(std::hash<int>()(k.b));
    mix(std::hash<int>()(k.name));
    if (k.op == Op::Const) mix(std::hash<double>()(k.value));
    return h;
}

Graph::Graph() {
    zero_ = constant(0.0);
    one_ = constant(1.0);
}

int Graph::intern(Node n) {
    // -0.0 and 0.0 hash differently but compare equal; keep one zero.
    if (n.op == Op::Const && n.value == 0.0) n.value = 0.0;
    Key key{n.op, n.a, n.b, n.name, n.value};
    auto it = table_.find(key);
    if (it != table_.end()) return it->second;
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(n);
    table_.emplace(key, id);
    return id;
}

int Graph::constant(double v) {
    if (!std::isfinite(v)) throw std::invalid_argument("expression graph: non-finite constant");
    Node n{Op::Const};
    n.value = v;
    return intern(n);
}

int Graph::input(const std::string& c_name) {
    auto it = name_ids_.find(c_name);
    int name_id;
    if (it == name_ids_.end()) {
        name_id = static_cast<int>(names_.size());
        names_.push_back(c_name);
        name_ids_.emplace(c_name, name_id);
    } else {
        name_id = it->second;
    }
    Node n{Op::Input};
    n.name = name_id;
    return intern(n);
}

int Graph::add(int a, int b) {
    if (is_const(a) && is_const(b)) return constant(nodes_[a].value + nodes_[b].value);
    if (is_const(a, 0)) return b;
    if (is_const(b, 0)) return a;
    if (nodes_[b].op == Op::Neg) return sub(a, nodes_[b].a);
    if (nodes_[a].op == Op::Neg) return sub(b, nodes_[a].a);
    if (a > b) std::swap(a, b);  // commutative: one canonical order for hash-consing
    Node n{Op::Add, a, b};
    return intern(n);
}

int Graph::sub(int a, int b) {
    if (is_const(a) && is_const(b)) return constant(nodes_[a].value - nodes_[b].value);
    if (is_const(b, 0)) return a;
    if (is_const(a, 0)) return neg(b);
    if (a == b) return zero_;
    if (nodes_[b].op == Op::Neg) return add(a, nodes_[b].a);
    Node n{Op::Sub, a, b};
    return intern(n);
}

int Graph::mul(int a, int b) {
    if (is_const(a) && is_const(b)) return constant(nodes_[a].value * nodes_[b].value);
    if (is_const(a, 0) || is_const(b, 0)) return zero_;
    if (is_const(a, 1)) return b;
    if (is_const(b, 1)) return a;
    if (is_const(a, -1)) return neg(b);
    if (is_const(b, -1)) return neg(a);
    // Pull signs out so that a*(-b) and -(a*b) are one node.
    if (nodes_[a].op == Op::Neg) return neg(mul(nodes_[a].a, b));
    if (nodes_[b].op == Op::Neg) return neg(mul(a, nodes_[b].a));
    if (a > b) std::swap(a, b);
    Node n{Op::Mul, a, b};
    return intern(n);
}

int Graph::div(int a, int b) {
    if (is_const(b, 0)) throw std::invalid_argument("expression graph: division by constant zero");
    if (is_const(a) && is_const(b)) return constant(nodes_[a].value / nodes_[b].value);
    if (is_const(a, 0)) return zero_;
    if (is_const(b, 1)) return a;
    if (is_const(b, -1)) return neg(a);
    if (a == b) return one_;
    if (nodes_[a].op == Op::Neg) return neg(div(nodes_[a].a, b));
    // a / b as a * (1 / b): derivatives divide by the same denominators again
    // and again, and one shared reciprocal turns each further division into a
    // multiplication (the well kernel's Hessian needs one division, not five).
    if (!is_const(a, 1) && !is_const(b)) return mul(a, div(one_, b));
    Node n{Op::Div, a, b};
    return intern(n);
}

int Graph::neg(int a) {
    if (is_const(a)) return constant(-nodes_[a].value);
    if (nodes_[a].op == Op::Neg) return nodes_[a].a;
    if (nodes_[a].op == Op::Sub) {
        // -(x - y) = y - x, one node fewer
        return sub(nodes_[a].b, nodes_[a].a);
    }
    Node n{Op::Neg, a};
    return intern(n);
}

int Graph::sin(int a) {
    if (is_const(a)) return constant(std::sin(nodes_[a].value));
    Node n{Op::Sin, a};
    return intern(n);
}

int Graph::cos(int a) {
    if (is_const(a)) return constant(std::cos(nodes_[a].value));
    Node n{Op::Cos, a};
    return intern(n);
}

int Graph::sqrt(int a) {
    if (is_const(a)) {
        if (nodes_[a].value < 0) throw std::invalid_argument("expression graph: sqrt of negative constant");
        return constant(std::sqrt(nodes_[a].value));
    }
    Node n{Op::Sqrt, a};
    return intern(n);
}

int Graph::max(int a, int b) {
    if (is_const(a) && is_const(b)) return constant(std::fmax(nodes_[a].value, nodes_[b].value));
    if (a == b) return a;
    if (a > b) std::swap(a, b);
    Node n{Op::Max, a, b};
    return intern(n);
}

int Graph::make_kernel(const std::string& name, int n_args) {
    HoldKernel k;
    k.name = name;
    const std::string prefix = "@" + name + ".";
    for (int i = 0; i < n_args; ++i) k.args.push_back(input(prefix + "a" + std::to_string(i)));
    k.hold_x = input(prefix + "hx");
    k.hold_y = input(prefix + "hy");
    k.hold_s = input(prefix + "hs");
    kernels_.push_back(std::move(k));
    return static_cast<int>(kernels_.size()) - 1;
}

int Graph::add_kernel_intermediate(int kernel_id, int def) {
    HoldKernel& k = kernels_.at(kernel_id);
    if (!k.expr.empty()) throw std::logic_error("kernel intermediates come before its value: " + k.name);
    const int z = input("@" + k.name + ".z" + std::to_string(k.intermediates.size()));
    HoldKernel& kk = kernels_[kernel_id];
    kk.intermediates.push_back(z);
    kk.intermediate_def.push_back(def);
    return z;
}

void Graph::set_kernel_value(int kernel_id, int expr) {
    HoldKernel& k = kernels_.at(kernel_id);
    if (!k.expr.empty()) throw std::logic_error("kernel value already set: " + k.name);
    k.multi_index.push_back({});
    k.expr.push_back(expr);
}

int Graph::hold_sum(int kernel_id, const std::vector<int>& args, int mask_bit,
                    std::vector<int> multi_index) {
    const HoldKernel& k = kernels_.at(kernel_id);
    if (args.size() != k.args.size())
        throw std::invalid_argument("hold_sum: kernel " + k.name + " takes " +
                                    std::to_string(k.args.size()) + " arguments");
    if (k.expr.empty()) throw std::logic_error("hold_sum: kernel value not set: " + k.name);
    if (mask_bit < 0 || mask_bit >= 32) throw std::invalid_argument("hold_sum: mask bit out of range");
    std::sort(multi_index.begin(), multi_index.end());

    std::vector<int> key_args = args;
    key_args.push_back(mask_bit);
    auto key = std::make_pair(kernel_id, key_args);
    auto it = reduction_ids_.find(key);
    int red;
    if (it == reduction_ids_.end()) {
        red = static_cast<int>(reductions_.size());
        reductions_.push_back({kernel_id, args, mask_bit});
        reduction_ids_.emplace(key, red);
    } else {
        red = it->second;
    }
    Node n{Op::HoldSum, red, multi_index_id(kernel_id, multi_index)};
    return intern(n);
}

// d expr / d wrt through the kernel's intermediates, each of which may itself be
// defined through earlier ones: the partial with every intermediate held fixed,
// plus (d expr / d z_a) (d z_a / d wrt) for each z_a.
int Graph::total_derivative(const HoldKernel& k, int expr, int wrt) {
    int d = forward(*this, {expr}, {wrt}, {one_})[0];
    for (std::size_t a = 0; a < k.intermediates.size(); ++a) {
        const int partial = forward(*this, {expr}, {k.intermediates[a]}, {one_})[0];
        if (partial == zero_) continue;
        d = add(d, mul(partial, total_derivative(k, k.intermediate_def[a], wrt)));
    }
    return d;
}

int Graph::multi_index_id(int kernel_id, const std::vector<int>& mi) {
    {
        const HoldKernel& k = kernels_[kernel_id];
        for (std::size_t i = 0; i < k.multi_index.size(); ++i)
            if (k.multi_index[i] == mi) return static_cast<int>(i);
        for (int a : mi)
            if (a < 0 || a >= static_cast<int>(k.args.size()))
                throw std::invalid_argument("hold_sum: derivative index out of range");
    }
    // Derivatives of any order, each from the one below it: d^n/(d a_i..d a_j)
    // is d/d a_j of the multi-index without its last entry.
    std::vector<int> lower(mi.begin(), mi.end() - 1);
    const int below = multi_index_id(kernel_id, lower);
    const HoldKernel kc = kernels_[kernel_id];  // a copy: building nodes may grow kernels_' storage
    const int expr = total_derivative(kc, kc.expr[below], kc.args[mi.back()]);
    HoldKernel& k = kernels_[kernel_id];
    k.multi_index.push_back(mi);
    k.expr.push_back(expr);
    return static_cast<int>(k.expr.size()) - 1;
}

std::vector<int> Graph::deps(int id) const {
    const Node& n = nodes_[id];
    switch (n.op) {
        case Op::Const:
        case Op::Input: return {};
        case Op::Neg:
        case Op::Sin:
        case Op::Cos:
        case Op::Sqrt: return {n.a};
        case Op::HoldSum: return reductions_[n.a].args;
        default: return {n.a, n.b};
    }
}

std::vector<int> Graph::reachable(const std::vector<int>& roots) const {
    std::vector<char> seen(nodes_.size(), 0);
    std::vector<int> stack(roots.begin(), roots.end());
    std::vector<int> order;
    while (!stack.empty()) {
        const int id = stack.back();
        stack.pop_back();
        if (seen[id]) continue;
        seen[id] = 1;
        order.push_back(id);
        for (int d : deps(id)) stack.push_back(d);
    }
    std::sort(order.begin(), order.end());
    return order;
}

}  // namespace climb::codegen
