#pragma once
// ConfigError: a bad config or data file. Its message names the file, the line
// and column (1-based, when known) and the dotted key, e.g.
//   configs/quickstart.yaml:12:5: vehicle.mas: unknown key (did you mean 'mass'?)
// Commands turn it into exit code 2 (a tcva::Error).
#include <string>
#include <vector>

#include "tcva/base/error.h"

namespace tcva::schema {

class ConfigError : public Error {
 public:
  ConfigError(std::string file, int line, int column, std::string key, std::string what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

// the candidate closest to `word` by edit distance, or "" when none is close
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace tcva::schema
