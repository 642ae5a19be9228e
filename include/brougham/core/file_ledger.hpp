#pragma once
// The files one command reads and writes, by identity, so that no output is ever one of its
// inputs and no output of the run is read back as an input (docs/robustness.md, "Safe
// outputs").
//
// Every input is recorded as it is read (the scene, each OBJ and MTL, each texture, each
// golden, compare's two images) under two identities: the file's device and inode after
// following links (regular_file.hpp), which catches hard links, symlinks and `..` spellings,
// and its directory entry, the identity of its folder plus its name. An output is refused when
// it matches an input by either: an existing output by its inode, one that does not exist yet
// by its folder and name. Outputs the command has written are recorded too, and reading one of
// them back as an input is refused. Not thread-safe: a command loads its inputs on one thread.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "brougham/core/regular_file.hpp"

namespace brougham {

// The identity of `path` after following links, when it exists.
std::optional<FileIdentity> file_identity(const std::filesystem::path& path);

class FileLedger {
public:
    struct Entry {
        std::filesystem::path path; // as the command named it
        std::string role; // what it is to the command: "the scene file", "a texture the scene
                          // uses", "a golden image", ... (messages say "refusing to overwrite
                          // <role>")
        std::optional<FileIdentity> file;
        std::optional<FileIdentity> folder; // the folder holding the entry
        std::string name;                   // the entry's name in that folder
    };

    // Records `path` as an input with `role` (also when it does not exist: a later output of
    // that name then still matches by folder and name).
    void add_input(const std::filesystem::path& path, const std::string& role);
    // The same with the identity the read saw (RegularFile::identity).
    void add_input(const std::filesystem::path& path, const std::string& role,
                   const FileIdentity& identity);

    // Records `path` as written by this command.
    void add_output(const std::filesystem::path& path, const std::string& role);

    // The input `output` would overwrite, if any.
    const Entry* input_at(const std::filesystem::path& output) const;
    // The output of this command `input` would read back, if any.
    const Entry* output_at(const std::filesystem::path& input) const;

    // Throws Error("<prefix>: refusing to overwrite <role>") when `output` is an input, other
    // than one recorded as `allowed_role` (check --update replaces its own goldens).
    void check_output(const std::filesystem::path& output, const std::string& prefix,
                      const std::string& allowed_role = "") const;
    // Throws Error located at `input`, "cannot read <what>: it is <role> this run wrote
    // (<path>)" when `input` is one of this command's outputs.
    void check_input(const std::filesystem::path& input, const std::string& what) const;

    const std::vector<Entry>& inputs() const { return inputs_; }

private:
    static Entry entry_of(const std::filesystem::path& path, const std::string& role);
    static bool matches(const Entry& entry, const Entry& probe);
    static const Entry* find(const std::vector<Entry>& entries, const Entry& probe);

    std::vector<Entry> inputs_;
    std::vector<Entry> outputs_;
};

class Diagnostics;

// Reads an input the way every loader does: refused when it is an output of this command,
// read by read_regular_file (at most the memory budget left, when there is a budget), and
// recorded in the ledger as `role`; both guards come from `diagnostics` (diagnostics.hpp) and
// are skipped when it carries none. `what` names the file in messages as read_regular_file's.
// `max_bytes` is the caller's own limit for this kind of file, if it has one.
RegularFile read_input(const std::filesystem::path& path, std::string_view what,
                       const std::string& role, const Diagnostics& diagnostics,
                       std::uint64_t max_bytes = no_size_limit);

} // namespace brougham
