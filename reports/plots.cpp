#include "reports/plots.h"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "reports/statistics.h"

namespace climb::reports {

namespace {

// cmap0: 0 background, 1 black, 2 grid grey, 3 light fill, then a qualitative palette
// (Tableau 10) for the series.
constexpr int kBlack = 1, kGrey = 2, kLight = 3, kFirstSeries = 4;
constexpr int kPalette[][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},  {148, 103, 189},
                               {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];
// Distinct marks for points, so series differ without colour too.
const char* const kSymbols[] = {"●", "■", "▲", "◆", "▼", "★", "✚", "⬟"};
constexpr int kSymbolCount = sizeof kSymbols / sizeof kSymbols[0];

int series_colour(std::size_t i) { return kFirstSeries + static_cast<int>(i % kPaletteSize); }

// PLplot reads '#' as its escape character.
std::string pl_text(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '#') o += '#';
        o += c;
    }
    return o;
}

std::unique_ptr<plstream> open_svg(const std::string& path, int width, int height) {
    auto pls = std::make_unique<plstream>();
    pls->sdev("svg");
    pls->sfnam(path.c_str());
    pls->spage(0, 0, width, height, 0, 0);
    pls->scmap0n(kFirstSeries + kPaletteSize);
    pls->scol0(0, 255, 255, 255);
    pls->scol0(kBlack, 0, 0, 0);
    pls->scol0(kGrey, 215, 215, 215);
    pls->scol0(kLight, 235, 242, 250);
    for (int i = 0; i < kPaletteSize; ++i) pls->scol0(kFirstSeries + i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
    pls->init();
    pls->adv(0);
    pls->schr(0, 0.85);
    return pls;
}

struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    // Empty or flat ranges get a width; a margin so points do not sit on the frame.
    void pad(double frac) {
        if (!(lo <= hi)) lo = 0, hi = 1;
        if (hi - lo < 1e-12) {
            const double w = std::max(std::fabs(lo) * 0.1, 0.5);
            lo -= w, hi += w;
        }
        const double m = (hi - lo) * frac;
        lo -= m, hi += m;
    }
};

void frame(plstream& pls, const Range& x, const Range& y, const std::string& xlab, const std::string& ylab,
           const std::string& title, const char* xopt = "bcnst", const char* yopt = "bcnstv") {
    pls.wind(x.lo, x.hi, y.lo, y.hi);
    pls.col0(kGrey);
    pls.width(0.5);
    pls.box("g", 0, 0, "g", 0, 0);
    pls.col0(kBlack);
    pls.width(1);
    pls.box(xopt, 0, 0, yopt, 0, 0);
    pls.lab(pl_text(xlab).c_str(), pl_text(ylab).c_str(), pl_text(title).c_str());
}

struct LegendEntry {
    std::string text;
    int colour = kBlack;
    enum Kind { Line, Symbol, Box, None } kind = Line;
    int line_style = 1;
    std::string symbol;
};

// A legend outside the plot, on the right.
void legend(plstream& pls, const std::vector<LegendEntry>& entries) {
    if (entries.empty()) return;
    const std::size_t n = entries.size();
    std::vector<PLINT> opt(n), colours(n), styles(n), box_patterns(n, 0), sym_numbers(n, 1);
    std::vector<PLFLT> widths(n, 2.0), box_scales(n, 0.8), box_widths(n, 1.0), sym_scales(n, 1.0);
    std::vector<const char*> texts(n), symbols(n);
    std::vector<std::string> texts_owned(n);
    for (std::size_t i = 0; i < n; ++i) {
        const LegendEntry& e = entries[i];
        opt[i] = e.kind == LegendEntry::Line ? PL_LEGEND_LINE
                 : e.kind == LegendEntry::Symbol ? PL_LEGEND_SYMBOL
                 : e.kind == LegendEntry::Box ? PL_LEGEND_COLOR_BOX
                                              : PL_LEGEND_NONE;
        colours[i] = e.colour;
        styles[i] = e.line_style;
        texts_owned[i] = pl_text(e.text);
        texts[i] = texts_owned[i].c_str();
        symbols[i] = e.symbol.empty() ? "●" : e.symbol.c_str();
    }
    std::vector<PLINT> text_colours(n, kBlack);
    PLFLT w = 0, h = 0;
    pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE,
               0.02, 0.0, 0.06, 0, kBlack, 1, 0, 0, static_cast<PLINT>(n), opt.data(), 0.8, 0.75, 1.8, 0.0,
               text_colours.data(), texts.data(), colours.data(), box_patterns.data(), box_scales.data(), box_widths.data(),
               colours.data(), styles.data(), widths.data(), colours.data(), sym_scales.data(), sym_numbers.data(),
               symbols.data());
}

