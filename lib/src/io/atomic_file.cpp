#include "ilc/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "ilc/core/types.hpp"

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

namespace {

// content in a temporary file beside path; returns its name.
std::string write_temporary(const std::string& path, const std::string& content) {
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
  return tmp;
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  rename_into_place(write_temporary(path, content), path);
}

void write_new_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = write_temporary(path, content);
  // link() fails where rename() would replace: the check and the commit are one step
  const int failed = link(tmp.c_str(), path.c_str());
  const int err = errno;
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  if (failed && err == EEXIST) throw InputError(path + ": exists; it is not written over");
  if (failed) throw std::runtime_error("cannot write " + path + ": " + std::strerror(err));
}

}  // namespace ilc
