#include "brougham/core/diagnostics.hpp"

#include <utility>

namespace brougham {

std::string FileLoc::to_string() const {
    std::string s = file;
    if (line > 0) {
        s += ':' + std::to_string(line);
        if (column > 0) s += ':' + std::to_string(column);
    }
    return s;
}

namespace {
std::string located(const FileLoc& where, const std::string& message) {
    const std::string loc = where.to_string();
    return loc.empty() ? message : loc + ": " + message;
}
} // namespace

Error::Error(FileLoc where, const std::string& message)
    : std::runtime_error(located(where, message))
    , where_(std::move(where))
    , message_(message) {}

Error::Error(const std::string& message)
    : std::runtime_error(message)
    , message_(message) {}

void Diagnostics::warn(const FileLoc& where, const std::string& message) {
    if (strict_) throw Error(where, message + " (an error under --strict)");
    warnings_.push_back(located(where, message));
}

void Diagnostics::warn(const std::string& message) {
    warn(FileLoc{}, message);
}

std::vector<std::string> Diagnostics::take_warnings() {
    return std::exchange(warnings_, {});
}

} // namespace brougham