void xy_plot(const std::string& path, const XYPlot& p, bool points) {
    auto pls = open_svg(path, 900, 420);
    pls->vpor(0.08, 0.66, 0.13, 0.9);
    Range x, y;
    for (const Series& s : p.series) {
        for (double v : s.x) x.add(v);
        for (double v : s.y) y.add(v);
    }
    if (p.h_line) y.add(*p.h_line);
    x.pad(points ? 0.06 : 0.0);
    y.pad(0.06);
    frame(*pls, x, y, p.x_label, p.y_label, p.title);
    std::vector<LegendEntry> entries;
    for (std::size_t i = 0; i < p.series.size(); ++i) {
        const Series& s = p.series[i];
        const int c = series_colour(i);
        pls->col0(c);
        const PLINT n = static_cast<PLINT>(std::min(s.x.size(), s.y.size()));
        if (points) {
            const char* sym = kSymbols[i % kSymbolCount];
            pls->string(n, s.x.data(), s.y.data(), sym);
            entries.push_back({s.label, c, LegendEntry::Symbol, 1, sym});
        } else {
            pls->width(1.6);
            pls->line(n, s.x.data(), s.y.data());
            pls->width(1);
            entries.push_back({s.label, c, LegendEntry::Line, 1, ""});
        }
    }
    if (p.h_line) {
        pls->col0(kBlack);
        pls->lsty(2);
        pls->join(x.lo, *p.h_line, x.hi, *p.h_line);
        pls->lsty(1);
        entries.push_back({p.h_line_label, kBlack, LegendEntry::Line, 2, ""});
    }
    if (p.series.empty()) {
        pls->col0(kBlack);
        pls->ptex((x.lo + x.hi) / 2, (y.lo + y.hi) / 2, 1, 0, 0.5, "no data");
    }
    legend(*pls, entries);
}

}  // namespace

void plot_lines(const std::string& svg_path, const XYPlot& plot) { xy_plot(svg_path, plot, false); }
void plot_points(const std::string& svg_path, const XYPlot& plot) { xy_plot(svg_path, plot, true); }

BoxStats box_stats(std::string label, const std::vector<double>& s) {
    BoxStats b;
    b.label = std::move(label);
    b.n = s.size();
    if (s.empty()) return b;
    b.p05 = quantile(s, 0.05);
    b.q1 = quantile(s, 0.25);
    b.median = quantile(s, 0.5);
    b.q3 = quantile(s, 0.75);
    b.p95 = quantile(s, 0.95);
    b.max = *std::max_element(s.begin(), s.end());
    return b;
}

