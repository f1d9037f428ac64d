#include "tcva/pipelines/overlays.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tcva/learn/train.h"
#include "images.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

int write_attention_overlays(const std::string& checkpoint_dir, const std::string& data_dir, const std::string& out_dir,
                             int count, bool validation_only) {
  const int scale = 4;
  std::vector<cv::Mat> tiles;
  for (const auto& m : learn::attention_maps(checkpoint_dir, data_dir, count, validation_only)) {
    cv::Mat rgb(m.height, m.width, CV_8UC3, const_cast<std::uint8_t*>(m.image.data()));
    cv::Mat img;
    cv::cvtColor(rgb, img, cv::COLOR_RGB2BGR);
    cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_NEAREST);
    // mask: feature cell (i, j) is centred on pixel (8j + 4, 8i + 4); bilinear up to the image
    cv::Mat mask(m.grid_h, m.grid_w, CV_32F, const_cast<float*>(m.mask_sum.data()));
    double lo, hi;
    cv::minMaxLoc(mask, &lo, &hi);
    cv::Mat up;
    cv::resize(mask / std::max(hi, 1e-9), up, img.size(), 0, 0, cv::INTER_LINEAR);
    for (int r = 0; r < img.rows; ++r)
      for (int c = 0; c < img.cols; ++c) {
        float a = 0.65f * std::clamp(up.at<float>(r, c), 0.f, 1.f);
        cv::Vec3b& px = img.at<cv::Vec3b>(r, c);
        px = cv::Vec3b(static_cast<uchar>(px[0] * (1 - a)), static_cast<uchar>(px[1] * (1 - a)),
                       static_cast<uchar>(px[2] * (1 - a) + 255 * a));
      }
    auto to_px = [&](const std::array<double, 2>& uv) {
      return cv::Point(static_cast<int>(uv[0] * scale), static_cast<int>(uv[1] * scale));
    };
    for (std::size_t k = 1; k < m.truth_uv.size(); ++k)
      cv::line(img, to_px(m.truth_uv[k - 1]), to_px(m.truth_uv[k]), {255, 255, 255}, 2, cv::LINE_AA);
    for (const auto& uv : m.predicted_uv) cv::circle(img, to_px(uv), 3, {0, 255, 255}, cv::FILLED, cv::LINE_AA);
    write_png((fs::path(out_dir) / fmt::format("attention_{:03d}.png", tiles.size())).string(), img);
    tiles.push_back(img);
  }
  if (!tiles.empty()) write_png((fs::path(out_dir) / "attention_sheet.png").string(), tile_sheet(tiles, 4));
  return static_cast<int>(tiles.size());
}

}  // namespace tcva::pipelines
