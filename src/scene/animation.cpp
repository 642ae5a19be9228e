#include "brougham/scene/animation.hpp"

#include <optional>

#include <glm/common.hpp>

namespace brougham {

namespace {

double frame_time(const Scene& scene, int frame) {
    return scene.animation ? double(frame) / scene.animation->fps : 0.0;
}

// Interpolates one channel over the keyframes that set it; empty when none does.
template <class T, class Get, class Mix>
std::optional<T> sample_channel(const std::vector<Keyframe>& keys, double time, Get get, Mix mix) {
    const Keyframe* before = nullptr;
    const Keyframe* after = nullptr;
    for (const Keyframe& key : keys) {
        if (!get(key)) continue;
        if (key.time <= time) before = &key;
        if (key.time >= time && !after) after = &key;
    }
    if (!before && !after) return std::nullopt;
    if (!before) return *get(*after);
    if (!after || after == before) return *get(*before);
    const float u = float((time - before->time) / (after->time - before->time));
    return mix(*get(*before), *get(*after), u);
}

} // namespace

int frame_count(const Scene& scene) {
    return scene.animation ? scene.animation->frames : 1;
}

Transform transform_at_frame(const SceneObject& object, const Scene& scene, int frame) {
    Transform t = object.transform;
    const double time = frame_time(scene, frame);
    const auto lerp = [](glm::vec3 a, glm::vec3 b, float u) { return glm::mix(a, b, u); };
    if (auto p = sample_channel<glm::vec3>(
            object.keyframes, time, [](const Keyframe& k) { return k.position; }, lerp))
        t.position = *p;
    if (auto s = sample_channel<glm::vec3>(
            object.keyframes, time, [](const Keyframe& k) { return k.scale; }, lerp))
        t.scale = *s;
    if (auto q = sample_channel<Quaternion>(
            object.keyframes, time, [](const Keyframe& k) { return k.orientation; },
            [](const Quaternion& a, const Quaternion& b, float u) { return slerp(a, b, u); }))
        t.orientation = *q;

    if (object.spin && scene.animation) {
        const Quaternion local = Quaternion::from_axis_angle(
            object.spin->axis,
            float(double(object.spin->radians_per_second) / scene.animation->fps));
        Quaternion total = t.orientation;
        for (int f = 0; f < frame; ++f) {
            total = local * total; // about the world axis, after what came before
            total.renormalize_if_needed(spin_renormalize_tolerance);
        }
        t.orientation = total;
    }
    return t;
}

Scene scene_at_frame(const Scene& scene, int frame) {
    Scene posed = scene;
    for (SceneObject& object : posed.objects)
        object.transform = transform_at_frame(object, scene, frame);
    return posed;
}

} // namespace brougham
