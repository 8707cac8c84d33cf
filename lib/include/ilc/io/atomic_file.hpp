/// \file
/// \brief Outputs are written atomically: to a temporary file in the same folder, then renamed.
///
/// So a reader never sees a half-written file and a failed run leaves none behind.
#pragma once

#include <string>

namespace ilc {

/// \brief Writes `content` to `path` atomically (a temporary file beside it, then renamed).
/// \param path the file to write
/// \param content all of its bytes
void write_file_atomic(const std::string& path, const std::string& content);

/// \brief Writes `content` to `path`, which must not exist: atomically, and never over a file
/// that appears meanwhile (the commit is a hard link, which fails where a rename would replace).
/// \param path the file to create
/// \param content all of its bytes
/// \throws InputError when `path` exists
void write_new_file_atomic(const std::string& path, const std::string& content);

/// \brief A temporary path next to `path` for a writer (such as gnuplot) that must create the file
/// itself; commit with rename_into_place().
/// \param path the file to be written
/// \return the temporary path, in the same folder
std::string temporary_path_for(const std::string& path);
/// \brief Renames the finished temporary file `tmp` to `path`, replacing it atomically.
/// \param tmp the temporary file (temporary_path_for())
/// \param path the file it becomes
void rename_into_place(const std::string& tmp, const std::string& path);

// Whole output folders: ilc/front/output_folder.hpp (StagedOutput).

}  // namespace ilc
