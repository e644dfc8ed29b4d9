// Symbolic differentiation on a Graph, in forward and reverse mode.
//
// Both modes build new nodes in the same graph, so derivatives share
// subexpressions with the function and with each other through hash-consing.
// The usual pairing: Jacobians of vector maps by forward mode (one sweep per
// input direction), gradients of scalars by reverse mode (one sweep), Hessians
// forward-over-reverse.
#pragma once

#include <vector>

#include "expr.h"

namespace climb::codegen {

// Directional derivatives: for each output, sum_i d out / d inputs[i] * seeds[i].
std::vector<int> forward(Graph& g, const std::vector<int>& outputs,
                         const std::vector<int>& inputs, const std::vector<int>& seeds);

// Adjoints: for each input, sum_o adjoint_seeds[o] * d outputs[o] / d input.
std::vector<int> reverse(Graph& g, const std::vector<int>& outputs,
                         const std::vector<int>& adjoint_seeds, const std::vector<int>& inputs);

// d out / d inputs by reverse mode.
std::vector<int> gradient(Graph& g, int out, const std::vector<int>& inputs);

// Row-major Jacobian d outputs[r] / d inputs[c] by forward mode, one sweep per column.
std::vector<int> jacobian(Graph& g, const std::vector<int>& outputs, const std::vector<int>& inputs);

// Row-major Hessian of a scalar, forward over reverse. Only the lower triangle is
// built; the upper triangle repeats it, so each entry is one node.
std::vector<int> hessian(Graph& g, int out, const std::vector<int>& inputs);

// Same, when the gradient is already built (shares it with the caller).
std::vector<int> hessian_of_gradient(Graph& g, const std::vector<int>& grad,
                                     const std::vector<int>& inputs);

}  // namespace climb::codegen
