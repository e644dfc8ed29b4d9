// The report's plots, drawn with PLplot (Debian libplplot-dev, C++ plstream) into SVG
// files: axes, units and a legend on every one.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace climb::reports {

struct Series {
    std::string label;
    std::vector<double> x, y;
};

struct XYPlot {
    std::string title, x_label, y_label;
    std::vector<Series> series;
    std::optional<double> h_line;  // a dashed horizontal reference line (e.g. the goal)
    std::string h_line_label;
};

// Lines (waist height against time, one series per solver).
void plot_lines(const std::string& svg_path, const XYPlot& plot);
// Points (climb time against a wall feature, one series per solver).
void plot_points(const std::string& svg_path, const XYPlot& plot);

struct BoxStats {
    std::string label;
    double p05 = 0, q1 = 0, median = 0, q3 = 0, p95 = 0, max = 0;
    std::size_t n = 0;
};
BoxStats box_stats(std::string label, const std::vector<double>& sample);

// Horizontal box plot on a log axis (solve times): box the quartiles, bar the median,
// whiskers the 5th and 95th percentiles, a cross the maximum; one row per box.
void plot_boxes(const std::string& svg_path, const std::string& title, const std::string& x_label,
                const std::vector<BoxStats>& boxes);

struct GanttBar {
    int lane = 0;
    double start = 0, end = 0;
    std::string label;
};

// One lane per limb, a bar per grasp labelled with its hold id, a line at `marker`
// (the climb time) when given.
void plot_gantt(const std::string& svg_path, const std::string& title, const std::vector<std::string>& lanes,
                const std::vector<GanttBar>& bars, double t_end, std::optional<double> marker,
                const std::string& marker_label);

}  // namespace climb::reports
