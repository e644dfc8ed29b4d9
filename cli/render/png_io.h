// PNG files through libpng: RGB, tEXt chunks (run id, wall, solver, parameters), and no
// tIME chunk, so the same image gives the same bytes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cli/render/image.h"

namespace climb::render {

using TextChunks = std::vector<std::pair<std::string, std::string>>;  // key (1-79 Latin-1 chars), text

// Writes to a temporary file next to `path` and renames it, so a reader never sees half
// a PNG. Throws std::runtime_error naming the file.
void write_png(const std::string& path, const Image& img, const TextChunks& text, int zlib_level = 6);

// For tests and tools: the image (RGBA) and its text chunks.
Image read_png(const std::string& path, TextChunks* text = nullptr);

}  // namespace climb::render
