#include "solver/riccati.h"

namespace climb::solver {

template class Riccati<4, 2>;
template class Riccati<12, 12>;

}  // namespace climb::solver
