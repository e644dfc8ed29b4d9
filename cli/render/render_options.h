// What a render makes and how big: one options struct for the overview, the frames and
// the GIF (climb render's flags; the sweep's --images uses the defaults).
#pragma once

#include <string>

namespace climb::render {

struct RenderOptions {
    // Overview size in pixels before `scale`; the PNG is round(width*scale) x round(height*scale).
    int width = 1200;
    int height = 900;
    // Frames (and the GIF) before `scale`.
    int frame_width = 640;
    int frame_height = 480;
    // Multiplies sizes and every line width and font size (2 = the same picture, twice as sharp).
    double scale = 1.0;
    // Anti-aliasing: GL draws at supersample x the size, box-filtered down (deterministic;
    // OSMesa's multisampling is not dependable). 1 = none.
    int supersample = 2;
    int frame_supersample = 2;
    // Seconds of climb between frames; <= 0: no frames and no GIF.
    double frame_interval = 2.5;
    bool frames = true;  // images/<run_id>/frame_NNNN.png
    bool gif = true;     // images/<run_id>.gif (built from the same frames)
    // The GIF plays this many times faster than the climb.
    double gif_speedup = 5.0;
    // Draw the potential field W (heat map and contours); off gives a flat background
    // (the pixel tests use it).
    bool field = true;
    // Where the robot files are (for the links' parents); empty: the source tree's
    // codegen/robots. A robot not found there is drawn as joint dots.
    std::string robots_dir;
};

}  // namespace climb::render
