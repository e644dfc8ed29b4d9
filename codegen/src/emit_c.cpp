#include "emit_c.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <queue>
#include <set>
#include <sstream>
#include <stdexcept>

namespace climb::codegen {

std::string c_literal(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return v < 0 ? "(" + s + ")" : s;
}

std::string c_prototype(const CFunction& f) {
    std::string s = "void " + f.name + "(";
    for (std::size_t i = 0; i < f.params.size(); ++i) s += (i ? ", " : "") + f.params[i];
    return s + ")";
}

namespace {

// The identifier a parameter declaration declares ("const double *x" -> "x").
std::string param_name(const std::string& decl) {
    const std::size_t begin = decl.find_last_of(" *");
    return decl.substr(begin == std::string::npos ? 0 : begin + 1);
}

class Writer {
public:
    Writer(const Graph& g, std::ostringstream& out) : g_(g), out_(out) {}

    void function(const CFunction& f) {
        out_ << "/* " << f.doc << " */\n" << c_prototype(f) << " {\n";
        // Not every function reads every argument of the common signature (n_holds
        // in a cost without holds): silence -Wunused-parameter once for all.
        for (const auto& p : f.params) out_ << "    (void)" << param_name(p) << ";\n";

        std::vector<int> roots;
        for (const auto& o : f.outputs) roots.push_back(o.second);
        schedule(roots);
        for (const auto& o : f.outputs) out_ << "    " << o.first << " = " << term(o.second) << ";\n";
        out_ << "}\n\n";
    }

private:
    const Graph& g_;
    std::ostringstream& out_;
    std::map<int, std::string> var_;  // emitted node -> local name

    bool free_node(int id) const {
        const Op op = g_.node(id).op;
        return op == Op::Const || op == Op::Input;
    }

    std::string term(int id) const {
        const Node& n = g_.node(id);
        if (n.op == Op::Const) return c_literal(n.value);
        if (n.op == Op::Input) return g_.name(id);
        return var_.at(id);
    }

    // C text of a scalar node from the texts of its operands.
    std::string expression(const Node& n, const std::string& a, const std::string& b) const {
        switch (n.op) {
            case Op::Add: return a + " + " + b;
            case Op::Sub: return a + " - " + b;
            case Op::Mul: return a + " * " + b;
            case Op::Div: return a + " / " + b;
            case Op::Neg: return "-" + a;
            case Op::Sin: return "sin(" + a + ")";
            case Op::Cos: return "cos(" + a + ")";
            case Op::Sqrt: return "sqrt(" + a + ")";
            case Op::Max: return "fmax(" + a + ", " + b + ")";
            default: throw std::logic_error("emit_c: not a scalar operation");
        }
    }

    void emit_scalar(int id) {
        const Node& n = g_.node(id);
        const std::string name = "t" + std::to_string(id);
        out_ << "    const double " << name << " = "
             << expression(n, term(n.a), n.b >= 0 ? term(n.b) : "") << ";\n";
        var_[id] = name;
    }

    // Kahn's algorithm over the needed nodes: scalars as soon as they are ready,
    // hold sums only when no scalar is ready, all ready sums in one loop.
    void schedule(const std::vector<int>& roots) {
        const std::vector<int> needed = g_.reachable(roots);
        std::map<int, int> waiting;              // node -> deps not yet emitted
        std::map<int, std::vector<int>> users;
        std::priority_queue<int, std::vector<int>, std::greater<int>> ready_scalars;
        std::set<int> ready_sums;
        auto make_ready = [&](int id) {
            if (g_.node(id).op == Op::HoldSum) ready_sums.insert(id);
            else ready_scalars.push(id);
        };
        for (int id : needed) {
            if (free_node(id)) continue;
            std::set<int> pending;
            for (int d : g_.deps(id))
                if (!free_node(d)) pending.insert(d);
            waiting[id] = static_cast<int>(pending.size());
            for (int d : pending) users[d].push_back(id);
            if (pending.empty()) make_ready(id);
        }
        auto done = [&](int id) {
            for (int u : users[id])
                if (--waiting[u] == 0) make_ready(u);
        };
        while (!ready_scalars.empty() || !ready_sums.empty()) {
            if (!ready_scalars.empty()) {
                const int id = ready_scalars.top();
                ready_scalars.pop();
                emit_scalar(id);
                done(id);
                continue;
            }
            const std::vector<int> sums(ready_sums.begin(), ready_sums.end());
            ready_sums.clear();
            emit_hold_loops(sums);
            for (int id : sums) done(id);
        }
        for (const auto& w : waiting)
            if (w.second != 0) throw std::logic_error("emit_c: dependency cycle");
    }

    // One loop over the holds per kernel, computing every requested sum.
    void emit_hold_loops(const std::vector<int>& sums) {
        std::map<int, std::map<int, std::vector<int>>> by_kernel;  // kernel -> reduction -> sums
        for (int id : sums) {
            const int red = g_.node(id).a;
            by_kernel[g_.reduction(red).kernel][red].push_back(id);
        }
        for (const auto& [kernel_id, reductions] : by_kernel) emit_branch_loop(g_.kernel(kernel_id), reductions);
    }

