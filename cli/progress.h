// Progress of a sweep on stderr: a bar with counts and ETA when stderr is a
// terminal, a plain line per finished run when it is not (logs of nightly jobs).
#pragma once

#include <chrono>
#include <string>

#include "cli/run_climb.h"

namespace climb::cli {

class Progress {
public:
    Progress(int total, int jobs);
    void finished(const RunRecord& r, int climbed, int errors);
    void done();

private:
    int total_, jobs_, count_ = 0;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

// "1m05s", "42s"
std::string format_duration(double seconds);

}  // namespace climb::cli
