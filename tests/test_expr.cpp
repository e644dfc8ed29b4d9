// The expression graph, its differentiation and the C emitter, on small
// expressions whose derivatives are known or checked by finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "diff.h"
#include "emit_c.h"
#include "expr.h"
#include "graph_eval.h"

using namespace climb::codegen;
using climbtest::EvalHold;
using climbtest::GraphEval;

TEST(Graph, HashConsingSharesEqualExpressions) {
    Graph g;
    const int x = g.input("x[0]"), y = g.input("x[1]");
    EXPECT_EQ(g.input("x[0]"), x);
    EXPECT_EQ(g.add(x, y), g.add(y, x));
    EXPECT_EQ(g.mul(g.sin(x), y), g.mul(y, g.sin(x)));
    const int before = g.size();
    const int e1 = g.add(g.mul(x, y), g.cos(x));
    const int after_first = g.size();
    const int e2 = g.add(g.cos(x), g.mul(y, x));
    EXPECT_EQ(e1, e2);
    EXPECT_EQ(g.size(), after_first) << "rebuilding an expression must not add nodes";
    EXPECT_GT(after_first, before);
}

TEST(Graph, SimplifiesIdentitiesAndFoldsConstants) {
    Graph g;
    const int x = g.input("x");
    EXPECT_EQ(g.mul(x, g.zero()), g.zero());
    EXPECT_EQ(g.mul(g.one(), x), x);
    EXPECT_EQ(g.add(x, g.zero()), x);
    EXPECT_EQ(g.sub(x, x), g.zero());
    EXPECT_EQ(g.neg(g.neg(x)), x);
    EXPECT_EQ(g.div(x, x), g.one());
    EXPECT_EQ(g.add(g.constant(2), g.constant(3)), g.constant(5));
    EXPECT_EQ(g.mul(g.neg(x), g.constant(2)), g.neg(g.mul(x, g.constant(2))));
    EXPECT_THROW(g.div(x, g.zero()), std::invalid_argument);
}

namespace {
// f(x, y) = sin(x y) + sqrt(1 + x^2) / (y + 3) - cos(x) y
struct Smooth {
    Graph g;
    int x, y, f;
    Smooth() {
        x = g.input("x");
        y = g.input("y");
        f = g.sub(g.add(g.sin(g.mul(x, y)),
                        g.div(g.sqrt(g.add(g.one(), g.mul(x, x))), g.add(y, g.constant(3)))),
                  g.mul(g.cos(x), y));
    }
    double eval(int id, double xv, double yv) { return GraphEval(g, {{"x", xv}, {"y", yv}})(id); }
};
}  // namespace

TEST(Differentiation, ForwardAndReverseMatchTheAnalyticGradient) {
    Smooth s;
    const std::vector<int> grad_rev = gradient(s.g, s.f, {s.x, s.y});
    const std::vector<int> grad_fwd = jacobian(s.g, {s.f}, {s.x, s.y});
    for (double xv : {-1.3, 0.2, 0.9})
        for (double yv : {-0.5, 0.7, 2.0}) {
            const double dfx = yv * std::cos(xv * yv) + xv / std::sqrt(1 + xv * xv) / (yv + 3) + std::sin(xv) * yv;
            const double dfy = xv * std::cos(xv * yv) - std::sqrt(1 + xv * xv) / ((yv + 3) * (yv + 3)) - std::cos(xv);
            EXPECT_NEAR(s.eval(grad_rev[0], xv, yv), dfx, 1e-13);
            EXPECT_NEAR(s.eval(grad_rev[1], xv, yv), dfy, 1e-13);
            EXPECT_NEAR(s.eval(grad_fwd[0], xv, yv), dfx, 1e-13);
            EXPECT_NEAR(s.eval(grad_fwd[1], xv, yv), dfy, 1e-13);
        }
}

TEST(Differentiation, HessianMatchesFiniteDifferencesAndIsSymmetric) {
    Smooth s;
    const std::vector<int> grad = gradient(s.g, s.f, {s.x, s.y});
    const std::vector<int> H = hessian(s.g, s.f, {s.x, s.y});
    EXPECT_EQ(H[1], H[2]) << "one node per symmetric pair";
    const double xv = 0.4, yv = -0.8, e = 1e-6;
    for (int c = 0; c < 2; ++c)
        for (int r = 0; r < 2; ++r) {
            const double dx = c == 0 ? e : 0, dy = c == 1 ? e : 0;
            const double fd = (s.eval(grad[r], xv + dx, yv + dy) - s.eval(grad[r], xv - dx, yv - dy)) / (2 * e);
            EXPECT_NEAR(s.eval(H[r * 2 + c], xv, yv), fd, 1e-7);
        }
}

