#include "reports/report_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "reports/compare.h"
#include "reports/report.h"

namespace climb::reports {

void add_report_commands(CLI::App& app, int* exit_code) {
    // Options live as long as the app: the callbacks run after parsing.
    auto report_opt = std::make_shared<ReportOptions>();
    auto* report = app.add_subcommand("report", "report.html and report.md from a results folder (tables, hold choice, plots)");
    report->add_option("RESULTS_DIR", report_opt->results_dir, "results folder (climb sweep --out)")->required();
    report->add_option("--out", report_opt->out_dir, "where to write (default: RESULTS_DIR)");
    report->footer("exit codes: 0 written, 2 bad input (not a results folder, a file that does not parse)");
    report->callback([report_opt, exit_code] {
        try {
            const ReportFiles f = write_report(*report_opt);
            for (const std::string& n : f.notes) std::fprintf(stderr, "climb report: note: %s\n", n.c_str());
            std::printf("report: %s (and %s, %zu images)\n", f.html.c_str(), f.md.c_str(), f.images.size());
            *exit_code = 0;
        } catch (const ResultsReadError& e) {
            std::fprintf(stderr, "climb report: %s\n", e.what());
            *exit_code = 2;
        }
    });

    auto cmp = std::make_shared<CompareOptions>();
    auto* compare = app.add_subcommand("compare", "judge a candidate results folder against a baseline: regressions, hold changes");
    compare->add_option("BASELINE_DIR", cmp->baseline_dir, "results folder of the last good version")->required();
    compare->add_option("CANDIDATE_DIR", cmp->candidate_dir, "results folder of the new version")->required();
    compare->add_option("--out", cmp->out_dir, "where compare.html and compare.md go (default: CANDIDATE_DIR)");
    compare->add_option("--min-time-change", cmp->min_time_change,
                        "solve-time regression: median slower by at least this fraction (and the U test)")
        ->capture_default_str()->check(CLI::NonNegativeNumber);
    compare->add_option("--alpha", cmp->alpha, "solve-time regression: Mann-Whitney U test p below this")
        ->capture_default_str()->check(CLI::Range(0.0, 1.0));
    compare->add_option("--climb-time-rel", cmp->climb_time_rel, "climb-time regression: slower by more than this fraction...")
        ->capture_default_str()->check(CLI::NonNegativeNumber);
    compare->add_option("--climb-time-abs", cmp->climb_time_abs_s, "...and more than these seconds")
        ->capture_default_str()->check(CLI::NonNegativeNumber);
    compare->add_flag("--holds-fail", cmp->holds_fail, "a changed hold choice counts as a regression");
    compare->add_flag("--missing-fail", cmp->missing_fail, "a run on one side only counts as a regression");
    compare->footer("exit codes: 0 nothing regressed, 1 something did, 2 bad input");
    compare->callback([cmp, exit_code] { *exit_code = run_compare(*cmp, std::cout, std::cerr); });
}

}  // namespace climb::reports
