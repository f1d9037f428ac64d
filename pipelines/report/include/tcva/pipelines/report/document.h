#pragma once
// a run's report as one document rendered twice: report.md (images linked
// beside it) and a self-contained report.html (images embedded), so that the
// two never say different things. Text may use `code` and **bold**.
#include <string>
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
  // another document's blocks after this one's
  void append(const ReportDocument& other) { blocks_.insert(blocks_.end(), other.blocks_.begin(), other.blocks_.end()); }
  bool empty() const { return blocks_.empty(); }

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

}  // namespace tcva::pipelines
