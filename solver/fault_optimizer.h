// Test-only optimisers that fail the way a library can fail inside a run: they
// climb as `rti` for a few updates, then abort (an assertion), fault (SIGSEGV), hang
// or throw something that is no std::exception. They exist so that the tests can
// check that a sweep isolates such a run (README "Faults in a sweep").
//
// They are not reachable by accident: only when the environment variable
// CLIMB_TEST_FAULTS is set to 1 are they listed by optimizer_names() and made by
// make_optimizer(); otherwise their names are unknown solvers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solver/optimizer.h"

namespace climb::solver {

// CLIMB_TEST_FAULTS=1 in the environment.
bool test_faults_enabled();
// "fault_abort", "fault_segv", "fault_hang", "fault_throw" when enabled, else none.
std::vector<std::string> fault_optimizer_names();
bool is_fault_optimizer(const std::string& name);
// `inner` is the rti optimiser it climbs with before its fault.
std::unique_ptr<Optimizer> make_fault_optimizer(const std::string& name, std::unique_ptr<Optimizer> inner);

}  // namespace climb::solver
