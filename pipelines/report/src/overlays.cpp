#include "tcva/pipelines/report/overlays.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tcva/base/error.h"
#include "tcva/pipelines/loop/images.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

constexpr int kScale = 4;

// one sample's overlay, kScale times the image size
cv::Mat draw_overlay(const learn::AttentionMap& m) {
  cv::Mat rgb(m.height, m.width, CV_8UC3, const_cast<std::uint8_t*>(m.image.data()));
  cv::Mat img;
  cv::cvtColor(rgb, img, cv::COLOR_RGB2BGR);
  cv::resize(img, img, cv::Size(), kScale, kScale, cv::INTER_NEAREST);
  if (!m.mask_sum.empty()) {
    // mask: feature cell (i, j) is centred on pixel (origin + j cell, origin + i cell); bilinear up to the image
    cv::Mat mask(m.grid_h, m.grid_w, CV_32F, const_cast<float*>(m.mask_sum.data()));
    double lo, hi;
    cv::minMaxLoc(mask, &lo, &hi);
    cv::Mat map_x(img.size(), CV_32F), map_y(img.size(), CV_32F);
    for (int r = 0; r < img.rows; ++r)
      for (int c = 0; c < img.cols; ++c) {
        map_x.at<float>(r, c) = static_cast<float>(((c + 0.5) / kScale - m.origin_px) / m.cell_px);
        map_y.at<float>(r, c) = static_cast<float>(((r + 0.5) / kScale - m.origin_px) / m.cell_px);
      }
    cv::Mat up;
    cv::remap(mask / std::max(hi, 1e-9), up, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    for (int r = 0; r < img.rows; ++r)
      for (int c = 0; c < img.cols; ++c) {
        float a = 0.65f * std::clamp(up.at<float>(r, c), 0.f, 1.f);
        cv::Vec3b& px = img.at<cv::Vec3b>(r, c);
        px = cv::Vec3b(static_cast<uchar>(px[0] * (1 - a)), static_cast<uchar>(px[1] * (1 - a)),
                       static_cast<uchar>(px[2] * (1 - a) + 255 * a));
      }
  }
  auto to_px = [&](const std::array<double, 2>& uv) {
    return cv::Point(static_cast<int>(uv[0] * kScale), static_cast<int>(uv[1] * kScale));
  };
  for (std::size_t k = 1; k < m.truth_uv.size(); ++k)
    cv::line(img, to_px(m.truth_uv[k - 1]), to_px(m.truth_uv[k]), {255, 255, 255}, 2, cv::LINE_AA);
  for (const auto& uv : m.predicted_uv) cv::circle(img, to_px(uv), 3, {0, 255, 255}, cv::FILLED, cv::LINE_AA);
  return img;
}

}  // namespace

int write_attention_overlays(const std::string& checkpoint_dir, const std::string& data_dir, const std::string& out_dir,
                             int count, learn::Subset subset) {
  std::vector<cv::Mat> tiles;
  for (const auto& m : learn::attention_maps(checkpoint_dir, data_dir, count, subset)) {
    tiles.push_back(draw_overlay(m));
    write_png((fs::path(out_dir) / fmt::format("attention_{:03d}.png", tiles.size() - 1)).string(), tiles.back());
  }
  if (!tiles.empty()) write_png((fs::path(out_dir) / "attention_sheet.png").string(), tile_sheet(tiles, 4));
  return static_cast<int>(tiles.size());
}

void write_side_by_side_overlays(const std::vector<LabelledCheckpoint>& models, const std::string& data_dir,
                                 learn::Subset subset, int count, const std::string& out_png) {
  std::vector<std::vector<learn::AttentionMap>> maps;
  for (const auto& m : models) maps.push_back(learn::attention_maps(m.checkpoint_dir, data_dir, count, subset));
  if (maps.empty() || maps[0].empty()) return;
  std::vector<cv::Mat> tiles;
  // a header row naming the models
  const int w = maps[0][0].width * kScale;
  for (const auto& m : models) {
    cv::Mat label(28, w, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, m.label, {6, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
    tiles.push_back(label);
  }
  std::vector<cv::Mat> rows{cv::Mat()};
  cv::hconcat(tiles, rows[0]);
  for (std::size_t k = 0; k < maps[0].size(); ++k) {
    std::vector<cv::Mat> row;
    for (std::size_t j = 0; j < maps.size(); ++j) {
      if (k >= maps[j].size() || maps[j][k].image != maps[0][k].image)
        throw Error("side-by-side overlays: " + models[j].checkpoint_dir + " sees other samples than " +
                                    models[0].checkpoint_dir);
      row.push_back(draw_overlay(maps[j][k]));
    }
    cv::Mat r;
    cv::hconcat(row, r);
    rows.push_back(r);
  }
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  fs::create_directories(fs::path(out_png).parent_path());
  write_png(out_png, sheet);
}

}  // namespace tcva::pipelines
