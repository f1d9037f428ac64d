#include "tcva/worldgen/world_io.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/schema/errors.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::worldgen {

namespace {

constexpr int kFormat = 1;

// world.yaml: everything but the two grids
// world.yaml: the format version, the heightmap's quantisation and every
// field of WorldData but the two grids (heightmap.png, classes.png), visited
// once in WorldData's own members, so that saving and loading cannot drift
struct WorldFile {
  int format = kFormat;
  double base_min = 0, base_step = 0;
  WorldData data;

  template <class V>
  void visit(V& v) {
    v("format", format, "world file format version", schema::Spec().range(kFormat, kFormat));
    v("id", data.id, "world name", schema::Spec().required());
    v("seed", data.seed, "generator seed");
    v("generator", data.generator, "generator that made the world");
    v("grid", data.grid, "heightfield grid", schema::Spec().required());
    v("base_min", base_min, "height of heightmap value 0 [m]");
    v("base_step", base_step, "height of one heightmap step [m]", schema::Spec().min(0));
    v("roughness_seed", data.roughness_seed, "seed of the micro-roughness field");
    v("classes", data.classes, "terrain classes in id order", schema::Spec().required());
    v("spawn", data.spawn, "start region");
    v("bounds", data.bounds, "drivable region");
    v("goal", data.goal, "optional goal");
    v("obstacles", data.obstacles, "colliding objects");
    v("scenery", data.scenery, "non-colliding objects");
    v("palette", data.palette, "colours of objects and sky");
  }
};

[[noreturn]] void bad(const std::string& file, const std::string& what) {
  throw schema::ConfigError(file, 0, 0, "", what);
}

// grid field -> image with row 0 = north
template <class T>
cv::Mat to_image(const Grid& g, const std::vector<T>& v, int type) {
  cv::Mat m(g.ny, g.nx, type);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) m.at<T>(g.ny - 1 - j, i) = v[g.index(i, j)];
  return m;
}

// a failed write (a full disk) is an Error naming the path and the reason
void write_png(const std::string& path, const cv::Mat& m) {
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", m, png)) throw std::runtime_error("cannot encode " + path);
  files::write_atomic(path, std::string(png.begin(), png.end()));
}

void write_text(const std::string& path, const std::string& text) { files::write_atomic(path, text); }

cv::Vec3b class_colour(int k) {
  static const cv::Vec3b palette[] = {{96, 176, 96},  {60, 120, 200}, {200, 200, 210}, {70, 70, 160},
                                      {180, 120, 60}, {150, 60, 150}, {40, 170, 190},  {120, 120, 120}};
  return palette[k % 8];
}

}  // namespace

PreviewFrame preview_frame(const World& world, int max_px) {
  const Grid& g = world.grid();
  double scale = std::min(1.0, static_cast<double>(max_px) / std::max(g.nx, g.ny));
  PreviewFrame f;
  f.width = std::max(1, static_cast<int>(std::lround(g.nx * scale)));
  f.height = std::max(1, static_cast<int>(std::lround(g.ny * scale)));
  f.metres_per_px = g.width() / std::max(1, f.width - 1);
  f.x0 = g.x0;
  f.y_max = g.y_max();
  return f;
}

