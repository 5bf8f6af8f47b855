#include "output_files.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace actpoly::cli {
namespace {

std::filesystem::path Canonical(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::weakly_canonical(path, ignored);
}

}  // namespace

OutputFiles::OutputFiles(const std::string& input) : input_(Canonical(input)) {}

OutputFiles::~OutputFiles() {
  std::error_code ignored;
  for (const auto& [temporary, path] : files_) std::filesystem::remove(temporary, ignored);
}

std::string OutputFiles::Add(const std::string& path, const char* what) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  if (!std::filesystem::is_directory(folder)) {
    throw std::invalid_argument(std::string(what) + " '" + path + "': the folder '" + folder.string() +
                                "' does not exist");
  }
  if (Canonical(path) == input_) {
    throw std::invalid_argument(std::string(what) + " '" + path + "' is the scenario file itself");
  }
  std::string name(1, '.');
  name.append(target.stem().string()).append(".tmp").append(std::to_string(getpid()));
  name.append(target.extension().string());
  files_.emplace_back((folder / name).string(), path);
  return files_.back().first;
}

void OutputFiles::Write(const std::string& path, const char* what, const std::string& text) {
  std::ofstream file(Add(path, what));
  if (!file || !(file << text) || !file.flush()) {
    throw std::invalid_argument(std::string("cannot write ") + what + " '" + path + "'");
  }
}

void OutputFiles::Commit() {
  for (const auto& [temporary, path] : files_) {
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) throw std::invalid_argument("cannot write '" + path + "': " + error.message());
  }
  files_.clear();
}

}  // namespace actpoly::cli
