#include "cli/render/gif_writer.h"

#include <gif_lib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace climb::render {
namespace {

// style.h's key colours (limbs, goal, failure, text, white), kept exact in every palette.
const unsigned kKeep[] = {0x0072b2, 0xd55e00, 0x009e73, 0xcc79a7, 0x1b7a3a, 0xb3261e, 0x202020, 0xffffff};

// giflib's median cut (GifQuantizeBuffer, quantize.c) sorts with a comparator that
// reads a file-static axis: two palettes made at once on two render threads mix up
// their sorts, and the same run's GIF came out differently in parallel
// (Render.ParallelRendersMatchSerialOnes, about one run in ten). One at a time.
std::mutex& quantize_mutex() {
    static std::mutex m;
    return m;
}

std::runtime_error gif_error(const std::string& what, int code) {
    const char* msg = GifErrorString(code);
    return std::runtime_error(what + ": " + (msg ? msg : "giflib error"));
}

}  // namespace

GifWriter::GifWriter(const std::string& path, int width, int height, const Image& src)
    : path_(path), tmp_(path + ".tmp"), width_(width), height_(height), nearest_(1 << 18, -1) {
    // The palette: every other pixel of the source is plenty for median cut, at a quarter the cost.
    const int sw = std::max(1, src.width / 2), sh = std::max(1, src.height / 2);
    std::vector<GifByteType> r(static_cast<std::size_t>(sw) * sh), g(r.size()), b(r.size()), out(r.size());
    for (int y = 0; y < sh; ++y)
        for (int x = 0; x < sw; ++x) {
            const Rgba c = src.width ? src.at(std::min(src.width - 1, 2 * x), std::min(src.height - 1, 2 * y)) : Rgba{};
            const std::size_t i = static_cast<std::size_t>(y) * sw + x;
            r[i] = c.r;
            g[i] = c.g;
            b[i] = c.b;
        }
    GifColorType colors[256] = {};
    // 248 from the picture, and the picture's key colours exactly (a frame may show some that
    // the overview has few pixels of, e.g. the red time cursor).
    int ncolors = 256 - static_cast<int>(sizeof kKeep / sizeof kKeep[0]);
    int quantized;
    {
        const std::lock_guard<std::mutex> lock(quantize_mutex());
        quantized = GifQuantizeBuffer(sw, sh, &ncolors, r.data(), g.data(), b.data(), out.data(), colors);
    }
    if (quantized != GIF_OK)
        throw std::runtime_error(path + ": giflib could not make a palette");
    for (unsigned hex : kKeep) colors[ncolors++] = {static_cast<GifByteType>(hex >> 16), static_cast<GifByteType>(hex >> 8), static_cast<GifByteType>(hex)};
    for (int i = 0; i < ncolors; ++i) palette_.insert(palette_.end(), {colors[i].Red, colors[i].Green, colors[i].Blue});

    int err = 0;
    GifFileType* gif = EGifOpenFileName(tmp_.c_str(), false, &err);
    if (!gif) throw gif_error(tmp_, err);
    gif_ = gif;
    ColorMapObject* map = GifMakeMapObject(256, colors);  // a power of two; unused entries stay black
    EGifSetGifVersion(gif, true);  // GIF89a: extensions (delay, loop)
    const int rc = EGifPutScreenDesc(gif, width, height, 8, 0, map);
    GifFreeMapObject(map);
    if (rc != GIF_OK) throw gif_error(tmp_, gif->Error);
    // Loop forever: application extension NETSCAPE2.0, sub-block {1, count lo, count hi}.
    const GifByteType loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
        EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") != GIF_OK || EGifPutExtensionBlock(gif, 3, loop) != GIF_OK ||
        EGifPutExtensionTrailer(gif) != GIF_OK)
        throw gif_error(tmp_, gif->Error);
}

int GifWriter::index(Rgba c) {
    const int key = ((c.r >> 2) << 12) | ((c.g >> 2) << 6) | (c.b >> 2);
    std::int16_t& slot = nearest_[key];
    if (slot < 0) {
        // Nearest to the cell's centre, so the answer does not depend on which colour came first.
        const int cr = (c.r & ~3) | 2, cg = (c.g & ~3) | 2, cb = (c.b & ~3) | 2;
        int best = 0;
        long best_d = -1;
        for (std::size_t i = 0; i < palette_.size() / 3; ++i) {
            const long dr = cr - palette_[3 * i], dg = cg - palette_[3 * i + 1], db = cb - palette_[3 * i + 2];
            const long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;  // the eye weighs green most
            if (best_d < 0 || d < best_d) {
                best_d = d;
                best = static_cast<int>(i);
            }
        }
        slot = static_cast<std::int16_t>(best);
    }
    return slot;
}
GifWriter::~GifWriter() {
    if (gif_) {
        int err = 0;
        EGifCloseFile(static_cast<GifFileType*>(gif_), &err);
        std::remove(tmp_.c_str());
    }
}

void GifWriter::add(const Image& frame, int delay_cs) {
    auto* gif = static_cast<GifFileType*>(gif_);
    if (!gif) throw std::runtime_error(path_ + ": already closed");
    if (frame.width != width_ || frame.height != height_) throw std::runtime_error(path_ + ": frame size differs");
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSAL_UNSPECIFIED;
    gcb.DelayTime = delay_cs;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    const size_t n = EGifGCBToExtension(&gcb, ext);
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) != GIF_OK ||
        EGifPutImageDesc(gif, 0, 0, width_, height_, false, nullptr) != GIF_OK)
        throw gif_error(path_, gif->Error);
    std::vector<GifPixelType> line(static_cast<std::size_t>(width_));
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) line[x] = static_cast<GifPixelType>(index(frame.at(x, y)));
        if (EGifPutLine(gif, line.data(), width_) != GIF_OK) throw gif_error(path_, gif->Error);
    }
}

void GifWriter::close() {
    auto* gif = static_cast<GifFileType*>(gif_);
    if (!gif) return;
    gif_ = nullptr;
    int err = 0;
    if (EGifCloseFile(gif, &err) != GIF_OK) {
        std::remove(tmp_.c_str());
        throw gif_error(path_, err);
    }
    std::error_code ec;
    // giflib creates its file owner-only (0600); images are for everyone, like the PNGs.
    namespace fs = std::filesystem;
    fs::permissions(tmp_, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read, ec);
    std::filesystem::rename(tmp_, path_, ec);
    if (ec) throw std::runtime_error(path_ + ": " + ec.message());
}

}  // namespace climb::render
