#include "tcva/pipelines/report.h"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <sys/wait.h>

#include "tcva/base/files.h"
#include "tcva/base/rng.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

std::string escape_html(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

// the inline markup the report uses: `code`, **bold**, [text](link)
std::string inline_html(const std::string& s) {
  std::string o = escape_html(s);
  o = std::regex_replace(o, std::regex("`([^`]+)`"), "<code>$1</code>");
  o = std::regex_replace(o, std::regex("\\*\\*([^*]+)\\*\\*"), "<b>$1</b>");
  o = std::regex_replace(o, std::regex("\\[([^\\]]+)\\]\\(([^)]+)\\)"), "<a href=\"$2\">$1</a>");
  return o;
}

std::string base64(const std::string& bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()));
  out.resize(static_cast<std::size_t>(n));
  return out;
}

std::string mime_of(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  throw std::invalid_argument("report image " + path + ": not a .png, .svg or .jpg");
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) o += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return o + "\"";
}

}  // namespace

void ReportDocument::heading(int level, const std::string& text) { blocks_.push_back({Block::heading, level, text, "", {}}); }
void ReportDocument::paragraph(const std::string& text) { blocks_.push_back({Block::paragraph, 0, text, "", {}}); }
void ReportDocument::preformatted(const std::string& text) { blocks_.push_back({Block::preformatted, 0, text, "", {}}); }
void ReportDocument::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  Block b{Block::table, 0, "", "", {header}};
  for (const auto& r : rows) {
    if (r.size() != header.size())
      throw std::invalid_argument(fmt::format("report table: a row has {} cells, the header {}", r.size(), header.size()));
    b.rows.push_back(r);
  }
  blocks_.push_back(std::move(b));
}
void ReportDocument::image(const std::string& path, const std::string& caption) {
  blocks_.push_back({Block::image, 0, caption, path, {}});
}

std::string ReportDocument::markdown() const {
  std::string md;
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::heading: md += std::string(static_cast<std::size_t>(b.level), '#') + " " + b.text + "\n\n"; break;
      case Block::paragraph: md += b.text + "\n\n"; break;
      case Block::preformatted: md += "```\n" + b.text + (b.text.empty() || b.text.back() == '\n' ? "" : "\n") + "```\n\n"; break;
      case Block::image: md += "![" + b.text + "](" + b.path + ")\n\n"; break;
      case Block::table:
        for (std::size_t r = 0; r < b.rows.size(); ++r) {
          md += "|";
          for (const auto& cell : b.rows[r]) md += " " + cell + " |";
          md += "\n";
          if (r == 0) {
            md += "|";
            for (std::size_t k = 0; k < b.rows[0].size(); ++k) md += k == 0 ? "---|" : "---:|";
            md += "\n";
          }
        }
        md += "\n";
        break;
    }
  }
  return md;
}

std::string ReportDocument::html(const std::string& dir, const std::string& title) const {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escape_html(title) +
                  "</title>\n<style>body{font-family:'DejaVu Sans',sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;"
                  "color:#222}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 8px;"
                  "text-align:left}td.num{text-align:right}th{background:#eee}img{max-width:100%}"
                  "figure{margin:1em 0}figcaption{color:#555;font-size:90%}pre{background:#f6f6f6;padding:8px;overflow:auto}"
                  "code{background:#f2f2f2}</style></head><body>\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::heading: h += fmt::format("<h{0}>{1}</h{0}>\n", b.level, inline_html(b.text)); break;
      case Block::paragraph: h += "<p>" + inline_html(b.text) + "</p>\n"; break;
      case Block::preformatted: h += "<pre>" + escape_html(b.text) + "</pre>\n"; break;
      case Block::image: {
        const fs::path file = fs::path(dir) / b.path;
        if (!fs::is_regular_file(file)) throw std::runtime_error("report image " + file.string() + " does not exist");
        h += "<figure><img alt=\"" + escape_html(b.text) + "\" src=\"data:" + mime_of(b.path) + ";base64," +
             base64(files::read(file.string())) + "\"><figcaption>" + inline_html(b.text) + "</figcaption></figure>\n";
        break;
      }
      case Block::table:
        h += "<table>\n";
        for (std::size_t r = 0; r < b.rows.size(); ++r) {
          h += "<tr>";
          for (const auto& cell : b.rows[r]) {
            // numbers (and bold numbers, dashes) align right
            const bool num = r > 0 && !cell.empty() && std::string("0123456789*–-").find(cell[0]) != std::string::npos;
            h += (r == 0 ? "<th>" : num ? "<td class=\"num\">" : "<td>") + inline_html(cell) + (r == 0 ? "</th>" : "</td>");
          }
          h += "</tr>\n";
        }
        h += "</table>\n";
        break;
    }
  }
  return h + "</body></html>\n";
}

std::string format_mean_sd(const MeanSd& m, int digits) {
  return m.n > 1 ? fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.sd, digits) : fmt::format("{:.{}f}", m.mean, digits);
}

