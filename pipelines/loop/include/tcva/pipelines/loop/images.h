#pragma once
// PNG output shared by the stages (private to pipelines)
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "tcva/base/files.h"
#include "tcva/render/renderer.h"

namespace tcva::pipelines {

// encodes in memory, then writes atomically
inline void write_png(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> png;
  if (!cv::imencode(".png", image, png)) throw std::runtime_error("cannot encode " + path);
  files::write_atomic(path, std::string(png.begin(), png.end()));
}

// a rendered RGB frame as an OpenCV BGR image (a copy)
inline cv::Mat to_bgr(const render::Image& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// equal-sized tiles in rows of `cols`, the last row padded with black
inline cv::Mat tile_sheet(const std::vector<cv::Mat>& tiles, std::size_t cols) {
  std::vector<cv::Mat> rows;
  for (std::size_t k = 0; k < tiles.size(); k += cols) {
    std::vector<cv::Mat> row(tiles.begin() + k, tiles.begin() + std::min(tiles.size(), k + cols));
    while (row.size() < cols && !rows.empty()) row.push_back(cv::Mat::zeros(tiles[0].size(), tiles[0].type()));
    cv::Mat r;
    cv::hconcat(row, r);
    rows.push_back(r);
  }
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  return sheet;
}

}  // namespace tcva::pipelines
