#pragma once
// Reads a journal back (docs/journal.md): its header, then its records in
// order. A last line cut short by a crash (no newline, or not JSON) is a torn
// write: it is reported and ignored, since nothing was promised on it (the
// promise waits for the fdatasync of the whole line). A bad line anywhere
// else means the file is no journal of ours: JournalError.
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace indigologd::journal {

struct JournalError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct JournalContents {
    nlohmann::ordered_json header;                // the first record, kind "header"
    std::vector<nlohmann::ordered_json> records;  // every later record, in order
    std::vector<std::string> lines;               // their text, as written
    bool torn = false;        // a torn last line was dropped
    std::string torn_excerpt; // its first characters, for the log
    long last_seq = 0;        // seq of the last record read
};

// Throws JournalError when the file cannot be read or is not a journal.
JournalContents read_journal(const std::string& path);

}  // namespace indigologd::journal