PairedInterval paired_bootstrap(const std::vector<double>& d, std::uint64_t seed, double level, int resamples) {
  PairedInterval out;
  out.n = d.size();
  if (d.empty()) return out;
  for (double x : d) out.mean += x;
  out.mean /= static_cast<double>(d.size());
  if (d.size() < 2) {
    out.lo = out.hi = std::nan("");
    return out;
  }
  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (auto& m : means) {
    double sum = 0;
    for (std::size_t k = 0; k < d.size(); ++k) sum += d[rng.below(d.size())];
    m = sum / static_cast<double>(d.size());
  }
  std::sort(means.begin(), means.end());
  const double tail = (1 - level) / 2;
  auto at = [&](double q) { return means[std::min(means.size() - 1, static_cast<std::size_t>(q * static_cast<double>(means.size())))]; };
  out.lo = at(tail);
  out.hi = at(1 - tail);
  return out;
}

PairedInterval paired_by_seed(const std::map<std::uint64_t, double>& a, const std::map<std::uint64_t, double>& b,
                              std::uint64_t seed) {
  std::vector<double> d;
  for (const auto& [s, x] : a)
    if (const auto y = b.find(s); y != b.end() && !std::isnan(x) && !std::isnan(y->second)) d.push_back(x - y->second);
  return paired_bootstrap(d, seed);
}

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd r;
  r.n = v.size();
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double q = 0;
    for (double x : v) q += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(q / static_cast<double>(v.size() - 1));
  }
  return r;
}

void plot(const std::vector<Panel>& panels, const std::string& out_stem, int width, int height) {
  // the data of every series inline, as datablocks: x mean lo hi
  std::string gp = "# made by tcva: gnuplot " + fs::path(out_stem).filename().string() + ".gp\n";
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (std::size_t s = 0; s < panels[p].series.size(); ++s) {
      const Series& se = panels[p].series[s];
      if (se.x.size() != se.mean.size() || (!se.sd.empty() && se.sd.size() != se.mean.size()))
        throw std::invalid_argument("plot " + out_stem + ": series '" + se.label + "' has unequal x, mean and sd lengths");
      gp += fmt::format("$d{}_{} << EOD\n", p, s);
      for (std::size_t k = 0; k < se.x.size(); ++k) {
        const double sd = se.sd.empty() ? 0 : se.sd[k];
        gp += fmt::format("{} {} {} {}\n", se.x[k], se.mean[k], se.mean[k] - sd, se.mean[k] + sd);
      }
      gp += "EOD\n";
    }
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#7f7f7f", "#17becf"};
  auto body = [&] {
    std::string b = fmt::format("set multiplot layout 1,{}\n", panels.size());
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const Panel& pa = panels[p];
      b += "set title " + quoted(pa.title) + " noenhanced" + "\nset xlabel " + quoted(pa.xlabel) + "\nset ylabel " + quoted(pa.ylabel) + "\n";
      b += pa.ymax > pa.ymin ? fmt::format("set yrange [{}:{}]\n", pa.ymin, pa.ymax) : "set autoscale y\n";
      b += "set key bottom left box opaque noenhanced\nset grid\nplot ";
      std::vector<std::string> items;
      for (std::size_t s = 0; s < pa.series.size(); ++s) {
        const Series& se = pa.series[s];
        const char* colour = colours[s % 8];
        if (!se.sd.empty())
          items.push_back(fmt::format("$d{}_{} using 1:3:4 with filledcurves fc rgb '{}' fs transparent solid 0.18 noborder notitle",
                                      p, s, colour));
        items.push_back(fmt::format("$d{}_{} using 1:2 with linespoints lw 2 pt 7 ps 0.5 {} lc rgb '{}' title {}", p, s,
                                    se.dashed ? "dt 2" : "dt 1", colour, quoted(se.label)));
      }
      for (std::size_t k = 0; k < items.size(); ++k) b += (k ? ", \\\n  " : "") + items[k];
      b += "\n";
    }
    return b + "unset multiplot\n";
  };
  gp += fmt::format("set terminal svg size {},{} dynamic font 'DejaVu Sans,11' background rgb 'white'\nset output {}\n", width,
                    height, quoted(out_stem + ".svg"));
  gp += body();
  gp += fmt::format("set terminal pngcairo size {},{} font 'DejaVu Sans,10' background rgb 'white'\nset output {}\n", width,
                    height, quoted(out_stem + ".png"));
  gp += body() + "unset output\n";
  files::write_atomic(out_stem + ".gp", gp);
  // the script's path in single quotes for the shell (a quote inside becomes '\'')
  std::string arg = "'";
  for (char ch : out_stem + ".gp") arg += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  const std::string cmd = "gnuplot " + arg + "' 2>&1";
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start gnuplot for " + out_stem + " (Debian package gnuplot-nox)");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = ::pclose(pipe);
  if (status != 0 || !fs::exists(out_stem + ".png") || !fs::exists(out_stem + ".svg"))
    throw std::runtime_error(fmt::format("gnuplot failed on {}.gp (exit {}; is the Debian package gnuplot-nox installed?): {}",
                                         out_stem, WIFEXITED(status) ? WEXITSTATUS(status) : -1, out));
}

}  // namespace tcva::pipelines
