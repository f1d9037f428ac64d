#include "tcva/pipelines/report/document.h"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <sys/wait.h>

#include "tcva/base/error.h"
#include "tcva/base/files.h"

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
  throw Error("report image " + path + ": not a .png, .svg or .jpg");
}


}  // namespace

void ReportDocument::heading(int level, const std::string& text) { blocks_.push_back({Block::heading, level, text, "", {}}); }
void ReportDocument::paragraph(const std::string& text) { blocks_.push_back({Block::paragraph, 0, text, "", {}}); }
void ReportDocument::preformatted(const std::string& text) { blocks_.push_back({Block::preformatted, 0, text, "", {}}); }
void ReportDocument::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  Block b{Block::table, 0, "", "", {header}};
  for (const auto& r : rows) {
    if (r.size() != header.size())
      throw Error(fmt::format("report table: a row has {} cells, the header {}", r.size(), header.size()));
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
        if (!fs::is_regular_file(file)) throw Error("report image " + file.string() + " does not exist");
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

}  // namespace tcva::pipelines
