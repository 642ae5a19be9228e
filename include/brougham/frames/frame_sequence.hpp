#pragma once
// Which frames of an animation a render writes, and where.
//
//   --frames A:B   the inclusive range A..B (default: every frame of the scene)
//   --shard i/n    of those, every n-th starting at the i-th (0 ≤ i < n), so n machines each
//                  given one shard render the whole range between them, each frame once
//   -o pattern     one frame-number field receives the frame number, for any range, a single
//                  frame included (so one render-farm task per frame writes its own file):
//                    %d, %Nd, %0Nd   printf's forms: at least N digits, space- or zero-padded
//                    #…#             Blender's: a run of N '#' is N digits, zero-padded
//                  and %% is a literal '%'. brougham reads the pattern itself (it never
//                  reaches printf), so any other '%' is an error, and so is a second field. A
//                  name without a field is allowed for a single frame only.

#include <filesystem>
#include <string>
#include <vector>

namespace brougham {

struct FrameRange {
    int first = 0, last = 0; // inclusive
};

struct Shard {
    int index = 0, count = 1;
};

// Parses "A:B" (or "A" for one frame); throws Error("--frames <text>: ...") when malformed,
// reversed or negative, or (frame_count > 0) beyond `frame_count`.
FrameRange parse_frame_range(const std::string& text, int frame_count);

// Parses "i/n"; throws Error("--shard <text>: ...") unless 0 ≤ i < n.
Shard parse_shard(const std::string& text);

// The frames of `range` that belong to `shard`, in order.
std::vector<int> frames_to_render(FrameRange range, Shard shard);

// True when the pattern holds exactly one frame-number field (and nothing malformed).
bool is_frame_pattern(const std::string& pattern);

// Throws Error("-o <pattern>: ...") when the pattern holds a '%' that is not %%, %d, %Nd or
// %0Nd, or more than one frame-number field.
void check_frame_pattern(const std::string& pattern);

// The pattern with the frame number put in, and each %% as '%' (check_frame_pattern's errors
// when malformed; a pattern without a field comes back with only its %% replaced).
std::filesystem::path frame_path(const std::string& pattern, int frame);

// A pattern for a name that has none, for the message that asks for one:
// "out/frame.png" → "out/frame_%04d.png", "f.exr" → "f_%04d.exr".
std::string suggested_frame_pattern(const std::string& output);

} // namespace brougham
