#include "ilc/io/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace ilc {

std::string temporary_path_for(const std::string& path) {
  static unsigned counter = 0;
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(getpid()) +
                             "-" + std::to_string(counter++)))
      .string();
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove_all(tmp, ec);
    throw std::runtime_error("cannot move " + tmp + " to " + path + ": " + why);
  }
}

namespace fs = std::filesystem;

void check_output_folder(const std::string& target, const std::string& marker) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return;
  if (!fs::is_directory(target, ec))
    throw std::runtime_error("output " + target + " exists and is not a folder");
  if (!fs::is_empty(target, ec) && !fs::exists(fs::path(target) / marker, ec))
    throw std::runtime_error("output folder " + target + " exists and holds no " + marker +
                             ": it is not an earlier output, so it is not replaced");
}

StagedDirectory::StagedDirectory(const std::string& target, const std::string& marker)
    : target_(fs::path(target).lexically_normal().string()) {
  if (!target_.empty() && target_.back() == '/') target_.pop_back();
  check_output_folder(target_, marker);
  const fs::path t(target_);
  const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
  fs::create_directories(parent);
  staging_ = (parent / ("." + t.filename().string() + ".staging-" + std::to_string(getpid()))).string();
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_);
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDirectory::commit() {
  std::error_code ec;
  const std::string old = staging_ + ".old";
  if (fs::exists(target_, ec)) {
    fs::rename(target_, old, ec);
    if (ec) throw std::runtime_error("cannot replace " + target_ + ": " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::rename(old, target_, ec);  // put the earlier output back
    throw std::runtime_error("cannot move " + staging_ + " to " + target_ + ": " + why);
  }
  fs::remove_all(old, ec);
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = temporary_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path);
    }
  }
  rename_into_place(tmp, path);
}

}  // namespace ilc
