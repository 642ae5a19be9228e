// Uses brougham's public quaternion and camera API from the installed package: orients an object
// with the tutorial's incremental rule, places a camera and projects the object's corner. Prints
// the result and exits 0 when the numbers are what the maths says (non-zero otherwise), so CI
// can run it.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <brougham/camera.hpp>
#include <brougham/quaternion.hpp>
#include <brougham/transform.hpp>

int main() {
    using brougham::Camera;
    using brougham::Quaternion;
    constexpr float pi = std::numbers::pi_v<float>;

    // 90 steps of 1° about +y, the tutorial's `total = local * total`, renormalized as it drifts.
    const Quaternion local = Quaternion::from_axis_angle({0, 1, 0}, pi / 180);
    Quaternion total = Quaternion::identity();
    for (int i = 0; i < 90; ++i) {
        total = local * total;
        total.renormalize_if_needed(1e-5f);
    }
    // A quarter turn about y takes +x to −z.
    const glm::vec3 x_turned = total.rotate({1, 0, 0});
    std::printf("orientation (w, x, y, z) = (%.6f, %.6f, %.6f, %.6f); +x -> (%.6f, %.6f, %.6f)\n",
                total.w, total.x, total.y, total.z, x_turned.x, x_turned.y, x_turned.z);

    brougham::Transform object;
    object.orientation = total;
    object.position = {0, 0, -1};

    const Camera camera = Camera::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
    const float aspect = 16.0f / 9.0f;
    const glm::vec4 clip =
        camera.clip_from_world(aspect) * object.world_from_object() * glm::vec4(1, 0, 0, 1);
    // The corner lands at world (0, 0, −2): 6 units straight ahead, so at the image centre.
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    std::printf("object +x corner in NDC: (%.6f, %.6f, %.6f)\n", ndc.x, ndc.y, ndc.z);

    const bool ok = std::fabs(x_turned.z + 1) < 1e-4f && std::fabs(ndc.x) < 1e-4f &&
                    std::fabs(ndc.y) < 1e-4f && ndc.z > -1 && ndc.z < 1;
    std::printf("%s\n", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
