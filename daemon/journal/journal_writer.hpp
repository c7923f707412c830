#pragma once
// The write-ahead journal's file (docs/journal.md): one JSON object per line,
// appended, and made durable with fdatasync before the daemon promises
// anything (an action sent to a device, an event answered `ok`).
//
// Appending only buffers the line; sync(seq) makes every line up to seq
// durable. Group commit: when several threads (the cycle, the exogenous
// port) wait at once, one of them writes and fdatasyncs for all, so one
// fdatasync covers every record appended before it.
//
// A journal that cannot be written is a fault: append/sync throw
// std::runtime_error (the run ends with exit code 3) rather than let the
// daemon promise what it could not keep.
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace indigologd::journal {

class JournalWriter {
public:
    // Opens (creates) `path` and replaces its content with `lines` (each a
    // complete record without its newline), atomically: written to
    // `path.tmp`, fdatasynced, renamed over `path`, the directory fsynced.
    // `next_seq` is the seq of the next record appended. Throws
    // std::runtime_error when the file cannot be written.
    JournalWriter(const std::string& path, const std::vector<std::string>& lines, long next_seq);
    JournalWriter(const JournalWriter&) = delete;
    JournalWriter& operator=(const JournalWriter&) = delete;
    ~JournalWriter();

    // Appends one record {"seq":N,"kind":KIND, ...fields}; returns N. Not
    // durable before sync(N). Any thread.
    long append(const std::string& kind, const nlohmann::ordered_json& fields);
    // Blocks until every record up to `seq` is on stable storage. Any thread.
    void sync(long seq);
    // append + sync.
    long append_durable(const std::string& kind, const nlohmann::ordered_json& fields);

    // How many fdatasync calls were made (group commit shows here).
    long syncs() const;
    const std::string& path() const { return path_; }

    // A record's line as the journal writes it (no newline): shared with the
    // reader's rewrite so that both spell records the same way.
    static std::string line_of(long seq, const std::string& kind, const nlohmann::ordered_json& fields);

private:
    std::string path_;
    int fd_ = -1;
    mutable std::mutex mutex_;
    std::condition_variable synced_changed_;
    std::string buffer_;   // appended, not yet written
    long next_seq_ = 1;
    long appended_ = 0;    // seq of the last record appended
    long synced_ = 0;      // seq of the last record durable
    bool syncing_ = false; // a thread is writing and fdatasyncing for all
    long syncs_ = 0;
    std::string failure_;  // once set, every call throws it
};

}  // namespace indigologd::journal
