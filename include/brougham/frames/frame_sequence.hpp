#pragma once
// Which frames of an animation a render writes, and where.
//
//   --frames A:B   the inclusive range A..B (default: every frame of the scene)
//   --shard i/n    of those, every n-th starting at the i-th (0 ≤ i < n), so n machines each
//                  given one shard render the whole range between them, each frame once
//   -o pattern     printf-style: one %d, %Nd or %0Nd conversion receives the frame number
//                  (out/frame_%04d.png); a plain name is allowed for a single frame only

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
// reversed, negative or beyond `frame_count`.
FrameRange parse_frame_range(const std::string& text, int frame_count);

// Parses "i/n"; throws Error("--shard <text>: ...") unless 0 ≤ i < n.
Shard parse_shard(const std::string& text);

// The frames of `range` that belong to `shard`, in order.
std::vector<int> frames_to_render(FrameRange range, Shard shard);

// True when the pattern holds exactly one frame-number conversion.
bool is_frame_pattern(const std::string& pattern);

// The pattern with the frame number put in. Throws Error("-o <pattern>: ...") when the
// pattern holds any '%' other than one %d / %Nd / %0Nd (write %% for a literal %).
std::filesystem::path frame_path(const std::string& pattern, int frame);

} // namespace brougham
