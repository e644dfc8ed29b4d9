// A test helper: evaluates a Graph node numerically by interpretation, so the
// expression graph and its derivatives can be checked without emitting C.
#pragma once

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "expr.h"

namespace climbtest {

struct EvalHold { double x, y, s; unsigned mask; };

class GraphEval {
public:
    GraphEval(const climb::codegen::Graph& g, std::map<std::string, double> inputs,
              std::vector<EvalHold> holds = {})
        : g_(g), inputs_(std::move(inputs)), holds_(std::move(holds)) {}

    double operator()(int id) { return eval(id, nullptr); }

private:
    using Op = climb::codegen::Op;
    const climb::codegen::Graph& g_;
    std::map<std::string, double> inputs_;
    std::vector<EvalHold> holds_;
    std::map<int, double> memo_;

    // `local` maps kernel-local inputs while inside a hold sum (no memo there).
    double eval(int id, const std::map<int, double>* local) {
        if (!local) {
            auto it = memo_.find(id);
            if (it != memo_.end()) return it->second;
        }
        const climb::codegen::Node& n = g_.node(id);
        double v = 0;
        auto A = [&] { return eval(n.a, local); };
        auto B = [&] { return eval(n.b, local); };
        switch (n.op) {
            case Op::Const: v = n.value; break;
            case Op::Input:
                if (local && local->count(id)) v = local->at(id);
                else if (inputs_.count(g_.name(id))) v = inputs_.at(g_.name(id));
                else throw std::invalid_argument("GraphEval: no value for input " + g_.name(id));
                break;
            case Op::Add: v = A() + B(); break;
            case Op::Sub: v = A() - B(); break;
            case Op::Mul: v = A() * B(); break;
            case Op::Div: v = A() / B(); break;
            case Op::Neg: v = -A(); break;
            case Op::Sin: v = std::sin(A()); break;
            case Op::Cos: v = std::cos(A()); break;
            case Op::Sqrt: v = std::sqrt(A()); break;
            case Op::Max: v = std::fmax(A(), B()); break;
            case Op::HoldSum: {
                const auto& red = g_.reduction(n.a);
                const auto& k = g_.kernel(red.kernel);
                std::map<int, double> inner;
                for (std::size_t i = 0; i < k.args.size(); ++i) inner[k.args[i]] = eval(red.args[i], local);
                for (const EvalHold& h : holds_) {
                    if (!((h.mask >> red.mask_bit) & 1u)) continue;
                    inner[k.hold_x] = h.x;
                    inner[k.hold_y] = h.y;
                    inner[k.hold_s] = h.s;
                    for (std::size_t a = 0; a < k.intermediates.size(); ++a)
                        inner[k.intermediates[a]] = eval(k.intermediate_def[a], &inner);
                    v += eval(g_.kernel_expr(red.kernel, n.b), &inner);
                }
                break;
            }
        }
        if (!local) memo_[id] = v;
        return v;
    }
};

}  // namespace climbtest
