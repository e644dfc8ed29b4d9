// The sweep's progress bar: its line fits the terminal, whatever the width.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cli/progress.h"

using climb::cli::progress_line;
using climb::cli::ProgressState;

namespace {

ProgressState state(int done, int total) {
    ProgressState s;
    s.done = done;
    s.total = total;
    s.climbed = done;
    s.errors = 0;
    s.elapsed_s = 3 * 3600 + 125;
    s.eta_s = done ? 1234 : NAN;
    s.last_run = done ? "uniform60_seed7-cgmres-519626fe3d2a6baa" : "";
    return s;
}

}  // namespace

TEST(Progress, NoLineIsLongerThanTheTerminal) {
    for (int width : {40, 80, 200})
        for (int total : {1, 59, 12345})
            for (int done : {0, 1, total / 2, total}) {
                const std::string line = progress_line(state(done, total), width);
                EXPECT_LT(line.size(), static_cast<std::size_t>(width)) << width << ": " << line;
                EXPECT_NE(line.find(std::to_string(done) + "/" + std::to_string(total)), std::string::npos) << line;
                EXPECT_EQ(line.find('\n'), std::string::npos);
                EXPECT_EQ(line.find('\r'), std::string::npos);
            }
}

TEST(Progress, WideTerminalShowsEverything) {
    const std::string line = progress_line(state(12, 59), 200);
    EXPECT_EQ(line.rfind("[" + std::string(6, '#') + std::string(24, '.') + "] 12/59", 0), 0u) << line;
    for (const char* part : {"climbed 12", "errors 0", "elapsed 3h02m", "ETA 20m34s", "(uniform60_seed7-cgmres-519626fe3d2a6baa)"})
        EXPECT_NE(line.find(part), std::string::npos) << part << " in " << line;
}

TEST(Progress, EightyColumnsDropTheRunIdFirst) {
    const std::string line = progress_line(state(12, 59), 80);
    EXPECT_EQ(line.find("uniform60_seed7"), std::string::npos) << line;
    for (const char* part : {"] 12/59", "climbed 12", "errors 0", "elapsed", "ETA 20m34s"})
        EXPECT_NE(line.find(part), std::string::npos) << part << " in " << line;
}

TEST(Progress, FortyColumnsKeepBarCountsAndEta) {
    const std::string line = progress_line(state(59, 59), 40);
    EXPECT_EQ(line.front(), '[');
    EXPECT_EQ(line.find('.'), std::string::npos) << "all done: a full bar: " << line;
    EXPECT_NE(line.find("] 59/59"), std::string::npos) << line;
    EXPECT_NE(line.find("ETA 20m34s"), std::string::npos) << line;
}

TEST(Progress, TinyTerminalsGetACutLine) {
    for (int width : {0, 1, 2, 8, 20}) {
        const std::string line = progress_line(state(7, 59), width);
        EXPECT_LE(line.size(), static_cast<std::size_t>(std::max(width - 1, 1))) << width << ": " << line;
        EXPECT_FALSE(line.empty());
    }
}

TEST(Progress, WidthFromColumnsWhenStderrIsNoTerminal) {
    if (::isatty(STDERR_FILENO)) GTEST_SKIP() << "stderr is a terminal: its own width wins";
    ::setenv("COLUMNS", "123", 1);
    EXPECT_EQ(climb::cli::terminal_columns(), 123);
    ::setenv("COLUMNS", "wide", 1);
    EXPECT_EQ(climb::cli::terminal_columns(), 80);
    ::unsetenv("COLUMNS");
    EXPECT_EQ(climb::cli::terminal_columns(), 80);
}
