// `climb walls ...` run in-process for the wall tests: its exit code and what it printed.
#pragma once

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/walls_command.h"

namespace climb::walls::test_support {

struct CommandRun {
    int code = -1;
    std::string out, err;
};

inline CommandRun run_command(std::vector<std::string> args) {
    CLI::App app("climb");
    int code = -1;
    add_walls_command(app, &code);
    args.insert(args.begin(), "climb");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    app.parse(static_cast<int>(argv.size()), argv.data());
    CommandRun r;
    r.out = ::testing::internal::GetCapturedStdout();
    r.err = ::testing::internal::GetCapturedStderr();
    r.code = code;
    return r;
}

}  // namespace climb::walls::test_support
