#include "solver/fault_optimizer.h"

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>

namespace climb::solver {

namespace {

constexpr int kFaultAfter = 3;  // updates climbed as rti before the fault

class FaultOptimizer final : public Optimizer {
public:
    FaultOptimizer(std::string name, std::unique_ptr<Optimizer> inner) : name_(std::move(name)), inner_(std::move(inner)) {}
    const char* name() const override { return name_.c_str(); }
    const char* version() const override { return "test fault"; }
    SolveStats solve(const Ocp& ocp, const double* x0) override {
        if (++updates_ > kFaultAfter) fault();
        return inner_->solve(ocp, x0);
    }
    const std::vector<double>& states() const override { return inner_->states(); }
    const std::vector<double>& inputs() const override { return inner_->inputs(); }
    void set_guess(const std::vector<double>& states, const std::vector<double>& inputs) override {
        inner_->set_guess(states, inputs);
    }

private:
    void fault() {
        if (name_ == "fault_abort") std::abort();  // what a failed assert() in a library does
        if (name_ == "fault_segv") std::raise(SIGSEGV);
        if (name_ == "fault_hang")
            for (;;) ::sleep(1);  // a solver that never returns (asleep, not spinning: cheap for the tests)
        if (name_ == "fault_throw") throw 42;  // no std::exception: nothing in the run catches it
    }
    std::string name_;
    std::unique_ptr<Optimizer> inner_;
    int updates_ = 0;
};

}  // namespace

bool test_faults_enabled() {
    const char* v = std::getenv("CLIMB_TEST_FAULTS");
    return v && std::strcmp(v, "1") == 0;
}

std::vector<std::string> fault_optimizer_names() {
    if (!test_faults_enabled()) return {};
    return {"fault_abort", "fault_segv", "fault_hang", "fault_throw"};
}

bool is_fault_optimizer(const std::string& name) {
    for (const std::string& n : fault_optimizer_names())
        if (n == name) return true;
    return false;
}

std::unique_ptr<Optimizer> make_fault_optimizer(const std::string& name, std::unique_ptr<Optimizer> inner) {
    return std::make_unique<FaultOptimizer>(name, std::move(inner));
}

}  // namespace climb::solver
