// Progress of a sweep on stderr: a bar with counts and ETA when stderr is a
// terminal, a plain line per finished run when it is not (logs of nightly jobs).
// The bar's line is cut to fit the terminal's width, asked again at every update.
#pragma once

#include <chrono>
#include <string>

#include "cli/run_climb.h"

namespace climb::cli {

class Progress {
public:
    Progress(int total, int jobs);
    // `text`: progress_text of the run (the line printed when stderr is no terminal).
    void finished(const std::string& run_id, const std::string& text, int climbed, int errors);
    void done();

private:
    int total_, jobs_, count_ = 0;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

// What a finished run's line says: its outcome, solve median and run time.
std::string progress_text(const RunRecord& r);

// What the bar's line shows.
struct ProgressState {
    int done = 0, total = 0, climbed = 0, errors = 0;
    double elapsed_s = 0, eta_s = 0;  // eta: NaN when unknown
    std::string last_run;             // the run id that just finished ("" at the start)
};

// The bar's line for a terminal `columns` wide: at most columns - 1 characters (the
// last column is left free, where some terminals wrap), without "\r" or escapes. The
// counts come first; as the width shrinks it drops the run id, then the elapsed time,
// then the climbed and error counts, narrows the bar, drops the bar, and at last cuts.
std::string progress_line(const ProgressState& state, int columns);

// The terminal's width: stderr's (ioctl TIOCGWINSZ), else $COLUMNS, else 80.
int terminal_columns();

// "1m05s", "42s"
std::string format_duration(double seconds);

}  // namespace climb::cli
