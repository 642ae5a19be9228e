// Animation: keyframes (slerp/lerp), spin (the tutorial's incremental total = local * total),
// and frame selection for --frames / --shard / -o patterns.

#include "brougham/scene/animation.hpp"

#include <gtest/gtest.h>

#include "brougham/core/diagnostics.hpp"
#include "brougham/frames/frame_sequence.hpp"

using namespace brougham;

namespace {

Scene animated_scene(double fps, int frames) {
    Scene scene;
    scene.animation = AnimationSettings{fps, frames};
    scene.objects.emplace_back();
    return scene;
}

} // namespace

TEST(AnimationKeyframes, OrientationIsTheSlerpOfTheSurroundingKeys) {
    Scene scene = animated_scene(10, 11);
    const Quaternion a = Quaternion::from_axis_angle({0, 1, 0}, 0.2f);
    const Quaternion b = Quaternion::from_axis_angle({1, 1, 0}, 2.0f);
    Keyframe k0, k1;
    k0.time = 0.0, k0.orientation = a;
    k1.time = 1.0, k1.orientation = b;
    scene.objects[0].keyframes = {k0, k1};
    for (int frame = 0; frame <= 10; ++frame) {
        const Quaternion expected = slerp(a, b, float(frame) / 10.0f);
        const Quaternion got = transform_at_frame(scene.objects[0], scene, frame).orientation;
        // The time → fraction arithmetic may differ from float(frame) / 10 in the last bit.
        EXPECT_NEAR(got.w, expected.w, 1e-6f) << "frame " << frame;
        EXPECT_NEAR(got.x, expected.x, 1e-6f) << "frame " << frame;
        EXPECT_NEAR(got.y, expected.y, 1e-6f) << "frame " << frame;
        EXPECT_NEAR(got.z, expected.z, 1e-6f) << "frame " << frame;
    }
}

TEST(AnimationKeyframes, ChannelsHoldBeforeTheFirstAndAfterTheLastKey) {
    Scene scene = animated_scene(1, 10);
    Keyframe k0, k1;
    k0.time = 2, k0.position = glm::vec3(1, 0, 0);
    k1.time = 4, k1.position = glm::vec3(3, 0, 0), k1.scale = glm::vec3(2);
    scene.objects[0].keyframes = {k0, k1};
    EXPECT_EQ(transform_at_frame(scene.objects[0], scene, 0).position, glm::vec3(1, 0, 0));
    EXPECT_EQ(transform_at_frame(scene.objects[0], scene, 3).position, glm::vec3(2, 0, 0));
    EXPECT_EQ(transform_at_frame(scene.objects[0], scene, 9).position, glm::vec3(3, 0, 0));
    // Only k1 sets scale: it holds everywhere.
    EXPECT_EQ(transform_at_frame(scene.objects[0], scene, 0).scale, glm::vec3(2));
}

TEST(AnimationSpin, FrameFIsFIncrementalStepsAboutTheWorldAxis) {
    Scene scene = animated_scene(24, 49);
    scene.objects[0].transform.orientation = Quaternion::from_axis_angle({1, 0, 0}, 0.5f);
    scene.objects[0].spin = Spin{{0, 1, 0}, 3.14159265f}; // 180°/s: 360° at frame 48
    const Quaternion local = Quaternion::from_axis_angle({0, 1, 0}, 3.14159265f / 24.0f);
    Quaternion total = scene.objects[0].transform.orientation;
    for (int frame = 0; frame <= 48; ++frame) {
        EXPECT_EQ(transform_at_frame(scene.objects[0], scene, frame).orientation, total);
        total = local * total;
        total.renormalize_if_needed(spin_renormalize_tolerance);
    }
    // A whole turn is q → −q (the same rotation): the matrices agree.
    const glm::mat3 start = transform_at_frame(scene.objects[0], scene, 0).orientation.to_mat3();
    const glm::mat3 turned = transform_at_frame(scene.objects[0], scene, 48).orientation.to_mat3();
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(start[c][r], turned[c][r], 1e-5f);
}

TEST(FrameSequence, RangesShardsAndPatterns) {
    EXPECT_EQ(parse_frame_range("0:59", 60).last, 59);
    EXPECT_EQ(parse_frame_range("7", 60).first, 7);
    EXPECT_THROW(parse_frame_range("0:60", 60), Error);
    EXPECT_THROW(parse_frame_range("5:2", 60), Error);
    EXPECT_THROW(parse_frame_range("a:b", 60), Error);
    EXPECT_EQ(frames_to_render({0, 9}, parse_shard("1/3")), (std::vector<int>{1, 4, 7}));
    EXPECT_THROW(parse_shard("3/3"), Error);
    EXPECT_EQ(frame_path("out/frame_%04d.png", 12), "out/frame_0012.png");
    EXPECT_EQ(frame_path("f%d_100%%.png", 3), "f3_100%.png");
    EXPECT_FALSE(is_frame_pattern("frame.png"));
    EXPECT_THROW(frame_path("f_%s.png", 1), Error);
}

TEST(FrameSequence, ShardsTogetherCoverTheRangeExactlyOnce) {
    std::vector<int> all;
    for (int i = 0; i < 3; ++i)
        for (int f : frames_to_render({5, 40}, {i, 3})) all.push_back(f);
    std::sort(all.begin(), all.end());
    std::vector<int> expected;
    for (int f = 5; f <= 40; ++f) expected.push_back(f);
    EXPECT_EQ(all, expected);
}
