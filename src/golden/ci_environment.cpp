#include "brougham/golden/ci_environment.hpp"

#include <cctype>
#include <cstdlib>

namespace brougham {

bool ci_value_counts(const char* value) {
    if (!value || !*value) return false;
    std::string lower;
    for (const char* c = value; *c; ++c)
        lower += char(std::tolower(static_cast<unsigned char>(*c)));
    return lower != "false" && lower != "0";
}

std::string ci_server_variable(const EnvironmentLookup& lookup) {
    for (const char* name : ci_variables) {
        const char* value = lookup ? lookup(name) : std::getenv(name);
        if (ci_value_counts(value)) return std::string(name) + "=" + value;
    }
    return {};
}

} // namespace brougham