cv::Mat preview_image(const World& world, int max_px) {
  const Grid& g = world.grid();
  const PreviewFrame f = preview_frame(world, max_px);
  const int W = f.width, H = f.height;
  const double mpp = f.metres_per_px;
  cv::Mat img(H, W, CV_8UC3);
  auto to_px = [&](double x, double y) {
    auto p = f.pixel(x, y);
    return cv::Point(static_cast<int>(std::lround(p[0])), static_cast<int>(std::lround(p[1])));
  };
  // classes with a hill shade (light from the north-west)
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      double x = g.x0 + c * mpp, y = g.y_max() - r * mpp;
      double n[3];
      world.normal_at(x, y, n);
      double shade = 0.65 + 0.35 * std::max(0.0, (-0.5 * n[0] + 0.5 * n[1] + 0.7 * n[2]) / 0.995);
      cv::Vec3b col = class_colour(world.class_at(x, y));
      for (int ch = 0; ch < 3; ++ch) col[ch] = cv::saturate_cast<uchar>(col[ch] * shade);
      img.at<cv::Vec3b>(r, c) = col;
    }
  auto px = [&](double metres) { return std::max(1, static_cast<int>(std::lround(metres / mpp))); };
  for (const auto& s : world.scenery()) {
    cv::Scalar col = s.kind == SceneryKind::canopy ? cv::Scalar(30, 90, 30) : s.kind == SceneryKind::foliage ? cv::Scalar(60, 200, 60)
                                                                                         : cv::Scalar(40, 80, 140);
    cv::ellipse(img, to_px(s.x, s.y), cv::Size(px(s.rx), px(s.ry)), 0, 0, 360, col, 1, cv::LINE_AA);
  }
  for (const auto& o : world.obstacles()) {
    if (o.kind == ObstacleKind::tree) {
      if (o.canopy_radius > 0) cv::circle(img, to_px(o.x, o.y), px(o.canopy_radius), cv::Scalar(20, 110, 20), 1, cv::LINE_AA);
      cv::circle(img, to_px(o.x, o.y), std::max(2, px(o.radius)), cv::Scalar(20, 50, 90), cv::FILLED, cv::LINE_AA);
    } else {
      cv::circle(img, to_px(o.x, o.y), std::max(2, px(o.radius)), cv::Scalar(130, 130, 130), cv::FILLED, cv::LINE_AA);
    }
  }
  const Bounds& b = world.data().bounds;
  cv::rectangle(img, to_px(b.x_min, b.y_max), to_px(b.x_max, b.y_min), cv::Scalar(255, 255, 255), 1);
  const SpawnRegion& s = world.data().spawn;
  if (s.shape == SpawnShape::ring) {
    cv::circle(img, to_px(s.cx, s.cy), px(s.r_min), cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
    cv::circle(img, to_px(s.cx, s.cy), px(s.r_max), cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
  } else {
    cv::rectangle(img, to_px(s.cx - s.half_x, s.cy + s.half_y), to_px(s.cx + s.half_x, s.cy - s.half_y),
                  cv::Scalar(0, 220, 255), 1);
  }
  if (world.data().goal) {
    const Goal& goal = *world.data().goal;
    cv::circle(img, to_px(goal.x, goal.y), px(goal.radius), cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
  }
  // legend: one swatch per class
  for (std::size_t k = 0; k < world.classes().size(); ++k) {
    cv::Point p(8, 14 + 16 * static_cast<int>(k));
    cv::rectangle(img, p + cv::Point(0, -9), p + cv::Point(10, 1), cv::Scalar(class_colour(static_cast<int>(k))), cv::FILLED);
    cv::putText(img, world.classes()[k].name, p + cv::Point(14, 0), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return img;
}

void write_preview(const World& world, const std::string& png_path, int max_px) { write_png(png_path, preview_image(world, max_px)); }

void save_world(const World& world, const std::string& dir) {
  const WorldData& d = world.data();
  const Grid& g = d.grid;
  fs::path target(dir);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  fs::path tmp = target;
  tmp += ".tmp-" + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);

  // the files aside; a failed write (a full disk) leaves no half folder behind
  try {
    // the grids go to PNGs, not into world.yaml
    WorldFile f{kFormat, world.base_min(), world.base_step(), d};
    f.data.base_heights.clear();
    f.data.class_map.clear();
    write_text((tmp / "world.yaml").string(), schema::to_yaml_string(f));

    std::vector<std::uint16_t> q(g.size());
    for (std::size_t k = 0; k < g.size(); ++k)
      q[k] = world.base_step() > 0
                 ? static_cast<std::uint16_t>(std::lround((d.base_heights[k] - world.base_min()) / world.base_step()))
                 : 0;
    write_png((tmp / "heightmap.png").string(), to_image(g, q, CV_16UC1));
    write_png((tmp / "classes.png").string(), to_image(g, d.class_map, CV_8UC1));
    write_preview(world, (tmp / "preview.png").string());
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }

  // swap into place: the old folder survives until the new one is complete
  fs::path old = target;
  old += ".old-" + std::to_string(::getpid());
  bool had_old = fs::exists(target);
  if (had_old) fs::rename(target, old);
  fs::rename(tmp, target);
  if (had_old) fs::remove_all(old);
}

World load_world(const std::string& dir) {
  fs::path root(dir);
  fs::path yaml = root / "world.yaml";
  if (!fs::is_directory(root)) bad(dir, "not a world folder (no such directory)");
  if (!fs::exists(yaml)) bad(yaml.string(), "missing: a world folder needs world.yaml, heightmap.png and classes.png");
  WorldFile f = schema::load_file<WorldFile>(yaml.string());
  WorldData& d = f.data;
  const Grid& g = d.grid;

  auto read_grid_png = [&](const char* name, int depth) {
    fs::path p = root / name;
    if (!fs::exists(p)) bad(p.string(), "missing");
    cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    if (m.empty()) bad(p.string(), "not a readable PNG");
    if (m.channels() != 1 || m.depth() != depth)
      bad(p.string(), std::string("expected a single-channel ") + (depth == CV_16U ? "16" : "8") + "-bit image");
    if (m.cols != g.nx || m.rows != g.ny)
      bad(p.string(), "image is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + " but world.yaml's grid is " +
                          std::to_string(g.nx) + "x" + std::to_string(g.ny));
    return m;
  };
  cv::Mat hm = read_grid_png("heightmap.png", CV_16U);
  cv::Mat cm = read_grid_png("classes.png", CV_8U);

  // the grids from the PNGs, row 0 north
  d.base_heights.resize(g.size());
  d.class_map.resize(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      d.base_heights[g.index(i, j)] = static_cast<float>(f.base_min + hm.at<std::uint16_t>(g.ny - 1 - j, i) * f.base_step);
      std::uint8_t c = cm.at<std::uint8_t>(g.ny - 1 - j, i);
      if (c >= d.classes.size())
        bad((root / "classes.png").string(), "pixel (" + std::to_string(i) + ", " + std::to_string(g.ny - 1 - j) +
                                                 ") has class id " + std::to_string(c) + " but world.yaml defines " +
                                                 std::to_string(d.classes.size()) + " classes");
      d.class_map[g.index(i, j)] = c;
    }
  try {
    return World(std::move(d));
  } catch (const Error& e) {
    bad(yaml.string(), e.what());
  }
}

}  // namespace tcva::worldgen
