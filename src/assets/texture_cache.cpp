#include "brougham/assets/texture_cache.hpp"

#include <system_error>

namespace brougham {

std::shared_ptr<const Texture> TextureCache::fallback() {
    if (!fallback_) fallback_ = std::make_shared<const Texture>(Texture::missing_checker());
    return fallback_;
}

std::shared_ptr<const Texture> TextureCache::load(const std::filesystem::path& file,
                                                  ColorSpace space, Diagnostics& diagnostics,
                                                  const FileLoc& referrer) {
    // Key by the normalized absolute path, so "a/../t.png" and "t.png" are one texture.
    std::error_code ec;
    std::filesystem::path key = std::filesystem::weakly_canonical(file, ec);
    if (ec) key = std::filesystem::absolute(file, ec).lexically_normal();
    const auto slot = std::make_pair(key.string(), space);
    if (const auto found = textures_.find(slot); found != textures_.end()) return found->second;

    ++files_read_;
    std::shared_ptr<const Texture> texture;
    try {
        texture = std::make_shared<const Texture>(load_texture(file, space, diagnostics));
    } catch (const std::bad_alloc&) {
        textures_[slot] = fallback();
        std::string message = "cannot read texture: out of memory decoding it";
        if (!diagnostics.strict()) message += " (drawn as a magenta/black checker)";
        diagnostics.warn(FileLoc{file.string()}, message);
        return fallback();
    } catch (const Error& error) {
        // Remember the failure first: under --strict warn() throws.
        textures_[slot] = fallback();
        std::string message = error.message();
        if (!diagnostics.strict()) message += " (drawn as a magenta/black checker)";
        if (!referrer.file.empty()) message += "; named at " + referrer.to_string();
        diagnostics.warn(error.where(), message);
        return fallback();
    }
    textures_[slot] = texture;
    return texture;
}

} // namespace brougham
