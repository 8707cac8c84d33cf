// Outputs are written atomically: to a temporary file in the same folder, then renamed, so a
// reader never sees a half-written file and a failed run leaves none behind.
#pragma once

#include <string>

namespace ilc {

void write_file_atomic(const std::string& path, const std::string& content);

// A temporary path next to `path` for a writer (e.g. gnuplot) that must create the file
// itself; commit with rename_into_place().
std::string temporary_path_for(const std::string& path);
void rename_into_place(const std::string& tmp, const std::string& path);

// An output folder that appears whole or not at all. Everything is written into a hidden sibling
// folder; commit() puts it in place of the target, replacing an earlier run's folder rather than
// mixing with it. Destroyed without commit(), it removes what was written.
class StagedDirectory {
 public:
  // Throws std::runtime_error if target exists and is not an earlier output folder (one that
  // holds `marker`): a user's folder is never replaced.
  StagedDirectory(const std::string& target, const std::string& marker);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::string& path() const { return staging_; }
  void commit();

 private:
  std::string target_, staging_;
  bool committed_ = false;
};

// The check the constructor makes, for callers that want to refuse a bad --out before working.
void check_output_folder(const std::string& target, const std::string& marker);

}  // namespace ilc
