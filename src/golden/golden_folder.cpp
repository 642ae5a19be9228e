#include "brougham/golden/golden_folder.hpp"

#include <span>
#include <string_view>
#include <system_error>

#include "brougham/core/atomic_file.hpp"

namespace brougham {

namespace fs = std::filesystem;

namespace {

fs::path resolved_folder(const fs::path& path) {
    std::error_code ec;
    fs::path absolute = fs::absolute(path, ec);
    if (ec) absolute = path;
    fs::path folder = fs::weakly_canonical(absolute, ec);
    return ec ? absolute.lexically_normal() : folder;
}

} // namespace

std::optional<fs::path> golden_folder_containing(const fs::path& output, const fs::path& extra) {
    const fs::path folder = resolved_folder(resolved_folder(output).parent_path());
    const fs::path extra_folder = extra.empty() ? fs::path() : resolved_folder(extra);
    std::error_code ec;
    for (fs::path at = folder;; at = at.parent_path()) {
        if (at.filename() == "golden_images" || fs::exists(at / golden_marker_name, ec) ||
            (!extra_folder.empty() && at == extra_folder))
            return at;
        if (at == at.root_path() || at.empty() || at.parent_path() == at) break;
    }
    return std::nullopt;
}

void mark_golden_folder(const fs::path& folder) {
    std::error_code ec;
    const fs::path marker = folder / golden_marker_name;
    if (fs::exists(marker, ec)) return;
    constexpr std::string_view text =
        "This folder holds golden images: brougham render, compare --diff and check --report "
        "refuse to write here or below; brougham check --update rewrites them.\n";
    write_file_atomically(marker, std::as_bytes(std::span(text.data(), text.size())));
}

} // namespace brougham
