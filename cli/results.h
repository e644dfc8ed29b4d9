// The results folder of a sweep (README "Results"): runs.csv, grasps.csv,
// solve_times/<run>.csv, trace/<run>.csv, meta.json.
//
// Never half written, never lost: a run's files are written first and its
// runs.csv row last, in one write() of the whole line, flushed, so runs.csv holds
// only whole rows of runs whose other files are complete. --resume keeps those
// rows and skips their runs; --force moves earlier results into previous-<time>/
// rather than overwriting them.
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/run_climb.h"

namespace climb::cli {

// The runs.csv columns, in order (parameters() in the middle).
std::vector<std::string> runs_columns();
// Columns whose values depend on the machine's speed (left out of determinism checks).
const std::set<std::string>& timing_columns();
const std::vector<std::string>& grasps_columns();

// A results folder that exists with results and neither resume nor force: bad input.
struct ResultsError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class ResultsFolder {
public:
    enum class Mode { New, Resume, Force };
    // Creates the folder if needed. Throws ResultsError (a folder with results and
    // Mode::New; a runs.csv of another column schema on resume).
    ResultsFolder(const std::string& dir, Mode mode);
    ~ResultsFolder();
    ResultsFolder(const ResultsFolder&) = delete;
    ResultsFolder& operator=(const ResultsFolder&) = delete;

    const std::string& dir() const { return dir_; }
    // Run ids already in runs.csv (resume).
    const std::set<std::string>& done() const { return done_; }
    // What the constructor did that the user should hear about (moved files, a cut line).
    const std::vector<std::string>& notes() const { return notes_; }

    // All of a run's files; its runs.csv row last. Throws std::runtime_error on I/O errors.
    void write(const RunRecord& record);

    // meta.json, replaced atomically (a temporary file renamed over it).
    void write_meta(const std::string& json_text);

private:
    std::string dir_;
    int runs_fd_ = -1, grasps_fd_ = -1;
    std::set<std::string> done_;
    std::vector<std::string> notes_;
};

// The runs.csv row of a record (same order as runs_columns()).
std::vector<std::string> runs_row(const RunRecord& record);

// Writes `text` to `path` through a temporary file and a rename.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace climb::cli
