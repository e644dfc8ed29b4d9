// Text through FreeType with DejaVu Sans (Debian fonts-dejavu-core), blended into an image
// after the GL pass, at the final resolution (glyphs are anti-aliased by FreeType's own
// grey rasteriser; a deterministic integer blend). One Font per thread: FreeType's library
// object is not to be shared between threads.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/render/image.h"

namespace climb::render {

inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kDefaultBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

struct TextStyle {
    double px = 14;            // pixel size (em)
    Rgba color{0, 0, 0, 255};
    double align = 0.0;        // 0 left, 0.5 centre, 1 right of x
    double valign = 0.0;       // 0: y is the top of the line box, 0.5 its middle, 1 its bottom
    Rgba halo{255, 255, 255, 0};  // alpha > 0: a 1-2 px outline in this colour, for text over pictures
    bool bold = false;
};

class Font {
public:
    // Throws std::runtime_error naming the file when FreeType cannot open it.
    explicit Font(const std::string& regular = kDefaultFont, const std::string& bold = kDefaultBoldFont);
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    // Width in pixels of `text` (UTF-8) at `px`.
    double width(const std::string& text, double px, bool bold = false);
    // Height of one line at `px` (ascender - descender).
    double line_height(double px, bool bold = false);
    void draw(Image& img, double x, double y, const std::string& text, const TextStyle& style);

private:
    struct Glyph {
        int w = 0, h = 0, left = 0, top = 0;
        int advance = 0;  // 26.6 fixed point
        std::vector<std::uint8_t> coverage;
    };
    struct Impl;
    const Glyph& glyph(char32_t c, int px, bool bold);
    std::unique_ptr<Impl> impl_;
};

// UTF-8 to code points (bad bytes become U+FFFD).
std::u32string utf8_decode(const std::string& s);

}  // namespace climb::render
