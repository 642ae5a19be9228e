#pragma once
// Errors and warnings that point at the spot: `file:line:col: what`.
//
// Library code reports bad input by throwing brougham::Error (with the location it knows) and
// tolerable defects through a Diagnostics sink passed in by the caller. There is no global
// state: the command line owns the sink and decides where messages go.
//
// The sink also carries the command's guards on what loading may do, when the command gives
// them: the ledger of files read and written (file_ledger.hpp), which every loader records
// its inputs in, and the memory budget (allocation_budget.hpp), which every loader reserves
// from before a large allocation. Every loader already receives the sink, so the guards reach
// each of them without a parameter of their own.

#include <stdexcept>
#include <string>
#include <vector>

namespace brougham {

class FileLedger;
class AllocationBudget;

// A position in an input file; line and column are 1-based, 0 when unknown.
struct FileLoc {
    std::string file;
    int line = 0;
    int column = 0;

    // "file", "file:line" or "file:line:col", whichever is known.
    std::string to_string() const;
};

// Bad input or a failed operation. what() is "<file>[:<line>[:<col>]]: <message>".
class Error : public std::runtime_error {
public:
    Error(FileLoc where, const std::string& message);
    explicit Error(const std::string& message); // no location (an argument, say)
    const FileLoc& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    FileLoc where_;
    std::string message_;
};

// Collects warnings. Under `strict`, a warning is an Error instead.
class Diagnostics {
public:
    explicit Diagnostics(bool strict = false)
        : strict_(strict) {}

    // Records "<loc>: <message>" (or throws Error under strict).
    void warn(const FileLoc& where, const std::string& message);
    void warn(const std::string& message); // no location

    bool strict() const { return strict_; }

    // The command's guards (see above); null when the command tracks none.
    void set_guards(FileLedger* ledger, AllocationBudget* budget) {
        ledger_ = ledger;
        budget_ = budget;
    }
    FileLedger* ledger() const { return ledger_; }
    AllocationBudget* budget() const { return budget_; }
    const std::vector<std::string>& warnings() const { return warnings_; }

    // Returns the warnings recorded since the last call and forgets them (the CLI prints them
    // as they come).
    std::vector<std::string> take_warnings();

private:
    bool strict_;
    std::vector<std::string> warnings_;
    FileLedger* ledger_ = nullptr;
    AllocationBudget* budget_ = nullptr;
};

} // namespace brougham
