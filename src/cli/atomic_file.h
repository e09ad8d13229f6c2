// One output file written whole or not at all, for the commands that write a single file
// (`ascent export --out`, `ascent check --junit`): the text goes into FILE.partial beside it (same
// folder, so the rename never crosses a filesystem), which is renamed over FILE once complete.
// A reader sees the old file or the new one, never half of one.
#pragma once

#include <string>
#include <string_view>

namespace ascent {

// Throws OutputError (exit 2) when the file cannot be written; then FILE is as it was and no
// .partial file is left.
void write_file_atomically(const std::string& file, std::string_view contents);

// Throws OutputError now if `file` could not be written later because its folder is missing or
// it is a folder itself: said before a long computation rather than after it.
void check_file_writable(const std::string& file);

}  // namespace ascent
