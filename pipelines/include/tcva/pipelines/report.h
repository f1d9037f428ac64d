#pragma once
// a run's report as one document rendered twice: report.md (images linked
// beside it) and a self-contained report.html (images embedded), so that the
// two never say different things. Text may use `code` and **bold**.
#include <string>
#include <map>
#include <vector>

namespace tcva::pipelines {

class ReportDocument {
 public:
  void heading(int level, const std::string& text);
  void paragraph(const std::string& text);
  void preformatted(const std::string& text);
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  // an image file, path relative to the report's folder
  void image(const std::string& path, const std::string& caption);

  std::string markdown() const;
  // every image read from `dir` and embedded (data: URIs); a missing image is an error naming it
  std::string html(const std::string& dir, const std::string& title) const;

 private:
  struct Block {
    enum Kind { heading, paragraph, preformatted, table, image } kind;
    int level = 0;
    std::string text, path;
    std::vector<std::vector<std::string>> rows;  // table: the header first
  };
  std::vector<Block> blocks_;
};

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
};
// draws panels side by side with gnuplot into out_stem.svg and out_stem.png,
// keeping the script as out_stem.gp (data inline) so that a figure can be restyled
void plot(const std::vector<Panel>& panels, const std::string& out_stem, int width = 900, int height = 380);

// "m ± s" of values, the sample standard deviation (n - 1; 0 for one value), scaled
struct MeanSd {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
MeanSd mean_sd(const std::vector<double>& values);
// "m ± s" with `digits` decimals, "m" alone for a single value
std::string format_mean_sd(const MeanSd& m, int digits);

// the mean of paired differences with its percentile bootstrap interval: the
// pairs resampled with replacement `resamples` times from an Rng seeded with
// `seed` (the same differences give the same interval); n < 2 has none (NaN)
struct PairedInterval {
  double mean = 0, lo = 0, hi = 0;
  std::size_t n = 0;
  bool excludes_zero() const { return n >= 2 && (lo > 0 || hi < 0); }
};
PairedInterval paired_bootstrap(const std::vector<double>& differences, std::uint64_t seed, double level = 0.95, int resamples = 10000);
// a - b over the seeds both have, NaN (undefined) on either side left out: two
// runs' numbers by training seed, e.g. a matched ablation beside its base run
PairedInterval paired_by_seed(const std::map<std::uint64_t, double>& a, const std::map<std::uint64_t, double>& b,
                              std::uint64_t seed);

}  // namespace tcva::pipelines
