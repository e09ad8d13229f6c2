#include "output/output_folder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

namespace ascent {
namespace fs = std::filesystem;
namespace {

std::string errno_text() { return std::strerror(errno); }

// A folder name that cannot collide: mkdtemp creates it, so two runs never share one.
fs::path make_unique_sibling(const fs::path& target, const char* role) {
  std::string pattern = (target.parent_path() / ("." + target.filename().string() + "." + role + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) return {};
  // mkdtemp makes the folder private (0700); the output should get the usual umask permissions.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(pattern.c_str(), 0777 & ~mask);
  return pattern;
}

// Throws unless `target` is absent or a folder ascent may replace.
void check_replaceable(const fs::path& target, const std::string& shown) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (status.type() == fs::file_type::not_found) return;
  if (ec) throw OutputError(fmt::format("cannot use output folder '{}': {}", shown, ec.message()));
  if (status.type() == fs::file_type::symlink) {
    throw OutputError(fmt::format("refusing to replace '{}': it is a symbolic link", shown));
  }
  if (status.type() != fs::file_type::directory) {
    throw OutputError(fmt::format("cannot use output folder '{}': it exists and is not a folder", shown));
  }
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!is_ascent_output_file(name) || !it->is_regular_file()) {
      throw OutputError(fmt::format("refusing to replace '{}': it holds '{}', which ascent did not write", shown, name));
    }
  }
  if (ec) throw OutputError(fmt::format("cannot read output folder '{}': {}", shown, ec.message()));
  // Moving a folder rewrites its ".." entry, which needs write permission on the folder itself.
  if (::access(target.c_str(), W_OK) != 0) {
    throw OutputError(fmt::format("cannot replace output folder '{}': {}", shown, errno_text()));
  }
}

}  // namespace

bool is_ascent_output_file(std::string_view name) {
  return name == "summary.json" || name == "trajectory.csv" || name == "injection-table.csv" ||
         name == kResolvedMissionFile;
}

StagedFolder::StagedFolder(const fs::path& target) : shown_(target.string()) {
  // Absolute and normal, so "out/x/" and "." have a real name and parent.
  target_ = fs::absolute(target).lexically_normal();
  if (!target_.has_filename()) target_ = target_.parent_path();
  if (!target_.has_filename() || target_ == target_.root_path()) {
    throw OutputError(fmt::format("cannot use '{}' as the output folder", shown_));
  }
  check_replaceable(target_, shown_);
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec) {
    throw OutputError(fmt::format("cannot create output folder '{}': cannot create '{}': {}", shown_,
                                  target_.parent_path().string(), ec.message()));
  }
  staging_ = make_unique_sibling(target_, "tmp");
  if (staging_.empty()) {
    throw OutputError(fmt::format("cannot write output folder '{}': {}: {}", shown_, target_.parent_path().string(),
                                  errno_text()));
  }
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::write_file(std::string_view name, std::string_view contents) {
  const fs::path path = staged_file(name);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw OutputError(fmt::format("cannot write '{}' in '{}': {}", name, shown_, errno_text()));
  const bool written = std::fwrite(contents.data(), 1, contents.size(), file) == contents.size();
  const int saved_errno = errno;
  // fclose flushes: a full disk shows up here as often as in fwrite.
  if (std::fclose(file) != 0 || !written) {
    if (!written) errno = saved_errno;
    throw OutputError(fmt::format("cannot write '{}' in '{}': {}", name, shown_, errno_text()));
  }
}

void StagedFolder::remove_file(std::string_view name) {
  std::error_code ec;
  fs::remove(staged_file(name), ec);
  if (ec) throw OutputError(fmt::format("cannot remove '{}' from '{}': {}", name, staging_.string(), ec.message()));
}

// Where the filesystem cannot exchange: rename the old target away, the new one in, remove the
// old (concurrent solves into one folder may then race, as the exchange cannot).
void StagedFolder::commit_by_renaming_away() {
  std::error_code ec;
  const bool replacing = fs::symlink_status(target_, ec).type() != fs::file_type::not_found;
  fs::path old;
  if (replacing) {
    // mkdtemp reserves a unique name; renaming a folder onto an empty folder replaces it.
    old = make_unique_sibling(target_, "old");
    if (old.empty() || std::rename(target_.c_str(), old.c_str()) != 0) {
      const std::string why = errno_text();
      if (!old.empty()) fs::remove(old, ec);
      throw OutputError(fmt::format("cannot replace output folder '{}': {}", shown_, why));
    }
  }
  if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
    const std::string why = errno_text();
    if (replacing) std::rename(old.c_str(), target_.c_str());  // put the previous run back
    throw OutputError(fmt::format("cannot move the output into '{}': {}", shown_, why));
  }
  committed_ = true;
  if (replacing) fs::remove_all(old, ec);
}

void StagedFolder::commit() {
  if (committed_) throw std::logic_error("StagedFolder: committed twice");
  // Checked again: the folder may have changed during the flight.
  check_replaceable(target_, shown_);
  // An existing target is swapped with the staging folder in one step (renameat2's
  // RENAME_EXCHANGE, Linux 3.15), so the target never goes missing and the previous run ends up
  // in our own staging folder, which we remove. The earlier rename-away-then-rename-in left a
  // window with no target: a concurrent solve's rename-in then took the place, this one's failed,
  // and its renamed-away `.NAME.old-XXXXXX` could not be put back (issue 23, item 9: about once
  // in 20 races). Each try either exchanges or, with no target, renames into the empty place; a
  // concurrent solve can only make the other one apply, so the loop ends after a few tries.
  for (int attempt = 0; attempt < 16; ++attempt) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      // What was swapped out was ascent's output when check_replaceable looked; should another
      // process have put anything else there since, it goes back rather than being removed.
      bool ours = true;
      try {
        check_replaceable(staging_, staging_.string());
      } catch (const OutputError&) {
        ours = false;
      }
      std::error_code ignored;
      if (ours) {
        fs::remove_all(staging_, ignored);  // the new run is in place; a leftover is only clutter
        return;
      }
      ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE);
      committed_ = false;
      throw OutputError(fmt::format("refusing to replace '{}': it changed during the solve", shown_));
    }
    if (errno == EINVAL || errno == ENOSYS) return commit_by_renaming_away();  // a filesystem without the exchange
    if (errno != ENOENT) break;  // ENOENT: no target (yet, or any more): rename into its place
    if (std::rename(staging_.c_str(), target_.c_str()) == 0) {
      committed_ = true;
      return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY) break;  // a concurrent solve got there first: exchange
  }
  throw OutputError(fmt::format("cannot move the output into '{}': {}", shown_, errno_text()));
}

}  // namespace ascent
