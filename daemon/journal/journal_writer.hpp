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
// Compaction: records appended with `retained` (the port's events, until
// they enter the history) are kept by the writer, so that compact() can
// replace the whole file by its header, one snapshot record and them.
//
// A journal that cannot be written is a fault: append/sync throw
// std::runtime_error (the run ends with exit code 3) rather than let the
// daemon promise what it could not keep.
#include <condition_variable>
#include <map>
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
    // `next_seq` is the seq of the next record appended. `retained` (seq ->
    // line) are written after `lines` and kept for compact(). The first
    // line is the header that compact() keeps. Throws std::runtime_error
    // when the file cannot be written.
    JournalWriter(const std::string& path, const std::vector<std::string>& lines, long next_seq,
                  const std::map<long, std::string>& retained = {});
    JournalWriter(const JournalWriter&) = delete;
    JournalWriter& operator=(const JournalWriter&) = delete;
    ~JournalWriter();

    // Appends one record {"seq":N,"kind":KIND, ...fields}; returns N. Not
    // durable before sync(N). `retained`: compact() keeps it until
    // release(N). Any thread.
    long append(const std::string& kind, const nlohmann::ordered_json& fields, bool retained = false);
    // The same for a record whose fields are JSON text already (`,"k":v...`,
    // the cycle's hot records, written by hand: no DOM per step).
    long append_fields_text(const std::string& kind, const std::string& fields_text, bool retained = false);
    // The retained record `seq` is no longer needed after a compaction.
    void release(long seq);
    // Replaces the file, atomically, by the header, the record {"seq":N,
    // "kind":KIND, ...fields} and the retained records; durable on return,
    // with everything appended before (the records not retained are
    // dropped: the new record stands for them). Returns N. Throws
    // std::runtime_error when the new file cannot be written: the old one
    // is then left as it was, and so is every record not yet written.
    long compact(const std::string& kind, const nlohmann::ordered_json& fields);
    // Bytes in the file (as written so far) and records appended since the
    // last compaction (or since the file was made).
    long size_bytes() const;
    long appended_since_compaction() const;
    // Blocks until every record up to `seq` is on stable storage. Any thread.
    void sync(long seq);
    // Writes what was appended to the file, without fdatasync: it outlives
    // a crash of the process (the kernel has it), not a power cut. Skipped
    // while another thread syncs (that thread writes it soon). Any thread.
    void write_out();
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
    std::string header_;   // the first line, kept by compact()
    std::map<long, std::string> retained_;  // seq -> line, kept by compact()
    long written_bytes_ = 0;
    long base_seq_ = 0;    // the last seq of the file compact() (or the constructor) wrote
};

}  // namespace indigologd::journal
