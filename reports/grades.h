// The report's section for walls that carry a grade (real routes: runs.csv's `grade`,
// `grade_index`): per solver configuration, success and climb time by grade, climbed /
// plannable, Spearman correlations of the grade with success, climb time and planned
// moves, the problems hardest relative to their grade, and the closed loop's hand
// sequences beside the planner's. The figures (GradeStats) apart from the document
// parts, so the figures can be tested without reading HTML.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "reports/document.h"
#include "reports/results_folder.h"
#include "reports/statistics.h"

namespace climb::reports {

struct GradeRow {
    std::string grade;                // as the board writes it, "6B+"
    std::optional<int> grade_index;   // nullopt: a grade text without its ordinal
    std::size_t problems = 0;         // distinct walls (a wall's seeds and repeats are runs)
    std::size_t runs = 0;
    std::size_t climbed = 0;
    std::size_t plannable = 0;        // runs whose wall the planner called climbable
    std::size_t unjudged = 0;         // runs whose wall the planner could not judge (search limit)
    std::size_t climbed_plannable = 0;  // of the plannable runs, those that climbed
    std::vector<double> climb_times_s;  // climbed runs
};

struct GradeStats {
    std::vector<GradeRow> rows;  // by grade_index (rows without one last), then grade text
    GradeRow all;                // every graded run
    // grade_index against: climbed (0/1) over graded runs; climb time over climbed runs;
    // planned_moves over plannable runs; and best height over graded runs that ran (the
    // one figure left when nothing climbs).
    Spearman success, climb_time, planned_moves, best_height;
    // Failed graded runs, hardest relative to their grade first: those whose wall is
    // plannable (the geometry allows the climb, the controller did not make it) first,
    // then those the planner could not judge, then the unplannable; in each the lowest
    // grade first, then fewer planned moves, then the lower best height. Run indices, all.
    std::vector<std::size_t> hardest;
    // Graded runs that climbed or whose wall is plannable, by grade: whose hand sequences
    // the section sets beside the planner's. Run indices, all of them.
    std::vector<std::size_t> sequences;
    std::size_t errored = 0;   // runs of the configuration that errored: left out of everything
    std::size_t ungraded = 0;  // runs of the configuration on walls without a grade: left out
};

// Some run carries a grade (text or index): the report then has the section.
bool has_grades(const Results& results);

// The figures of one configuration: `runs` are indices into results.runs.
GradeStats grade_stats(const Results& results, const std::vector<std::size_t>& runs);

// The limbs whose hold sequences the section compares: those whose name contains
// "hand" (any case); without any, the first two limbs (the bundled robots list
// right_hand, left_hand first).
std::vector<std::size_t> hand_limbs(const std::vector<std::string>& limbs);

// The section, heading included, into `doc`: one part per configuration (configs in
// column order, labels per run as configuration_labels gives them).
void add_grade_section(Document& doc, const Results& results, const std::vector<std::string>& labels,
                       const std::vector<std::string>& configs);

}  // namespace climb::reports
