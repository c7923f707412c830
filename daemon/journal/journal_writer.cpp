#include "journal/journal_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace indigologd::journal {

namespace {

void write_fd(int fd, const std::string& data) {
    const char* p = data.data();
    std::size_t left = data.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw std::system_error(errno, std::generic_category());
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
}

// The rename is durable only once the directory entry is.
void sync_directory(const std::string& path) {
    std::string dir = std::filesystem::path(path).parent_path().string();
    if (dir.empty()) dir = ".";
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return;  // not fatal: the data itself is synced
    ::fsync(fd);
    ::close(fd);
}

// Writes `data` to `path`.tmp, syncs it and renames it over `path`: the
// file is the old one or the new one, whatever happens.
void replace_file(const std::string& path, const std::string& data) {
    const std::string tmp = path + ".tmp";
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot open the journal " + tmp + ": " + std::strerror(errno));
    try {
        write_fd(fd, data);
        if (::fdatasync(fd) != 0) throw std::system_error(errno, std::generic_category());
    } catch (const std::system_error& error) {
        ::close(fd);
        ::unlink(tmp.c_str());
        throw std::runtime_error("cannot write the journal " + tmp + ": " + error.code().message());
    }
    ::close(fd);
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(tmp.c_str());
        throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(error));
    }
    sync_directory(path);
}

// `,"key":value...` of `fields` (an object), nothing for none.
std::string fields_text_of(const nlohmann::ordered_json& fields) {
    if (fields.empty()) return std::string();
    // Term texts come from Prolog and the network: a bad byte must not stop the journal.
    std::string text = fields.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    text.front() = ',';
    text.pop_back();
    return text;
}

// The one place a record's line is put together: seq and kind first.
std::string record_line(long seq, const std::string& kind, const std::string& fields_text) {
    std::string line;
    line.reserve(fields_text.size() + kind.size() + 32);
    line.append("{\"seq\":").append(std::to_string(seq)).append(",\"kind\":\"");
    line.append(kind);  // one of ours: no escaping needed
    line.append("\"").append(fields_text).append("}");
    return line;
}

}  // namespace

std::string JournalWriter::line_of(long seq, const std::string& kind, const nlohmann::ordered_json& fields) {
    return record_line(seq, kind, fields_text_of(fields));
}

JournalWriter::JournalWriter(const std::string& path, const std::vector<std::string>& lines, long next_seq,
                             const std::map<long, std::string>& retained)
    : path_(path),
      next_seq_(next_seq),
      appended_(next_seq - 1),
      synced_(next_seq - 1),
      header_(lines.empty() ? std::string() : lines.front()),
      retained_(retained),
      base_seq_(next_seq - 1) {
    std::string data;
    for (const std::string& line : lines) data += line + '\n';
    for (const auto& [seq, line] : retained) data += line + '\n';
    replace_file(path, data);
    written_bytes_ = static_cast<long>(data.size());
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error("cannot open the journal " + path + ": " + std::strerror(errno));
}

JournalWriter::~JournalWriter() {
    try {
        sync(appended_);
    } catch (const std::exception&) {
        // Already reported by the call that met the failure.
    }
    if (fd_ >= 0) ::close(fd_);
}

long JournalWriter::append(const std::string& kind, const nlohmann::ordered_json& fields, bool retained) {
    return append_fields_text(kind, fields_text_of(fields), retained);  // formatted outside the lock
}

long JournalWriter::append_fields_text(const std::string& kind, const std::string& fields_text, bool retained) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_.empty()) throw std::runtime_error(failure_);
    const long seq = next_seq_++;
    std::string line = record_line(seq, kind, fields_text);
    buffer_ += line;
    buffer_ += '\n';
    if (retained) retained_.emplace(seq, std::move(line));
    appended_ = seq;
    return seq;
}

void JournalWriter::release(long seq) {
    std::lock_guard<std::mutex> lock(mutex_);
    retained_.erase(seq);
}

long JournalWriter::compact(const std::string& kind, const nlohmann::ordered_json& fields) {
    const std::string fields_text = fields_text_of(fields);
    std::unique_lock<std::mutex> lock(mutex_);
    if (!failure_.empty()) throw std::runtime_error(failure_);
    // Not while another thread writes to the old file: its lines would be
    // lost with it (they are in the new file if retained, or obsolete).
    synced_changed_.wait(lock, [this] { return !syncing_; });
    const long seq = next_seq_;
    std::string data = header_ + '\n' + record_line(seq, kind, fields_text) + '\n';
    for (const auto& [retained_seq, line] : retained_) data += line + '\n';
    replace_file(path_, data);  // throws with nothing changed
    ++next_seq_;
    const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0) {
        failure_ = "cannot open the journal " + path_ + " after compacting it: " + std::strerror(errno);
        synced_changed_.notify_all();
        throw std::runtime_error(failure_);
    }
    ::close(fd_);
    fd_ = fd;
    buffer_.clear();
    appended_ = synced_ = base_seq_ = seq;
    written_bytes_ = static_cast<long>(data.size());
    ++syncs_;
    synced_changed_.notify_all();
    return seq;
}

long JournalWriter::size_bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return written_bytes_;
}

long JournalWriter::appended_since_compaction() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return appended_ - base_seq_;
}

void JournalWriter::sync(long seq) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (synced_ < seq) {
        if (!failure_.empty()) throw std::runtime_error(failure_);
        if (syncing_) {
            // Another thread is syncing: what it covers may include `seq`.
            synced_changed_.wait(lock);
            continue;
        }
        // This thread leads: it writes everything appended so far, so the
        // threads that wait meanwhile share its fdatasync.
        syncing_ = true;
        std::string data;
        data.swap(buffer_);
        const long target = appended_;
        const int fd = fd_;  // compact() waits for this sync before it replaces fd_
        lock.unlock();
        int error = 0;
        try {
            write_fd(fd, data);
            if (::fdatasync(fd) != 0) error = errno;
        } catch (const std::system_error& e) {
            error = e.code().value();
        }
        lock.lock();
        syncing_ = false;
        ++syncs_;
        if (error) {
            failure_ = "cannot write the journal " + path_ + ": " + std::strerror(error);
        } else {
            synced_ = std::max(synced_, target);
            written_bytes_ += static_cast<long>(data.size());
        }
        synced_changed_.notify_all();
    }
}

void JournalWriter::write_out() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_.empty()) throw std::runtime_error(failure_);
    // Under the lock, so that lines reach the file in seq order: a sync
    // leader writes outside it, so none may be under way.
    if (syncing_ || buffer_.empty()) return;
    try {
        write_fd(fd_, buffer_);
    } catch (const std::system_error& error) {
        failure_ = "cannot write the journal " + path_ + ": " + error.code().message();
        synced_changed_.notify_all();
        throw std::runtime_error(failure_);
    }
    written_bytes_ += static_cast<long>(buffer_.size());
    buffer_.clear();
}

long JournalWriter::append_durable(const std::string& kind, const nlohmann::ordered_json& fields) {
    const long seq = append(kind, fields);
    sync(seq);
    return seq;
}

long JournalWriter::syncs() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return syncs_;
}

}  // namespace indigologd::journal