namespace {
// A field like the climbing model's: sum over holds of a kernel in (px, py).
struct Field {
    Graph g;
    int kernel, px, py, w;
    std::vector<EvalHold> holds{{0.1, 0.2, 0.8, 1u}, {-0.3, 0.5, 0.4, 3u}, {0.6, -0.1, 1.0, 2u}};
    Field() {
        kernel = g.make_kernel("well", 2);
        const HoldKernel& k = g.kernel(kernel);
        const int dx = g.sub(k.args[0], k.hold_x), dy = g.sub(k.args[1], k.hold_y);
        const int d2 = g.add(g.mul(dx, dx), g.mul(dy, dy));
        const int r = g.sub(g.one(), g.div(k.hold_s, g.add(g.one(), g.mul(g.constant(10), d2))));
        g.set_kernel_value(kernel, g.mul(r, r));
        // the tip position is itself an expression of the inputs
        const int a = g.input("x[0]"), b = g.input("x[1]");
        px = g.mul(g.constant(0.5), g.cos(a));
        py = g.add(g.mul(g.constant(0.5), g.sin(a)), b);
        w = g.add(g.hold_sum(kernel, {px, py}, 0), g.mul(g.constant(2), g.hold_sum(kernel, {px, py}, 1)));
    }
    double eval(int id, double a, double b) { return GraphEval(g, {{"x[0]", a}, {"x[1]", b}}, holds)(id); }
};
}  // namespace

TEST(HoldSum, DerivativesThroughTheSumMatchFiniteDifferences) {
    Field f;
    const std::vector<int> in{f.g.input("x[0]"), f.g.input("x[1]")};
    const std::vector<int> grad = gradient(f.g, f.w, in);
    const std::vector<int> H = hessian_of_gradient(f.g, grad, in);
    const double a = 0.7, b = 0.1, e = 1e-6;
    for (int c = 0; c < 2; ++c) {
        const double da = c == 0 ? e : 0, db = c == 1 ? e : 0;
        const double fd = (f.eval(f.w, a + da, b + db) - f.eval(f.w, a - da, b - db)) / (2 * e);
        EXPECT_NEAR(f.eval(grad[c], a, b), fd, 1e-8);
        for (int r = 0; r < 2; ++r) {
            const double fd2 = (f.eval(grad[r], a + da, b + db) - f.eval(grad[r], a - da, b - db)) / (2 * e);
            EXPECT_NEAR(f.eval(H[r * 2 + c], a, b), fd2, 1e-6);
        }
    }
}

TEST(HoldSum, MaskSelectsHolds) {
    Field f;
    // mask bit 0: holds 0 and 1; bit 1: holds 1 and 2.
    const double a = 0.3, b = 0.2;
    auto well = [&](double px, double py, const EvalHold& h) {
        const double d2 = (px - h.x) * (px - h.x) + (py - h.y) * (py - h.y);
        const double r = 1 - h.s / (1 + 10 * d2);
        return r * r;
    };
    const double px = 0.5 * std::cos(a), py = 0.5 * std::sin(a) + b;
    const double expect = well(px, py, f.holds[0]) + well(px, py, f.holds[1]) +
                          2 * (well(px, py, f.holds[1]) + well(px, py, f.holds[2]));
    EXPECT_NEAR(f.eval(f.w, a, b), expect, 1e-15);
}

TEST(Emitter, ReadsTheHoldsOncePerKernelAndPacksThemPerTip) {
    Field f;
    const std::vector<int> in{f.g.input("x[0]"), f.g.input("x[1]")};
    const std::vector<int> grad = gradient(f.g, f.w, in);
    const std::vector<int> H = hessian_of_gradient(f.g, grad, in);
    CFunction fn{"field_hess", "test", {"const double *x", "const double *holds", "int n_holds", "double *w", "double *g", "double *H"}, {}};
    fn.outputs.push_back({"*w", f.w});
    for (int i = 0; i < 2; ++i) fn.outputs.push_back({"g[" + std::to_string(i) + "]", grad[i]});
    for (int i = 0; i < 4; ++i) fn.outputs.push_back({"H[" + std::to_string(i) + "]", H[i]});
    const std::string c = emit_c_function(f.g, fn);
    auto count = [&](const std::string& what) {
        int n = 0;
        for (std::size_t at = c.find(what); at != std::string::npos; at = c.find(what, at + 1)) ++n;
        return n;
    };
    // One pass over the holds (in chunks) for all the sums; per tip a packing by
    // its mask bit, a branch-free pass over the packed holds and a sum in order.
    EXPECT_EQ(count("holds + "), 1) << c;
    EXPECT_EQ(count("for (int j0 = 0; j0 < n_holds;"), 1) << c;
    EXPECT_NE(c.find("(mask >> 0) & 1u"), std::string::npos) << c;
    EXPECT_NE(c.find("(mask >> 1) & 1u"), std::string::npos) << c;
    EXPECT_EQ(count("for (int i = 0; i < r"), 4) << c;  // two tips: a term pass and a sum pass each
    EXPECT_EQ(count("if ("), 0) << c;
    EXPECT_EQ(c.find("alloc"), std::string::npos);
    EXPECT_NE(c.find("void field_hess(const double *x, const double *holds, int n_holds, double *w, double *g, double *H)"),
              std::string::npos);
}

TEST(Emitter, LiteralsRoundTrip) {
    for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 3.0}) {
        std::string s = c_literal(v);
        if (s.front() == '(') s = s.substr(1, s.size() - 2);
        EXPECT_EQ(std::stod(s), v);
        EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;
    }
}