void plot_boxes(const std::string& path, const std::string& title, const std::string& x_label,
                const std::vector<BoxStats>& boxes) {
    // Horizontal boxes: configuration names ("rti start_perturbation=0.001") read on the left.
    const int n = std::max<int>(1, static_cast<int>(boxes.size()));
    auto pls = open_svg(path, 900, 130 + 42 * n);
    pls->vpor(0.27, 0.66, 0.2, 0.86);
    // Solve times span decades: a log axis ("l"; "f" labels 0.1, 1, 10 rather than 10^k).
    auto lg = [](double v) { return std::log10(std::max(v, 1e-6)); };
    Range x;
    for (const BoxStats& b : boxes)
        if (b.n) x.add(lg(b.p05)), x.add(lg(b.max));
    x.pad(0.05);
    Range y;
    y.lo = 0.4;
    y.hi = n + 0.6;
    pls->wind(x.lo, x.hi, y.lo, y.hi);
    pls->col0(kGrey);
    pls->width(0.5);
    pls->box("g", 0, 0, "", 0, 0);
    pls->col0(kBlack);
    pls->width(1);
    pls->box("bcfnstl", 0, 0, "bc", 0, 0);
    pls->lab(pl_text(x_label).c_str(), "", pl_text(title).c_str());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const BoxStats& b = boxes[i];
        const double yc = n - static_cast<double>(i), hh = 0.3;  // first box on top
        pls->col0(kBlack);
        pls->mtex("lv", 0.8, (yc - y.lo) / (y.hi - y.lo), 1.0, pl_text(b.label).c_str());
        if (!b.n) continue;
        const int c = series_colour(i);
        const PLFLT bx[] = {lg(b.q1), lg(b.q3), lg(b.q3), lg(b.q1)};
        const PLFLT by[] = {yc - hh, yc - hh, yc + hh, yc + hh};
        pls->col0(kLight);
        pls->fill(4, bx, by);
        pls->col0(c);
        pls->width(1.5);
        const PLFLT ox[] = {lg(b.q1), lg(b.q3), lg(b.q3), lg(b.q1), lg(b.q1)};
        const PLFLT oy[] = {yc - hh, yc - hh, yc + hh, yc + hh, yc - hh};
        pls->line(5, ox, oy);
        pls->width(3);
        pls->join(lg(b.median), yc - hh, lg(b.median), yc + hh);
        pls->width(1.2);
        pls->join(lg(b.q3), yc, lg(b.p95), yc);
        pls->join(lg(b.q1), yc, lg(b.p05), yc);
        pls->join(lg(b.p95), yc - hh / 2, lg(b.p95), yc + hh / 2);
        pls->join(lg(b.p05), yc - hh / 2, lg(b.p05), yc + hh / 2);
        const PLFLT mx[] = {lg(b.max)}, my[] = {yc};
        pls->string(1, mx, my, "×");
        pls->width(1);
    }
    legend(*pls, {{"box: 25th-75th percentile", kBlack, LegendEntry::None, 1, ""},
                  {"thick bar: median", kBlack, LegendEntry::Line, 1, ""},
                  {"whiskers: 5th and 95th", kBlack, LegendEntry::None, 1, ""},
                  {"cross: maximum", kBlack, LegendEntry::Symbol, 1, "×"}});
}

void plot_gantt(const std::string& path, const std::string& title, const std::vector<std::string>& lanes,
                const std::vector<GanttBar>& bars, double t_end, std::optional<double> marker,
                const std::string& marker_label) {
    const int n = std::max<int>(1, static_cast<int>(lanes.size()));
    auto pls = open_svg(path, 900, 120 + 34 * n);
    pls->vpor(0.11, 0.76, 0.22, 0.85);
    Range x, y;
    x.lo = 0;
    x.hi = t_end > 0 ? t_end : 1;
    y.lo = 0;
    y.hi = n;
    frame(*pls, x, y, "time (s)", "", title, "bcnst", "bc");
    // Lane k from the top: y in [n-1-k, n-k].
    for (int k = 0; k < n; ++k) {
        const double yc = n - k - 0.5;
        pls->col0(kBlack);
        pls->mtex("lv", 0.8, yc / n, 1.0, k < static_cast<int>(lanes.size()) ? pl_text(lanes[k]).c_str() : "");
    }
    pls->schr(0, 0.75);
    std::vector<LegendEntry> entries;  // the lanes are labelled: the legend says what bars and lines are
    for (const GanttBar& b : bars) {
        if (b.lane < 0 || b.lane >= n) continue;
        const double y0 = n - b.lane - 0.85, y1 = n - b.lane - 0.15;
        const double x1 = std::max(b.end, b.start + 1e-3);
        const PLFLT bx[] = {b.start, x1, x1, b.start};
        const PLFLT by[] = {y0, y0, y1, y1};
        pls->col0(series_colour(static_cast<std::size_t>(b.lane)));
        pls->fill(4, bx, by);
        pls->col0(0);
        const PLFLT ox[] = {b.start, x1, x1, b.start, b.start};
        const PLFLT oy[] = {y0, y0, y1, y1, y0};
        pls->line(5, ox, oy);
        pls->col0(kBlack);
        pls->ptex((b.start + x1) / 2, (y0 + y1) / 2 - 0.04, 1, 0, 0.5, pl_text(b.label).c_str());
    }
    pls->schr(0, 0.85);
    if (marker) {
        pls->col0(kBlack);
        pls->lsty(2);
        pls->width(1.5);
        pls->join(*marker, y.lo, *marker, y.hi);
        pls->lsty(1);
        pls->width(1);
        entries.push_back({marker_label, kBlack, LegendEntry::Line, 2, ""});
    }
    entries.push_back({"bar: a grasp", kBlack, LegendEntry::None, 1, ""});
    entries.push_back({"in it: the hold id", kBlack, LegendEntry::None, 1, ""});
    legend(*pls, entries);
}

}  // namespace climb::reports
