// `cgmres` for every robot size the build has (climb_model_sizes.h).
#include "solver/cgmres_optimizer.h"

#include <string>

#include "climb_model_sizes.h"

namespace climb::solver {

std::unique_ptr<Optimizer> make_cgmres(const climb_model& m, int stages, const OptimizerOptions& options) {
#define CLIMB_MAKE_CGMRES(NX_, NU_) \
    if (m.nx == NX_ && m.nu == NU_) return std::make_unique<Cgmres<NX_, NU_>>(m, stages, options);
    CLIMB_FOR_EACH_MODEL_SIZE(CLIMB_MAKE_CGMRES)
#undef CLIMB_MAKE_CGMRES
    throw std::invalid_argument(std::string("cgmres: no instantiation for the sizes of robot ") + m.name);
}

}  // namespace climb::solver
