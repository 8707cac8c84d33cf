/// \file
/// \brief Output folders: nothing a user owns is ever replaced, and no earlier result is ever lost.
///
/// - Manifest. Every output folder holds ilc-manifest.json, naming the command that wrote it and
///   every file in it with its size and CRC-32. A command replaces or resumes a folder only when it
///   holds exactly what that command wrote (files may be missing; nothing else, nothing changed).
///   The check is made before the work and again at the swap, so a file a user adds meanwhile is
///   not lost either (the new result is then kept beside, as NAME.new-PID).
/// - Lock. While a command uses a folder it holds an exclusive flock on `.NAME.lock` beside it; a
///   second command on the same folder is refused, naming the first one's process.
/// - Staging. A replaced folder is written whole into `.NAME.staging-PID` (marked by the file
///   .ilc-staging) and swapped with the old one by renameat2(RENAME_EXCHANGE), so NAME always holds
///   the old or the new result; both are fsynced before the swap. What a killed run leaves is
///   removed, or put back where NAME is missing, by the next command that locks NAME; what it cannot
///   prove to be ilc's (no marker, no manifest) it leaves in place and names.
///
/// Refusals are InputError (exit 2).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ilc {

/// The manifest's file name in every output folder.
constexpr const char* kManifestName = "ilc-manifest.json";

/// \brief An exclusive lock on the output folder `target` (which need not exist yet), held for the
/// object's lifetime.
class OutputLock {
 public:
  /// \brief Takes the lock. Creates target's parent folders.
  ///
  /// Throws InputError when another process holds it (naming that process and its command line),
  /// when the lock cannot be created there, or when `.NAME.lock` exists and is not an ilc lock file
  /// (a symbolic link, a user's file).
  /// \param target the output folder
  /// \param command_line recorded in the lock file, for a second command's message
  OutputLock(const std::string& target, const std::string& command_line);
  /// \brief Releases the lock.
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

/// \brief Writes dir/ilc-manifest.json (atomically) for `command`: every regular file under dir,
/// its size and CRC-32.
/// \param dir the output folder
/// \param command the command that wrote it
/// \param unchecked paths, or subtrees ending in '/', recorded without size and checksum: their
///        content is the command's to change (a history it appends to, outputs it is rewriting)
void write_manifest(const std::string& dir, const std::string& command,
                    const std::vector<std::string>& unchecked = {});

/// \brief Throws InputError unless `target` is absent, an empty folder, or holds exactly what
/// `command` wrote by its manifest.
///
/// The message names the first offending entry (sorted) and why. A subfolder's lock held by a
/// live process is refused.
/// \param target the output folder
/// \param command the command that would replace or resume it
/// \return what interrupted writers of that command left inside a folder it writes in place
///         (temporaries of its own files' atomic writes, the lock and staging folders of a
///         subfolder it lists), which are not counted against it
std::vector<std::string> check_replaceable(const std::string& target, const std::string& command);

/// \brief Under target's lock: what killed runs on target left beside it.
///
/// An old result moved aside (.NAME.staging-PID.old) is put back if target is missing; staging
/// folders that carry the .ilc-staging marker, and old results with a manifest, are removed;
/// anything else of those names is left in place and named on stderr.
/// \param target the output folder
void recover_interrupted(const std::string& target);

/// \brief Removes the leftovers check_replaceable found inside target: temporaries, lock files
/// nobody holds, and a subfolder's staging folders, under that subfolder's own lock.
/// \param target the output folder
/// \param leftovers what check_replaceable returned
void remove_leftovers(const std::string& target, const std::vector<std::string>& leftovers);

/// \brief Throws InputError when one of the files a run reads (its scenario, a draws or log file, a
/// URDF) lies inside the folder `target` it would replace: the input would be gone once the run
/// ends.
/// \param target the output folder
/// \param inputs the files the run reads
void check_inputs_outside(const std::string& target, const std::vector<std::string>& inputs);

/// \brief The normal form of an output path: lexically normal, no trailing '/'.
///
/// Throws InputError for a path that names no folder of its own (".", "..", "/", empty).
/// \param path the path given
/// \return its normal form
std::string output_path(const std::string& path);

/// \brief Flushes every file and folder under dir, and dir itself, to the disk (fsync).
/// \param dir the folder
void sync_tree(const std::string& dir);

/// \brief An output folder that appears whole or not at all.
///
/// commit() writes the manifest, syncs and swaps the staging folder into place. Destroyed without
/// commit(), it removes the staging folder.
class StagedOutput {
 public:
  /// \brief Locks target, recovers what interrupted runs left, checks that target may be replaced
  /// and creates the staging folder: a --out that cannot be written fails here, before any work.
  /// \param target the output folder
  /// \param command the command writing it (recorded in the manifest)
  /// \param command_line recorded in the lock file
  StagedOutput(const std::string& target, const std::string& command, const std::string& command_line);
  /// \brief Removes the staging folder unless commit() was called.
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// \brief Where to write. \return the staging folder
  const std::string& path() const { return staging_; }
  /// \brief The output folder. \return its normal form
  const std::string& target() const { return target_; }
  /// \brief Writes the manifest, syncs and swaps the staging folder into place.
  ///
  /// InputError if target changed meanwhile into something not replaceable: target is then left
  /// as it is and the new result kept as NAME.new-PID beside it (named in the message).
  void commit();

 private:
  [[noreturn]] void keep_aside(const std::string& why);
  std::string target_, command_, staging_;
  OutputLock lock_;
  bool committed_ = false;
};

}  // namespace ilc
