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

// The results could not be written (a full disk, an unwritable folder): the message
// names the path and the system's reason. Nothing written before is lost.
struct ResultsWriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A run's lines as the results folder appends them: made where the run ran (a
// sweep's worker process), appended by the sweep in sweep order.
struct RunRows {
    std::string run_id, status, error;
    std::string runs_line;    // its runs.csv line, "\n" included
    std::string grasps_text;  // its grasps.csv lines (none: "")
};
RunRows run_rows(const RunRecord& record);
// The planner's columns (plannable, planned_moves, plan_sequences) of a row set to `plan`'s:
// a sweep fills them in when another worker planned the wall while this run climbed.
void set_plan_columns(RunRows& rows, const PlanCell& plan);
// Those three columns' values.
std::vector<std::string> plan_fields(const PlanCell& plan);

// A run's own files, each written atomically (a temporary file renamed): solve_times/<id>.csv,
// trace/<id>.csv (with a trace), walls/<wall_hash>.yaml (if not there yet). Thread- and
// process-safe for different runs. Throws ResultsWriteError naming the path.
void write_run_files(const std::string& dir, const RunRecord& record);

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

    // All of a run's files; its runs.csv row last: write_run_files, then commit.
    void write(const RunRecord& record);
    // A run's grasps.csv lines, then its runs.csv line. Throws ResultsWriteError on an
    // I/O error, after cutting both files back to where they were: never a half row.
    void commit(const RunRows& rows);

    // Removes the temporary files a killed process left (files named *.tmp or *.tmp-*
    // in the folder, solve_times/, trace/, walls/, images/ and its run folders);
    // returns their paths.
    std::vector<std::string> remove_stale_temporaries();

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

// Writes `text` to `path` through a temporary file of its own (`path`.tmp-<pid>-<n>)
// and a rename: `path` is the old file or the new one, never a part. Throws
// ResultsWriteError naming the path and the reason (the temporary file removed).
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace climb::cli
