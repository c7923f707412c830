#include "journal/journal_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace indigologd::journal {

namespace {

std::string excerpt(const std::string& line) {
    return line.size() > 60 ? line.substr(0, 60) + "..." : line;
}

}  // namespace

JournalContents read_journal(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw JournalError("cannot read the journal " + path + ": " + std::strerror(errno));
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string data = buffer.str();

    JournalContents contents;
    std::size_t at = 0;
    long line_number = 0;
    while (at < data.size()) {
        const std::size_t end = data.find('\n', at);
        const bool complete = end != std::string::npos;
        const std::string line = data.substr(at, complete ? end - at : std::string::npos);
        at = complete ? end + 1 : data.size();
        ++line_number;
        const bool last = at >= data.size();
        nlohmann::ordered_json record;
        bool parsed = complete;
        if (parsed) {
            try {
                record = nlohmann::ordered_json::parse(line);
                parsed = record.is_object() && record.contains("kind") && record.contains("seq");
            } catch (const nlohmann::json::exception&) {
                parsed = false;
            }
        }
        if (!parsed) {
            if (last && line_number > 1) {
                contents.torn = true;
                contents.torn_excerpt = excerpt(line);
                break;
            }
            throw JournalError(path + ":" + std::to_string(line_number) + ": not a journal record: " +
                               excerpt(line));
        }
        contents.last_seq = std::max(contents.last_seq, record.value("seq", 0L));
        if (line_number == 1) {
            if (record["kind"] != "header")
                throw JournalError(path + " is not an indigologd journal (no header record)");
            contents.header = std::move(record);
        } else {
            contents.records.push_back(std::move(record));
            contents.lines.push_back(line);
        }
    }
    if (contents.header.is_null()) throw JournalError("the journal " + path + " is empty");
    return contents;
}

}  // namespace indigologd::journal
