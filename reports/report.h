// `climb report RESULTS_DIR`: report.html and report.md from a results folder alone.
#pragma once

#include <string>
#include <vector>

#include "reports/results_folder.h"

namespace climb::reports {

struct ReportOptions {
    std::string results_dir;
    std::string out_dir;  // where report.html, report.md and report/ go; empty: results_dir
};

struct ReportFiles {
    std::string html, md;             // paths written
    std::vector<std::string> images;  // every image the report references, as paths on disk
    std::vector<std::string> notes;   // what is missing (traces, walls...), also in the report
};

// Throws ResultsReadError on a folder that does not read.
ReportFiles write_report(const ReportOptions& options);

// What a summary column is: the solver, plus every parameter, robot or integrator that
// differs from the most common value among that solver's runs (seed and repeat aside:
// runs differing only in them share a column). One label per run, in run order.
std::vector<std::string> configuration_labels(const Results& results);

}  // namespace climb::reports
