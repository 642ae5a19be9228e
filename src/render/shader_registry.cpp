#include "brougham/render/shader_registry.hpp"

#include <stdexcept>

#include "brougham/shading/blinn_phong_shader.hpp"
#include "brougham/shading/lambert_shader.hpp"
#include "brougham/shading/normals_shader.hpp"
#include "brougham/shading/unlit_shader.hpp"

namespace brougham {

// The built-in shaders, each made from the material as the scene renderer has always made it,
// so the images are the same bits whichever way the renderer reaches them.
ShaderRegistry::ShaderRegistry() {
    add(std::string(shading_names::unlit), {}, [](const ShaderInputs& in) {
        return UnlitShader{in.clip_from_object, in.material.diffuse, in.maps};
    });
    add(std::string(shading_names::lambert), {}, [](const ShaderInputs& in) {
        return LambertShader{in.clip_from_object, in.normal_matrix,     in.material.diffuse,
                             in.lights,           in.world_from_object, in.maps};
    });
    add(std::string(shading_names::blinn_phong), {}, [](const ShaderInputs& in) {
        return BlinnPhongShader{in.clip_from_object,
                                in.world_from_object,
                                in.normal_matrix,
                                in.camera_position,
                                in.material.diffuse,
                                in.material.specular,
                                in.material.shininess,
                                in.lights,
                                in.maps};
    });
    alias(std::string(shading_names::blinn_phong_alias), shading_names::blinn_phong);
    add(std::string(shading_names::normals), {}, [](const ShaderInputs& in) {
        return NormalsShader{in.clip_from_object, in.normal_matrix, in.maps};
    });
}

ShaderRegistry& ShaderRegistry::add_draws(std::string name, ShaderSchema schema,
                                          std::shared_ptr<const ShaderDraws> draws) {
    catalog_.add(name, std::move(schema)); // throws before anything is kept
    draws_.emplace_back(std::move(name), std::move(draws));
    return *this;
}

ShaderRegistry& ShaderRegistry::alias(std::string alias, std::string_view name) {
    catalog_.add_alias(std::move(alias), name);
    return *this;
}

const ShaderDraws* ShaderRegistry::find(std::string_view name) const {
    const std::optional<std::string_view> own = catalog_.canonical(name);
    if (!own) return nullptr;
    for (const auto& [registered, draws] : draws_)
        if (registered == *own) return draws.get();
    return nullptr;
}

} // namespace brougham
