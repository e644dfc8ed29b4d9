// What `climb` says about itself: --version, and `climb run --help`'s parameter table
// (every parameter with its unit and default). The built binary is run as a user runs it.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli/meta.h"
#include "cli/parameters.h"

namespace {

struct Output {
    int code;
    std::string text;  // stdout and stderr together
};

Output run_climb(const std::string& args) {
    const std::string cmd = "'" CLIMB_BINARY "' " + args + " 2>&1 </dev/null";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return {-1, "popen failed"};
    std::string text;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) text.append(buf, n);
    const int status = ::pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

// The line of `text` that starts with `prefix`, or "".
std::string line_starting(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) return line;
    return "";
}

}  // namespace

TEST(ClimbCliHelp, VersionSaysVersionRevisionAndBuild) {
    const Output r = run_climb("--version");
    EXPECT_EQ(r.code, 0) << r.text;
    EXPECT_EQ(r.text, climb::cli::version_text() + "\n");
    EXPECT_NE(r.text.find("climbmpc"), std::string::npos) << r.text;
    EXPECT_NE(line_starting(r.text, "git revision "), "") << r.text;
    const std::string built = line_starting(r.text, "built ");
    EXPECT_NE(built.find(" with "), std::string::npos) << r.text;
    EXPECT_NE(built.find("flags"), std::string::npos) << r.text;
    EXPECT_EQ(run_climb("--version run").code, 0) << "--version wins over what follows, like --help";
}

TEST(ClimbCliHelp, RunHelpListsEveryParameterWithUnitAndDefault) {
    const Output r = run_climb("run --help");
    ASSERT_EQ(r.code, 0) << r.text;
    const std::vector<std::string> defaults = climb::cli::parameter_defaults();
    ASSERT_EQ(defaults.size(), climb::cli::parameters().size());
    for (std::size_t i = 0; i < defaults.size(); ++i) {
        const climb::cli::ParameterInfo& p = climb::cli::parameters()[i];
        const std::string line = line_starting(r.text, "  " + p.name + " ");
        ASSERT_NE(line, "") << p.name << " is not listed:\n" << r.text;
        EXPECT_NE(line.find(" " + (p.unit.empty() ? std::string("-") : p.unit) + " "), std::string::npos) << line;
        EXPECT_NE(line.find(" " + defaults[i] + " "), std::string::npos) << line;
    }
}

TEST(ClimbCliHelp, DefaultsAreTheCoresDefaults) {
    const std::vector<std::string> d = climb::cli::parameter_defaults();
    const auto value = [&](const std::string& name) {
        for (std::size_t i = 0; i < d.size(); ++i)
            if (climb::cli::parameters()[i].name == name) return d[i];
        return std::string("(no such parameter)");
    };
    EXPECT_EQ(value("dt_ctrl"), "0.01");
    EXPECT_EQ(value("time_limit"), "60");
    EXPECT_EQ(value("v_ref"), "0.1");
    EXPECT_EQ(value("stages"), "20");
    EXPECT_EQ(value("u_bound"), "2");
    EXPECT_EQ(value("Sm"), "3");
    EXPECT_EQ(value("Sh"), "10");
    EXPECT_EQ(value("release"), "arbitrated");
    EXPECT_EQ(value("r_grasp"), "0.05");
    EXPECT_EQ(value("goal_height"), "wall's");
    EXPECT_EQ(value("sigma"), "wall's, else 100");
    EXPECT_EQ(value("max_iterations"), "solver's");
    EXPECT_EQ(value("warm_start"), "solver's");
    EXPECT_EQ(value("kkt_tolerance"), "solver's");
    EXPECT_EQ(value("nlopt_algorithm"), "slsqp");
}
