#pragma once
// `-o -`: the image goes to stdout, for a pipe (`brougham render s.toml -o - | convert - …`).
// The writers write files (atomically, atomic_file.hpp), so the image is written to a private
// scratch folder under the system's temporary folder, copied to stdout and removed; the format
// is PNG. stdout then carries the image's bytes and nothing else.

#include <filesystem>
#include <functional>

#include "brougham/image/image_io.hpp"

namespace brougham::cli {

// Throws Error when stdout is a terminal: an image is no text to show there.
void check_stdout_takes_an_image();

// Calls write(<scratch>/frame.png), then copies that file to stdout. Throws Error("-o -: …")
// when the copy fails (a closed pipe, a full disk).
WriteSummary
write_to_stdout(const std::function<WriteSummary(const std::filesystem::path&)>& write);

} // namespace brougham::cli
