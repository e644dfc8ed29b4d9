// A symbolic scalar expression graph with hash-consing.
//
// Every node is created through Graph, which folds constants, applies a few
// algebraic identities and returns the existing node for an expression it has
// already seen, so common subexpressions are shared by construction (the way
// CasADi's SX graph is). Node ids grow in creation order and operands are always
// created first, so ids are a topological order.
//
// Beside the scalar operations there is one structured node, HoldSum: the sum,
// over a hold array known only at run time, of a small per-hold kernel. It is
// what keeps the potential field a loop in the generated C instead of an
// unrolled sum, and it is differentiable: the derivative of a HoldSum output is
// another output of the same sum (the kernel's derivative), so the emitter can
// compute value, gradient and Hessian of a well in one pass over the holds.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace climb::codegen {

enum class Op : std::uint8_t {
    Const,    // value
    Input,    // a named symbol; its name is the C expression that reads it
    Add, Sub, Mul, Div,
    Neg, Sin, Cos, Sqrt,
    Max,      // fmax(a, b); not differentiable (used only in PSD projections)
    HoldSum,  // output `index` of reduction instance `a` (see HoldReduction)
};

struct Node {
    Op op;
    int a = -1;        // first operand (HoldSum: reduction instance)
    int b = -1;        // second operand (HoldSum: derivative multi-index id)
    double value = 0;  // Const
    int name = -1;     // Input: index into Graph::names()
};

// A per-hold kernel: an expression in kernel-local inputs (the outer arguments
// @a0.. and the hold fields @hx, @hy, @hs) summed over the holds a mask admits.
struct HoldKernel {
    std::string name;
    std::vector<int> args;       // kernel-local input nodes standing for the outer arguments
    int hold_x, hold_y, hold_s;  // kernel-local input nodes for the hold fields
    // Named intermediates z_a: kernel-local inputs standing for an expression of
    // the arguments and hold fields (intermediate_def). Derivatives go through
    // them by the chain rule, d/d a_i = (partial d/d a_i) + sum_a (d/d z_a)(d z_a/d a_i),
    // so a kernel that depends on its arguments through a scalar (the squared
    // distance of a radial well) gets its scalar derivative chain once, shared
    // by every gradient and Hessian entry, instead of once per direction.
    std::vector<int> intermediates;
    std::vector<int> intermediate_def;
    // Derivatives of the kernel value by multi-index (sorted argument positions):
    // {} is the value, {0} d/d a0, {0,1} d2/(d a0 d a1), ...; filled lazily.
    std::vector<std::vector<int>> multi_index;
    std::vector<int> expr;
};

// One use of a kernel: outer argument nodes and the mask bit that selects holds.
struct HoldReduction {
    int kernel;
    std::vector<int> args;
    int mask_bit;
};

class Graph {
public:
    Graph();

    int constant(double v);
    int input(const std::string& c_name);
    int add(int a, int b);
    int sub(int a, int b);
    int mul(int a, int b);
    int div(int a, int b);
    int neg(int a);
    int sin(int a);
    int cos(int a);
    int sqrt(int a);
    int max(int a, int b);

    // Kernels and their sums over the hold array.
    int make_kernel(const std::string& name, int n_args);   // returns kernel id
    HoldKernel& kernel(int id) { return kernels_[id]; }
    const HoldKernel& kernel(int id) const { return kernels_[id]; }
    // A kernel-local input standing for `def` (see HoldKernel::intermediates).
    int add_kernel_intermediate(int kernel_id, int def);
    void set_kernel_value(int kernel_id, int expr);
    // Sum over holds (with mask bit `mask_bit`) of the kernel's derivative
    // `multi_index` (sorted argument positions; {} = the value) at `args`.
    int hold_sum(int kernel_id, const std::vector<int>& args, int mask_bit,
                 std::vector<int> multi_index = {});
    const HoldReduction& reduction(int id) const { return reductions_[id]; }
    // Kernel expression for derivative multi-index id `mi` of kernel `k`.
    int kernel_expr(int k, int mi) const { return kernels_[k].expr[mi]; }

    const Node& node(int id) const { return nodes_[id]; }
    int size() const { return static_cast<int>(nodes_.size()); }
    const std::string& name(int id) const { return names_[nodes_[id].name]; }
    bool is_const(int id, double v) const {
        return nodes_[id].op == Op::Const && nodes_[id].value == v;
    }
    bool is_const(int id) const { return nodes_[id].op == Op::Const; }

    // Operands a node depends on (for HoldSum: the reduction's outer arguments).
    std::vector<int> deps(int id) const;
    // Every node the roots depend on, roots included, in increasing id (= topological) order.
    std::vector<int> reachable(const std::vector<int>& roots) const;

    int zero() const { return zero_; }
    int one() const { return one_; }

private:
    struct Key {
        Op op; int a, b, name; double value;
        bool operator==(const Key& o) const {
            return op == o.op && a == o.a && b == o.b && name == o.name &&
                   (op != Op::Const || value == o.value);
        }
    };
    struct KeyHash { std::size_t operator()(const Key& k) const; };

    int intern(Node n);
    int multi_index_id(int kernel_id, const std::vector<int>& mi);
    int total_derivative(const HoldKernel& k, int expr, int wrt);

    std::vector<Node> nodes_;
    std::unordered_map<Key, int, KeyHash> table_;
    std::vector<std::string> names_;
    std::unordered_map<std::string, int> name_ids_;
    std::vector<HoldKernel> kernels_;
    std::vector<HoldReduction> reductions_;
    std::map<std::pair<int, std::vector<int>>, int> reduction_ids_;  // (kernel, args + mask bit)
    int zero_, one_;
};

}  // namespace climb::codegen
