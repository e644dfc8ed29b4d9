#include "cli/render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace climb::render {

struct Font::Impl {
    FT_Library lib = nullptr;
    FT_Face face[2] = {nullptr, nullptr};
    std::map<std::tuple<char32_t, int, bool>, Glyph> cache;
};

std::u32string utf8_decode(const std::string& s) {
    std::u32string out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
        if (n < 0 || i + n >= s.size() + (n == 0 ? 1 : 0)) {
            out += U'\uFFFD';
            ++i;
            continue;
        }
        char32_t cp = n == 0 ? c : (c & (0x3F >> n));
        for (int k = 1; k <= n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        out += cp;
        i += n + 1;
    }
    return out;
}

Font::Font(const std::string& regular, const std::string& bold) : impl_(std::make_unique<Impl>()) {
    if (FT_Init_FreeType(&impl_->lib)) throw std::runtime_error("FreeType: cannot initialise");
    const std::string paths[2] = {regular, bold};
    for (int i = 0; i < 2; ++i) {
        if (FT_New_Face(impl_->lib, paths[i].c_str(), 0, &impl_->face[i])) {
            impl_->face[i] = nullptr;
            FT_Done_FreeType(impl_->lib);
            throw std::runtime_error("FreeType: cannot open the font " + paths[i] +
                                     " (Debian package fonts-dejavu-core)");
        }
    }
}

Font::~Font() {
    for (FT_Face f : impl_->face)
        if (f) FT_Done_Face(f);
    FT_Done_FreeType(impl_->lib);
}

const Font::Glyph& Font::glyph(char32_t c, int px, bool bold) {
    const auto key = std::make_tuple(c, px, bold);
    auto it = impl_->cache.find(key);
    if (it != impl_->cache.end()) return it->second;
    FT_Face face = impl_->face[bold ? 1 : 0];
    Glyph g;
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
    if (FT_Load_Char(face, c, FT_LOAD_RENDER) == 0) {
        const FT_Bitmap& bm = face->glyph->bitmap;
        g.w = static_cast<int>(bm.width);
        g.h = static_cast<int>(bm.rows);
        g.left = face->glyph->bitmap_left;
        g.top = face->glyph->bitmap_top;
        g.advance = static_cast<int>(face->glyph->advance.x);
        g.coverage.resize(static_cast<std::size_t>(g.w) * g.h);
        for (int y = 0; y < g.h; ++y)
            for (int x = 0; x < g.w; ++x) g.coverage[static_cast<std::size_t>(y) * g.w + x] = bm.buffer[y * bm.pitch + x];
    }
    return impl_->cache.emplace(key, std::move(g)).first->second;
}

double Font::width(const std::string& text, double px, bool bold) {
    long adv = 0;
    for (char32_t c : utf8_decode(text)) adv += glyph(c, static_cast<int>(std::lround(px)), bold).advance;
    return adv / 64.0;
}

double Font::line_height(double px, bool bold) {
    FT_Face face = impl_->face[bold ? 1 : 0];
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::lround(px)));
    return (face->size->metrics.ascender - face->size->metrics.descender) / 64.0;
}

void Font::draw(Image& img, double x, double y, const std::string& text, const TextStyle& st) {
    const int px = std::max(1, static_cast<int>(std::lround(st.px)));
    FT_Face face = impl_->face[st.bold ? 1 : 0];
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
    const double asc = face->size->metrics.ascender / 64.0;
    const double lh = (face->size->metrics.ascender - face->size->metrics.descender) / 64.0;
    const double w = width(text, px, st.bold);
    // Whole pixels: glyph bitmaps land exactly, and the result does not depend on rounding modes.
    const int ox = static_cast<int>(std::lround(x - st.align * w));
    const int baseline = static_cast<int>(std::lround(y - st.valign * lh + asc));
    const int pad = st.halo.a ? 2 : 0;
    const int mw = static_cast<int>(std::ceil(w)) + 2 * pad + 4, mh = static_cast<int>(std::ceil(lh)) + 2 * pad + 4;
    const int mx0 = ox - pad - 2, my0 = baseline - static_cast<int>(std::ceil(asc)) - pad - 2;
    // The whole string's coverage first, so the halo is one outline, not one per glyph.
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(mw) * mh, 0);
    long pen = 0;
    for (char32_t c : utf8_decode(text)) {
        const Glyph& g = glyph(c, px, st.bold);
        const int gx = ox + static_cast<int>(pen >> 6) + g.left - mx0, gy = baseline - g.top - my0;
        for (int yy = 0; yy < g.h; ++yy) {
            for (int xx = 0; xx < g.w; ++xx) {
                const int mxp = gx + xx, myp = gy + yy;
                if (mxp < 0 || myp < 0 || mxp >= mw || myp >= mh) continue;
                std::uint8_t& m = mask[static_cast<std::size_t>(myp) * mw + mxp];
                m = std::max(m, g.coverage[static_cast<std::size_t>(yy) * g.w + xx]);
            }
        }
        pen += g.advance;
    }
    if (st.halo.a) {
        // Dilation by a disc of radius ~1.5 px.
        for (int yy = 0; yy < mh; ++yy) {
            for (int xx = 0; xx < mw; ++xx) {
                int best = 0;
                for (int dy = -2; dy <= 2; ++dy) {
                    for (int dx = -2; dx <= 2; ++dx) {
                        if (dx * dx + dy * dy > 5) continue;
                        const int sx = xx + dx, sy = yy + dy;
                        if (sx < 0 || sy < 0 || sx >= mw || sy >= mh) continue;
                        best = std::max<int>(best, mask[static_cast<std::size_t>(sy) * mw + sx]);
                    }
                }
                if (best) img.blend(mx0 + xx, my0 + yy, st.halo, best / 255.0);
            }
        }
    }
    for (int yy = 0; yy < mh; ++yy)
        for (int xx = 0; xx < mw; ++xx) {
            const std::uint8_t m = mask[static_cast<std::size_t>(yy) * mw + xx];
            if (m) img.blend(mx0 + xx, my0 + yy, st.color, m / 255.0);
        }
}

}  // namespace climb::render
