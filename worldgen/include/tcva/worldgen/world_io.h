#pragma once
// world folders: what `tcva worldgen` writes and every later stage reads.
//
//   DIR/world.yaml     metadata, grid, terrain classes, obstacles, scenery, spawn, goal
//   DIR/heightmap.png  16-bit grey base heights: h = base_min + value * base_step
//   DIR/classes.png    8-bit grey class ids
//   DIR/preview.png    top-down picture for people (classes, hill shade, objects)
//
// Image row 0 is the north edge (largest y); column 0 the west edge (x0).
// Saving writes to a temporary folder and renames it into place, so a crash
// never leaves a half-written world. Loading validates and throws
// schema::ConfigError naming the file and what is wrong.
#include <opencv2/core.hpp>

#include <array>
#include <string>

#include "tcva/worldgen/world.h"

namespace tcva::worldgen {

void save_world(const World& world, const std::string& dir);
World load_world(const std::string& dir);

// where the world lies in its preview picture (row 0 north, column 0 west)
struct PreviewFrame {
  int width = 0, height = 0;
  double metres_per_px = 1, x0 = 0, y_max = 0;
  // continuous pixel coordinates (column, row) of a world point
  std::array<double, 2> pixel(double x, double y) const { return {(x - x0) / metres_per_px, (y_max - y) / metres_per_px}; }
};
PreviewFrame preview_frame(const World& world, int max_px = 1024);

// top-down BGR picture of the world, about `max_px` on its longer side:
// classes with a hill shade, objects, bounds, spawn region, goal, legend
cv::Mat preview_image(const World& world, int max_px = 1024);
void write_preview(const World& world, const std::string& png_path, int max_px = 1024);

}  // namespace tcva::worldgen
