// Helpers of the reports tests: results folders made by the built `climb` binary,
// CSV edits (degraded copies), and an HTML check with libxml2's HTML parser.
#pragma once

#include <gtest/gtest.h>
#include <libxml/HTMLparser.h>
#include <libxml/tree.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "reports/results_folder.h"

namespace reports_test {

namespace fs = std::filesystem;

inline const std::string kClimb = CLIMB_BINARY;
inline const std::string kSource = CLIMB_SOURCE_DIR;

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

// This process's folder of scratch folders.
inline fs::path scratch_root() {
    return fs::temp_directory_path() / ("climb_reports_test_" + std::to_string(::getpid()));
}

// A fresh folder under the temp dir, per process.
inline std::string scratch(const std::string& name) {
    const fs::path p = scratch_root() / name;
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

// The scratch folders go when every test of the process passed (kept to look at otherwise).
class RemoveScratchWhenPassed : public ::testing::Environment {
public:
    void TearDown() override {
        std::error_code ec;
        if (::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(scratch_root(), ec);
    }
};
inline const auto* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratchWhenPassed);

inline int run_binary(const std::string& args, const std::string& log_dir) {
    const std::string cmd = quote(kClimb) + " " + args + " >" + quote(log_dir + "/.stdout") + " 2>" +
                            quote(log_dir + "/.stderr") + " </dev/null";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string wall(const std::string& name) { return kSource + "/walls/" + name + ".yaml"; }

// A results folder from a sweep file's text (paths in it absolute), made once per name
// and process: `climb sweep` with the given flags.
inline std::string make_sweep(const std::string& name, const std::string& sweep_text, const std::string& flags) {
    static std::map<std::string, std::string> made;
    if (const auto it = made.find(name); it != made.end()) return it->second;
    const std::string dir = scratch(name);
    std::ofstream(dir + "/sweep.yaml") << sweep_text;
    const std::string out = dir + "/results";
    const int code = run_binary("sweep " + quote(dir + "/sweep.yaml") + " --out " + quote(out) + " -j 2 " + flags, dir);
    EXPECT_EQ(code, 0) << slurp(dir + "/.stderr");
    made[name] = out;
    return out;
}

// Three walls, two solvers, dt_ctrl 0.05: six quick climbs, with traces.
inline std::string small_sweep() {
    return make_sweep("small",
                      "name: small\nwalls: [" + wall("grid") + ", " + wall("random60") + ", " + wall("ladder") +
                          "]\nsolvers: [rti, sqp]\nparameters: {dt_ctrl: 0.05}\n",
                      "--trace");
}

inline std::string copy_folder(const std::string& from, const std::string& name) {
    const std::string to = scratch(name) + "/results";
    fs::copy(from, to, fs::copy_options::recursive);
    return to;
}

using Rows = std::vector<std::vector<std::string>>;

inline void write_csv(const std::string& path, const Rows& rows) {
    std::ofstream out(path, std::ios::binary);
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            std::string f = row[i];
            if (f.find_first_of(",\"\n") != std::string::npos) {
                std::string q = "\"";
                for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
                f = q + "\"";
            }
            out << (i ? "," : "") << f;
        }
        out << "\n";
    }
}

// Edits a CSV in place: `edit(row, column index by name)` on every data row.
inline void edit_csv(const std::string& path,
                     const std::function<void(std::vector<std::string>&, const std::map<std::string, std::size_t>&)>& edit) {
    Rows rows = climb::reports::read_csv_rows(path);
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < rows[0].size(); ++i) col[rows[0][i]] = i;
    for (std::size_t r = 1; r < rows.size(); ++r) edit(rows[r], col);
    write_csv(path, rows);
}

struct HtmlCheck {
    std::vector<std::string> errors;  // parser errors (unknown HTML5 tags aside)
    std::vector<std::string> images;  // img src
    std::vector<std::string> links;   // a href
    std::set<std::string> ids;
};

// Parses with libxml2's HTML parser and collects what it found. libxml2 2.9 knows
// HTML 4 only, so "tag invalid" for figure/figcaption/mark is not an error here;
// mismatched or unclosed tags are.
inline HtmlCheck check_html(const std::string& path) {
    HtmlCheck out;
    const std::string text = slurp(path);
    htmlParserCtxtPtr ctxt = htmlNewParserCtxt();
    xmlSetStructuredErrorFunc(&out, [](void* data, xmlErrorPtr e) {
        if (e->code == XML_HTML_UNKNOWN_TAG) return;
        static_cast<HtmlCheck*>(data)->errors.push_back(std::to_string(e->line) + ": " + (e->message ? e->message : "?"));
    });
    htmlDocPtr doc = htmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), path.c_str(), "utf-8",
                                        HTML_PARSE_NONET);
    xmlSetStructuredErrorFunc(nullptr, nullptr);
    if (!doc) {
        out.errors.push_back("does not parse");
        htmlFreeParserCtxt(ctxt);
        return out;
    }
    std::function<void(xmlNodePtr)> walk = [&](xmlNodePtr n) {
        for (; n; n = n->next) {
            if (n->type == XML_ELEMENT_NODE) {
                auto attr = [&](const char* name) {
                    xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
                    std::string s = v ? reinterpret_cast<const char*>(v) : "";
                    xmlFree(v);
                    return s;
                };
                const std::string tag = reinterpret_cast<const char*>(n->name);
                if (tag == "img") out.images.push_back(attr("src"));
                if (tag == "a") out.links.push_back(attr("href"));
                if (!attr("id").empty()) out.ids.insert(attr("id"));
            }
            walk(n->children);
        }
    };
    walk(xmlDocGetRootElement(doc));
    xmlFreeDoc(doc);
    htmlFreeParserCtxt(ctxt);
    return out;
}

// Every image and local link of an HTML file exists (files beside it, #anchors in it).
inline void expect_html_sound(const std::string& html_path) {
    const HtmlCheck h = check_html(html_path);
    EXPECT_TRUE(h.errors.empty()) << html_path << ": " << (h.errors.empty() ? "" : h.errors.front());
    const fs::path base = fs::path(html_path).parent_path();
    for (const std::string& src : h.images) EXPECT_TRUE(fs::exists(base / src)) << "missing image " << src;
    for (const std::string& href : h.links) {
        if (href.empty() || href.rfind("http", 0) == 0) continue;
        if (href[0] == '#') EXPECT_TRUE(h.ids.count(href.substr(1))) << "no anchor " << href;
        else EXPECT_TRUE(fs::exists(base / href)) << "missing link target " << href;
    }
}

}  // namespace reports_test