    // Holds in chunks of kChunk; per chunk, each reduction (tip) packs the holds its
    // mask bit admits, computes every term of the packed holds in one branch-free
    // loop the compiler vectorises (no loop-carried dependence: each term lands in
    // its own slot), then adds the terms in hold order. The sums are the scalar
    // loop's bit for bit, whatever the vector width; a tip pays only for the holds
    // its mask admits. (A branch per hold was not vectorised; lanes over the tips,
    // branch-free, paid for every excluded tip and were not vectorised either.)
    void emit_branch_loop(const HoldKernel& k, const std::map<int, std::vector<int>>& reductions) {
        for (const auto& entry : reductions)
            for (int id : entry.second) {
                var_[id] = "t" + std::to_string(id);
                out_ << "    double " << var_[id] << " = 0.0;\n";
            }
        const std::string chunk = std::to_string(kChunk);
        out_ << "    for (int j0 = 0; j0 < n_holds; j0 += " << chunk << ") { /* " << k.name << " */\n"
             << "        const int jn = n_holds - j0 < " << chunk << " ? n_holds - j0 : " << chunk << ";\n";
        for (const auto& entry : reductions) {
            const std::string r = "r" + std::to_string(entry.first);
            out_ << "        double " << r << "x[" << chunk << "], " << r << "y[" << chunk << "], " << r << "s["
                 << chunk << "];\n"
                 << "        int " << r << "n = 0;\n";
        }
        out_ << "        for (int j = 0; j < jn; ++j) {\n"
             << "            const double *hold = holds + " << kHoldStride << " * (j0 + j);\n"
             << "            const unsigned mask = (unsigned)hold[3];\n";
        for (const auto& entry : reductions) {
            const std::string r = "r" + std::to_string(entry.first);
            out_ << "            " << r << "x[" << r << "n] = hold[0];\n"
                 << "            " << r << "y[" << r << "n] = hold[1];\n"
                 << "            " << r << "s[" << r << "n] = hold[2];\n"
                 << "            " << r << "n += (mask >> " << g_.reduction(entry.first).mask_bit << ") & 1u;\n";
        }
        out_ << "        }\n";
        for (const auto& [red, ids] : reductions) {
            const HoldReduction& rd = g_.reduction(red);
            const std::string r = "r" + std::to_string(red);
            std::vector<std::string> arg_text;
            for (int a : rd.args) arg_text.push_back(term(a));
            out_ << "        {\n";
            for (int id : ids) out_ << "            double " << r << "o" << id << "[" << chunk << "];\n";
            out_ << "            for (int i = 0; i < " << r << "n; ++i) {\n";
            const std::vector<std::string> values = emit_kernel_nodes(
                k, red, ids, arg_text, r + "_", {r + "x[i]", r + "y[i]", r + "s[i]"}, "                ");
            for (std::size_t i = 0; i < ids.size(); ++i)
                out_ << "                " << r << "o" << ids[i] << "[i] = " << values[i] << ";\n";
            out_ << "            }\n"
                 << "            for (int i = 0; i < " << r << "n; ++i) {\n";
            for (int id : ids) out_ << "                " << var_[id] << " += " << r << "o" << id << "[i];\n";
            out_ << "            }\n"
                 << "        }\n";
        }
        out_ << "    }\n";
    }

    // The loop body of one reduction: the kernel nodes its sums need, with the
    // kernel's arguments read from `arg_text`. Returns the C text of each sum's term.
    std::vector<std::string> emit_kernel_nodes(const HoldKernel& k, int red, const std::vector<int>& ids,
                                               const std::vector<std::string>& arg_text, const std::string& prefix,
                                               const std::array<std::string, 3>& hold_text, const std::string& indent) {
        std::map<int, std::string> local;  // kernel node -> C text
        for (std::size_t i = 0; i < k.args.size(); ++i) local[k.args[i]] = arg_text[i];
        local[k.hold_x] = hold_text[0];
        local[k.hold_y] = hold_text[1];
        local[k.hold_s] = hold_text[2];
        auto text = [&](int id) -> std::string {
            const Node& n = g_.node(id);
            if (n.op == Op::Const) return c_literal(n.value);
            auto it = local.find(id);
            if (it == local.end()) throw std::logic_error("emit_c: kernel uses a node outside the kernel");
            return it->second;
        };
        auto emit_nodes = [&](const std::vector<int>& roots) {
            for (int id : g_.reachable(roots)) {  // a topological order
                const Node& n = g_.node(id);
                if (n.op == Op::Const || n.op == Op::Input || local.count(id)) continue;
                if (n.op == Op::HoldSum) throw std::logic_error("emit_c: nested hold sums");
                const std::string name = prefix + std::to_string(id);
                out_ << indent << "const double " << name << " = "
                     << expression(n, text(n.a), n.b >= 0 ? text(n.b) : "") << ";\n";
                local[id] = name;
            }
        };
        // Intermediates first: every other kernel node may read them.
        for (std::size_t a = 0; a < k.intermediates.size(); ++a) {
            emit_nodes({k.intermediate_def[a]});
            local[k.intermediates[a]] = text(k.intermediate_def[a]);
        }
        std::vector<int> exprs;
        for (int id : ids) exprs.push_back(g_.kernel_expr(g_.reduction(red).kernel, g_.node(id).b));
        emit_nodes(exprs);
        std::vector<std::string> values;
        for (int e : exprs) values.push_back(text(e));
        return values;
    }
};

}  // namespace

std::string emit_c_function(const Graph& g, const CFunction& f) {
    std::ostringstream out;
    Writer(g, out).function(f);
    return out.str();
}

}  // namespace climb::codegen
