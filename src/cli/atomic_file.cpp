#include "cli/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "output/output_folder.h"

namespace ascent {

void check_file_writable(const std::string& file) {
  if (std::filesystem::is_directory(file)) throw OutputError(fmt::format("cannot write {}: it is a folder", file));
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder)) {
    throw OutputError(fmt::format("cannot write {}: no folder {}", file, folder.string()));
  }
}

void write_file_atomically(const std::string& file, std::string_view contents) {
  check_file_writable(file);
  const std::string partial = file + ".partial";
  std::FILE* out = std::fopen(partial.c_str(), "wb");
  if (!out) throw OutputError(fmt::format("cannot write {}: {}", partial, std::strerror(errno)));
  const bool written = std::fwrite(contents.data(), 1, contents.size(), out) == contents.size();
  const int saved = errno;
  // fclose flushes: a full disk may only show here.
  if (std::fclose(out) != 0 || !written) {
    std::remove(partial.c_str());
    throw OutputError(fmt::format("cannot write {}: {}", partial, std::strerror(written ? errno : saved)));
  }
  if (std::rename(partial.c_str(), file.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(partial.c_str());
    throw OutputError(fmt::format("cannot rename {} to {}: {}", partial, file, std::strerror(rename_errno)));
  }
}

}  // namespace ascent
