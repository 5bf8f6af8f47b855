#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace actpoly::cli {

// The files a command writes, each first to a temporary file in its own
// folder and renamed over the final path only once every file is complete:
// a failure (or a signal) midway leaves the old files as they were. The
// temporaries of an object destroyed before Commit are removed.
class OutputFiles {
 public:
  /** `input`: the file the command reads, which no output may replace. */
  explicit OutputFiles(const std::string& input);
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  /** Where to write `path` (`what` names it in messages): a temporary beside
   * it, with its extension.
   * @throws std::invalid_argument when its folder does not exist or it is
   * the input. */
  std::string Add(const std::string& path, const char* what);

  /** Writes `text` to the temporary of `path` (Add).
   * @throws std::invalid_argument as Add, or naming the path when the text
   * cannot be written. */
  void Write(const std::string& path, const char* what, const std::string& text);

  /** Renames every temporary over its path.
   * @throws std::invalid_argument naming a path that could not be written. */
  void Commit();

 private:
  std::filesystem::path input_;
  std::vector<std::pair<std::string, std::string>> files_;  // (temporary, final path)
};

}  // namespace actpoly::cli
