#include "tcva/pipelines/report/plot.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <sys/wait.h>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/interrupt.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) o += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return o + "\"";
}

}  // namespace

void plot(const std::vector<Panel>& panels, const std::string& out_stem, int width, int height) {
  // the data of every series inline, as datablocks: x mean lo hi
  std::string gp = "# made by tcva: gnuplot " + fs::path(out_stem).filename().string() + ".gp\n";
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (std::size_t s = 0; s < panels[p].series.size(); ++s) {
      const Series& se = panels[p].series[s];
      if (se.x.size() != se.mean.size() || (!se.sd.empty() && se.sd.size() != se.mean.size()))
        throw Error("plot " + out_stem + ": series '" + se.label + "' has unequal x, mean and sd lengths");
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
      if (pa.xtics > 0) b += fmt::format("set xtics {:g}\n", pa.xtics);
      b += pa.ymax > pa.ymin ? fmt::format("set yrange [{}:{}]\n", pa.ymin, pa.ymax) : "set autoscale y\n";
      b += "set key " + pa.key + " box opaque noenhanced\nset grid\nplot ";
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
  if (!pipe) throw Error("cannot start gnuplot for " + out_stem + " (Debian package gnuplot-nox)");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = ::pclose(pipe);
  // a Ctrl-C reaches gnuplot too (the whole foreground group): then the
  // figure is unfinished because the run was stopped, not because gnuplot failed
  if (status != 0) interrupt::check(("plotting " + out_stem).c_str());
  if (status != 0 || !fs::exists(out_stem + ".png") || !fs::exists(out_stem + ".svg"))
    throw Error(fmt::format("gnuplot failed on {}.gp (exit {}; is the Debian package gnuplot-nox installed?): {}",
                                         out_stem, WIFEXITED(status) ? WEXITSTATUS(status) : -1, out));
}

}  // namespace tcva::pipelines
