#include "cli/render/gif_writer.h"

#include <gif_lib.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace climb::render {
namespace {

constexpr int kR = 6, kG = 7, kB = 6;  // green gets the extra level: the eye is most sensitive to it

int level(int v, int n) { return (v * (n - 1) + 127) / 255; }

std::runtime_error gif_error(const std::string& what, int code) {
    const char* msg = GifErrorString(code);
    return std::runtime_error(what + ": " + (msg ? msg : "giflib error"));
}

}  // namespace

int gif_palette_index(Rgba c) { return (level(c.r, kR) * kG + level(c.g, kG)) * kB + level(c.b, kB); }

GifWriter::GifWriter(const std::string& path, int width, int height)
    : path_(path), tmp_(path + ".tmp"), width_(width), height_(height) {
    int err = 0;
    GifFileType* gif = EGifOpenFileName(tmp_.c_str(), false, &err);
    if (!gif) throw gif_error(tmp_, err);
    gif_ = gif;
    GifColorType colors[256] = {};
    for (int r = 0; r < kR; ++r)
        for (int g = 0; g < kG; ++g)
            for (int b = 0; b < kB; ++b) {
                GifColorType& c = colors[(r * kG + g) * kB + b];
                c.Red = static_cast<GifByteType>(r * 255 / (kR - 1));
                c.Green = static_cast<GifByteType>(g * 255 / (kG - 1));
                c.Blue = static_cast<GifByteType>(b * 255 / (kB - 1));
            }
    ColorMapObject* map = GifMakeMapObject(256, colors);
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
        for (int x = 0; x < width_; ++x) line[x] = static_cast<GifPixelType>(gif_palette_index(frame.at(x, y)));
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
