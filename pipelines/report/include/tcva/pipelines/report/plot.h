#pragma once
// figures: curves with ± bands, drawn by gnuplot into SVG and PNG beside the
// gnuplot script that drew them
#include <string>
#include <vector>

namespace tcva::pipelines {

// one curve with its ± band, for plot()
struct Series {
  std::string label;
  std::vector<double> x, mean, sd;  // sd empty: no band
  bool dashed = false;
};
struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  double ymin = 0, ymax = 0;  // equal: autoscale
  double xtics = 0;           // a tic every xtics (whole epochs, steps), 0: gnuplot's choice
  std::string key = "bottom left";  // where the legend sits (gnuplot's `set key` position)
};
// draws panels side by side with gnuplot into out_stem.svg and out_stem.png,
// keeping the script as out_stem.gp (data inline) so that a figure can be restyled
void plot(const std::vector<Panel>& panels, const std::string& out_stem, int width = 900, int height = 380);

}  // namespace tcva::pipelines
