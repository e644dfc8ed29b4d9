// The C emitter: one straight-line, allocation-free C99 function per CFunction.
//
// Only the nodes the outputs need are written, each once, as a `const double`
// local, in an order where every HoldSum is delayed until all the arguments of
// every other sum of its kernel are ready, so one loop over the hold array
// computes all of them together (value, gradient and Hessian of every tip's
// well in a single pass).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "expr.h"

namespace climb::codegen {

struct CFunction {
    std::string name;
    std::string doc;                  // one comment line above the definition
    std::vector<std::string> params;  // declarations, e.g. "const double *x"
    // lvalue (e.g. "g[3]") and the node whose value it receives
    std::vector<std::pair<std::string, int>> outputs;
};

// The hold array layout the emitted loops read: x, y, stability, limb mask.
inline constexpr int kHoldStride = 4;
// Holds packed per tip at a time by the generated hold sums (a stack buffer each).
inline constexpr int kChunk = 32;

std::string c_prototype(const CFunction& f);
std::string emit_c_function(const Graph& g, const CFunction& f);

// A double literal that C reads back to the same value.
std::string c_literal(double v);

}  // namespace climb::codegen
