#include "brougham/frames/frame_sequence.hpp"

#include <charconv>
#include <cstdio>

#include "brougham/core/diagnostics.hpp"

namespace brougham {

namespace {

bool parse_int(std::string_view text, int& value) {
    if (text.empty()) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

// Scans the pattern; returns the number of frame conversions, or −1 for a malformed '%'.
// Fills `width` and `zero_pad` from the (last) conversion.
int scan_pattern(const std::string& pattern, int& width, bool& zero_pad) {
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        zero_pad = j < pattern.size() && pattern[j] == '0';
        if (zero_pad) ++j;
        width = 0;
        while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100)
            width = width * 10 + (pattern[j++] - '0');
        if (j >= pattern.size() || pattern[j] != 'd') return -1;
        ++conversions;
        i = j;
    }
    return conversions;
}

} // namespace

FrameRange parse_frame_range(const std::string& text, int frame_count) {
    const auto fail = [&](const std::string& why) -> FrameRange {
        throw Error("--frames " + text + ": " + why);
    };
    FrameRange range;
    const std::size_t colon = text.find(':');
    const std::string_view all(text);
    if (colon == std::string::npos) {
        if (!parse_int(all, range.first)) fail("expected A:B (an inclusive range of frames)");
        range.last = range.first;
    } else if (!parse_int(all.substr(0, colon), range.first) ||
               !parse_int(all.substr(colon + 1), range.last)) {
        fail("expected A:B (an inclusive range of frames)");
    }
    if (range.first < 0) fail("frames start at 0");
    if (range.last < range.first) fail("the range is reversed");
    if (range.last >= frame_count)
        fail("the scene has " + std::to_string(frame_count) + " frame" +
             (frame_count == 1 ? "" : "s") + " (0:" + std::to_string(frame_count - 1) + ")");
    return range;
}

Shard parse_shard(const std::string& text) {
    Shard shard;
    const std::size_t slash = text.find('/');
    const std::string_view all(text);
    if (slash == std::string::npos || !parse_int(all.substr(0, slash), shard.index) ||
        !parse_int(all.substr(slash + 1), shard.count))
        throw Error("--shard " + text + ": expected i/n, e.g. 0/4");
    if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
        throw Error("--shard " + text + ": needs 0 <= i < n");
    return shard;
}

std::vector<int> frames_to_render(FrameRange range, Shard shard) {
    std::vector<int> frames;
    for (int f = range.first + shard.index; f <= range.last; f += shard.count) frames.push_back(f);
    return frames;
}

bool is_frame_pattern(const std::string& pattern) {
    int width = 0;
    bool zero_pad = false;
    return scan_pattern(pattern, width, zero_pad) == 1;
}

std::filesystem::path frame_path(const std::string& pattern, int frame) {
    int width = 0;
    bool zero_pad = false;
    const int conversions = scan_pattern(pattern, width, zero_pad);
    if (conversions < 0)
        throw Error("-o " + pattern + ": only %d, %Nd or %0Nd (and %% for '%') are allowed");
    if (conversions > 1) throw Error("-o " + pattern + ": more than one frame number");
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            out += pattern[i];
            continue;
        }
        if (pattern[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        std::string number = std::to_string(frame);
        if (int(number.size()) < width)
            number.insert(0, std::size_t(width) - number.size(), zero_pad ? '0' : ' ');
        out += number;
        i = pattern.find('d', i);
    }
    return out;
}

} // namespace brougham
