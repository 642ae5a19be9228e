#include "brougham/frames/frame_sequence.hpp"

#include <charconv>

#include "brougham/core/diagnostics.hpp"

namespace brougham {

namespace {

bool parse_int(std::string_view text, int& value) {
    if (text.empty()) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

// One piece of a pattern: literal text, or the frame-number field.
struct PatternPiece {
    std::string literal;  // when !field
    bool field = false;   // the frame number goes here
    int width = 0;        // at least this many digits
    bool zero_pad = true; // pad with '0' (else ' ')
};

// Splits the pattern into pieces; throws the documented Error for a malformed '%' or a
// second field.
std::vector<PatternPiece> parse_pattern(const std::string& pattern) {
    const auto fail = [&](const std::string& why) -> std::vector<PatternPiece> {
        throw Error("-o " + pattern + ": " + why);
    };
    std::vector<PatternPiece> pieces(1);
    int fields = 0;
    const auto add_field = [&](int width, bool zero_pad) {
        if (++fields > 1) fail("more than one frame-number field (one %04d or one run of #)");
        pieces.push_back({"", true, width, zero_pad});
        pieces.push_back({});
    };
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const char c = pattern[i];
        if (c == '#') {
            std::size_t j = i;
            while (j < pattern.size() && pattern[j] == '#') ++j;
            add_field(int(j - i), true);
            i = j - 1;
        } else if (c == '%') {
            if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
                pieces.back().literal += '%';
                ++i;
                continue;
            }
            std::size_t j = i + 1;
            const bool zero_pad = j < pattern.size() && pattern[j] == '0';
            if (zero_pad) ++j;
            int width = 0;
            while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100)
                width = width * 10 + (pattern[j++] - '0');
            if (j >= pattern.size() || pattern[j] != 'd')
                fail("only %d, %Nd or %0Nd (or a run of #) may hold the frame number; write %% "
                     "for a '%'");
            add_field(width, zero_pad);
            i = j;
        } else {
            pieces.back().literal += c;
        }
    }
    return pieces;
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
    if (frame_count > 0 && range.last >= frame_count)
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
    try {
        return parse_pattern(pattern).size() == 3;
    } catch (const Error&) {
        return false;
    }
}

void check_frame_pattern(const std::string& pattern) {
    parse_pattern(pattern);
}

std::filesystem::path frame_path(const std::string& pattern, int frame) {
    std::string out;
    for (const PatternPiece& piece : parse_pattern(pattern)) {
        if (!piece.field) {
            out += piece.literal;
            continue;
        }
        std::string number = std::to_string(frame);
        if (int(number.size()) < piece.width)
            number.insert(0, std::size_t(piece.width) - number.size(), piece.zero_pad ? '0' : ' ');
        out += number;
    }
    return out;
}

std::string suggested_frame_pattern(const std::string& output) {
    const std::filesystem::path path(output);
    const std::string stem = path.stem().string();
    const std::filesystem::path named = path.parent_path() / ((stem.empty() ? "frame" : stem) +
                                                              "_%04d" + path.extension().string());
    return named.string();
}

} // namespace brougham
