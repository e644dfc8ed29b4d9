// Animated GIF through giflib: one palette for all frames, made by giflib's own median-cut
// quantiser (GifQuantizeBuffer) from a picture with the same colours (the run's overview),
// each pixel mapped to its nearest palette colour; the NETSCAPE2.0 loop extension; a delay
// per frame. Deterministic: the same pictures give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/render/image.h"

namespace climb::render {

class GifWriter {
public:
    // Throws std::runtime_error naming the file. The file appears under `path` on close().
    GifWriter(const std::string& path, int width, int height, const Image& palette_source);
    ~GifWriter();  // closes if not closed (and then forgets errors)
    GifWriter(const GifWriter&) = delete;
    GifWriter& operator=(const GifWriter&) = delete;

    // `delay_cs`: how long the frame shows, in hundredths of a second. Size must match.
    void add(const Image& frame, int delay_cs);
    void close();

private:
    int index(Rgba c);
    void* gif_ = nullptr;  // GifFileType*, kept out of the header
    std::string path_, tmp_;
    int width_, height_;
    std::vector<std::uint8_t> palette_;  // r, g, b per entry
    std::vector<std::int16_t> nearest_;  // 6 bits per channel -> palette index, -1 not yet known
};

}  // namespace climb::render
