#include "brougham/core/file_ledger.hpp"

#include <sys/stat.h>

#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/diagnostics.hpp"

namespace brougham {

std::optional<FileIdentity> file_identity(const std::filesystem::path& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return std::nullopt;
    return FileIdentity{static_cast<std::uint64_t>(info.st_dev),
                        static_cast<std::uint64_t>(info.st_ino)};
}

FileLedger::Entry FileLedger::entry_of(const std::filesystem::path& path, const std::string& role) {
    Entry entry;
    entry.path = path;
    entry.role = role;
    entry.file = file_identity(path);
    std::filesystem::path folder = path.parent_path();
    if (folder.empty()) folder = ".";
    entry.folder = file_identity(folder);
    entry.name = path.filename().string();
    return entry;
}

bool FileLedger::matches(const Entry& e, const Entry& probe) {
    if (probe.file && e.file && *probe.file == *e.file) return true;
    return probe.folder && e.folder && *probe.folder == *e.folder && !probe.name.empty() &&
           probe.name == e.name;
}

const FileLedger::Entry* FileLedger::find(const std::vector<Entry>& entries, const Entry& probe) {
    for (const Entry& e : entries)
        if (matches(e, probe)) return &e;
    return nullptr;
}

void FileLedger::add_input(const std::filesystem::path& path, const std::string& role) {
    inputs_.push_back(entry_of(path, role));
}

void FileLedger::add_input(const std::filesystem::path& path, const std::string& role,
                           const FileIdentity& identity) {
    Entry entry = entry_of(path, role);
    entry.file = identity;
    inputs_.push_back(std::move(entry));
}

void FileLedger::add_output(const std::filesystem::path& path, const std::string& role) {
    outputs_.push_back(entry_of(path, role));
}

const FileLedger::Entry* FileLedger::input_at(const std::filesystem::path& output) const {
    return find(inputs_, entry_of(output, ""));
}

const FileLedger::Entry* FileLedger::output_at(const std::filesystem::path& input) const {
    return find(outputs_, entry_of(input, ""));
}

void FileLedger::check_output(const std::filesystem::path& output, const std::string& prefix,
                              const std::string& allowed_role) const {
    const Entry probe = entry_of(output, "");
    for (const Entry& input : inputs_) {
        if (!allowed_role.empty() && input.role == allowed_role) continue;
        if (matches(input, probe))
            throw Error(prefix + ": refusing to overwrite " + input.role);
    }
}

void FileLedger::check_input(const std::filesystem::path& input, const std::string& what) const {
    if (const Entry* output = output_at(input))
        throw Error(FileLoc{input.string()}, "cannot read " + what + ": it is " + output->role +
                                                 " this run wrote (" + output->path.string() + ")");
}

RegularFile read_input(const std::filesystem::path& path, std::string_view what,
                       const std::string& role, const Diagnostics& diagnostics,
                       std::uint64_t max_bytes) {
    if (FileLedger* ledger = diagnostics.ledger()) ledger->check_input(path, std::string(what));
    const AllocationBudget* budget = diagnostics.budget();
    if (budget && budget->left() < max_bytes) max_bytes = budget->left();
    RegularFile file = read_regular_file(path, what, max_bytes);
    if (FileLedger* ledger = diagnostics.ledger()) ledger->add_input(path, role, file.identity);
    return file;
}

} // namespace brougham
