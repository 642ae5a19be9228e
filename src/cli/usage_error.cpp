// CLI11's parse errors rewritten as brougham's one-line usage errors (usage_error.hpp). CLI11
// 2.1 gives an error's class and a formatted message; the pieces a user needs (the option, the
// unexpected word) are taken from that message by its fixed wording.
#include "cli/usage_error.hpp"

#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>

#include "brougham/core/nearest_key.hpp"

namespace brougham::cli {

namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
}

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The subcommand being parsed when the error came, or null at the top level.
const CLI::App* current_subcommand(const CLI::App& root) {
    const std::vector<CLI::App*> parsed = root.get_subcommands();
    return parsed.empty() ? nullptr : parsed.back();
}

std::string command_names(const CLI::App& root) {
    std::string names;
    for (const CLI::App* sub : root.get_subcommands({}))
        names += (names.empty() ? "" : ", ") + sub->get_name();
    return names;
}

// "render: " (or nothing at the top level), and the help hint for the same place.
std::string where(const CLI::App* sub) {
    return sub ? sub->get_name() + ": " : std::string();
}
std::string help_hint(const CLI::App* sub) {
    return sub ? " (see brougham " + sub->get_name() + " --help)" : " (see brougham --help)";
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& known) {
    const std::vector<std::string_view> views(known.begin(), known.end());
    const std::optional<std::string_view> near = nearest_key(word, views);
    return near ? " (did you mean '" + std::string(*near) + "'?)" : std::string();
}

std::vector<std::string> option_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& l : option->get_lnames()) names.push_back("--" + l);
        for (const std::string& s : option->get_snames()) names.push_back("-" + s);
    }
    return names;
}

// "The following argument(s) was/were not expected: b a" → the words, in the order given
// (CLI11 lists them last first).
std::vector<std::string> unexpected_words(const std::string& message) {
    std::vector<std::string> words;
    const std::size_t colon = message.find(": ");
    std::istringstream in(colon == std::string::npos ? "" : message.substr(colon + 2));
    for (std::string w; in >> w;) words.insert(words.begin(), w);
    return words;
}

std::string describe_extras(const std::string& message, const CLI::App& root) {
    const CLI::App* sub = current_subcommand(root);
    const std::vector<std::string> words = unexpected_words(message);
    for (const std::string& w : words) {
        if (w.size() < 2 || w.front() != '-') continue; // an unknown option comes first
        const std::string name = w.substr(0, w.find('='));
        // A one-letter option is too short for a plausible "did you mean".
        return where(sub) + "unknown option '" + name + "'" +
               (name.size() > 2 ? did_you_mean(name, option_names(sub ? *sub : root))
                                : std::string()) +
               help_hint(sub);
    }
    const std::string word = words.empty() ? std::string() : words.front();
    if (!sub) {
        std::vector<std::string> commands;
        for (const CLI::App* s : root.get_subcommands({})) commands.push_back(s->get_name());
        const std::vector<std::string_view> views(commands.begin(), commands.end());
        const std::optional<std::string_view> near = nearest_key(word, views);
        return "unknown command '" + word + "' (" +
               (near ? "did you mean '" + std::string(*near) + "'? " : std::string()) +
               "commands: " + command_names(root) + ")";
    }
    return where(sub) + "unexpected argument '" + word + "'" + help_hint(sub);
}

// "--width: 1 required INT missing" and friends: the option's name, before the first ':' or
// ' ' of the message.
std::string leading_name(const std::string& message) {
    return message.substr(0, message.find_first_of(": "));
}

// "Exactly 1 option from [--a, --b,--c]" → "--a, --b, --c".
std::string bracketed(const std::string& message) {
    const std::size_t open = message.find('['), close = message.rfind(']');
    if (open == std::string::npos || close == std::string::npos || close < open) return {};
    std::istringstream in(message.substr(open + 1, close - open - 1));
    std::string list;
    for (std::string item; std::getline(in, item, ',');) {
        const std::size_t first = item.find_first_not_of(' ');
        if (first != std::string::npos) list += (list.empty() ? "" : ", ") + item.substr(first);
    }
    return list;
}

template <class Kind>
bool is(const CLI::ParseError& error) {
    return dynamic_cast<const Kind*>(&error) != nullptr;
}

} // namespace

std::string describe_parse_error(const CLI::ParseError& error, const CLI::App& root) {
    const std::string message = error.what();
    const CLI::App* sub = current_subcommand(root);
    if (is<CLI::ExtrasError>(error)) return describe_extras(message, root);
    if (is<CLI::RequiredError>(error)) {
        if (ends_with(message, " is required"))
            return where(sub) + message.substr(0, message.size() - 12) + " is required" +
                   help_hint(sub);
        if (const std::string list = bracketed(message); !list.empty())
            return where(sub) + "give exactly one of " + list + help_hint(sub);
        return where(sub) + message + help_hint(sub);
    }
    if (is<CLI::ArgumentMismatch>(error)) {
        const std::string name = leading_name(message);
        if (message.find(" missing") != std::string::npos) return name + ": needs a value";
        if (message.find("flag override") != std::string::npos) return name + ": takes no value";
        if (starts_with(message, "Expected ")) {
            const std::size_t to = message.find(" arguments to ");
            const std::string option =
                to == std::string::npos ? std::string() : message.substr(to + 14);
            return leading_name(option) + ": " + message.substr(0, to) + " values";
        }
        return message;
    }
    if (is<CLI::RequiresError>(error)) {
        const std::size_t at = message.find(" requires ");
        if (at != std::string::npos)
            return message.substr(0, at) + ": needs " + message.substr(at + 10);
    }
    if (is<CLI::ExcludesError>(error)) {
        const std::size_t at = message.find(" excludes ");
        if (at != std::string::npos)
            return message.substr(0, at) + ": cannot be combined with " + message.substr(at + 10);
    }
    if (is<CLI::ConversionError>(error)) {
        if (message.find("too many inputs for a flag") != std::string::npos ||
            message.find("Should be true/false") != std::string::npos)
            return leading_name(message) + ": takes no value";
        if (starts_with(message, "Could not convert: ")) {
            const std::string rest = message.substr(19);
            const std::size_t eq = rest.find(" = ");
            if (eq != std::string::npos)
                return rest.substr(0, eq) + ": cannot read '" + rest.substr(eq + 3) + "'";
        }
        const std::size_t value = message.find("The value "),
                          allowed = message.find(" is not an allowed value for ");
        if (value == 0 && allowed != std::string::npos)
            return message.substr(allowed + 29) + ": '" + message.substr(10, allowed - 10) +
                   "' is not allowed";
    }
    if (is<CLI::ValidationError>(error))
        return message; // "<option>: <message>" (option_checks.hpp)
    return where(sub) + message;
}

std::string no_command_message(const CLI::App& root) {
    return "no command given (one of: " + command_names(root) + "; see brougham --help)";
}

} // namespace brougham::cli
