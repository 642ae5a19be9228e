#pragma once
// Loads each texture file once: materials and objects naming the same file (and colour space)
// share one Texture. A cache belongs to its caller (one per scene load); no global state.
//
// A texture that cannot be used (missing file, corrupt data, unsupported format) is reported
// to Diagnostics as "<file>: cannot read texture: <reason> (drawn as a magenta/black checker)"
// — an Error under --strict — and the shared fallback checker is returned instead, so the
// problem shows in the image. A failed file is reported once, however many materials use it.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "brougham/assets/texture.hpp"
#include "brougham/core/diagnostics.hpp"

namespace brougham {

class TextureCache {
public:
    // The texture for `file` in `space`, loaded on first use. `referrer` names where the path
    // was written (an MTL or a scene key) and is added to the message when known.
    std::shared_ptr<const Texture> load(const std::filesystem::path& file, ColorSpace space,
                                        Diagnostics& diagnostics, const FileLoc& referrer = {});

    // The magenta/black checker (one shared instance per cache).
    std::shared_ptr<const Texture> fallback();

    // Files actually read (successfully or not): tests check "loaded once" with it.
    int files_read() const { return files_read_; }

private:
    std::map<std::pair<std::string, ColorSpace>, std::shared_ptr<const Texture>> textures_;
    std::shared_ptr<const Texture> fallback_;
    int files_read_ = 0;
};

} // namespace brougham
