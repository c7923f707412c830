#include "trace/trace_writer.hpp"

#include "wire/json_text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "log/log.hpp"

namespace indigologd::trace {

TraceWriter::TraceWriter(const std::string& path, bool append) : path_(path), name_(path == "-" ? "stdout" : path) {
    if (path.empty()) return;
    if (path == "-") {
        out_ = stdout;
        return;
    }
    out_ = std::fopen(path.c_str(), append ? "a" : "w");
    if (!out_) throw std::runtime_error("cannot open trace file " + path + ": " + std::strerror(errno));
    owns_ = true;
}

TraceWriter::~TraceWriter() {
    // A write that fails here is logged (fail_locked); the run is over, so
    // its failure hook is not called.
    std::function<void()> hook;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        stopping_ = true;
        flusher_wake_.notify_all();
        if (flusher_.joinable()) {
            lock.unlock();
            flusher_.join();
            lock.lock();
        }
        if (out_ && !buffer_.empty() && !failed_) write_locked(&hook);
    }
    if (owns_) std::fclose(out_);
    else if (out_) std::fflush(out_);
}

std::string TraceWriter::iso8601(std::chrono::system_clock::time_point when) {
    using namespace std::chrono;
    std::time_t secs = system_clock::to_time_t(when);
    auto millis = duration_cast<milliseconds>(when.time_since_epoch()).count() % 1000;
    std::tm tm{};
    gmtime_r(&secs, &tm);
    char text[40];
    std::size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
    std::snprintf(text + n, sizeof text - n, ".%03dZ", static_cast<int>(millis));
    return text;
}

std::string TraceWriter::time_text(std::chrono::system_clock::time_point when) {
    // mutex_ held. The date and time of day change once a second: kept.
    using namespace std::chrono;
    const long ms = static_cast<long>(duration_cast<milliseconds>(when.time_since_epoch()).count());
    const long second = ms / 1000;
    if (second != time_second_) {
        const std::string full = iso8601(when);
        time_prefix_ = full.substr(0, full.size() - 5);  // without ".mmmZ"
        time_second_ = second;
    }
    char millis[8];
    std::snprintf(millis, sizeof millis, ".%03dZ", static_cast<int>(ms % 1000));
    return time_prefix_ + millis;
}

namespace {

// A JSON string, as nlohmann-json writes it; text beyond ASCII goes through
// nlohmann-json, which replaces invalid UTF-8 (term texts come from Prolog
// and the network: a bad byte never stops the trace).
void append_string(std::string& out, const std::string& text) {
    if (!wire::append_json_string(out, text))
        out += nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void append_member(std::string& out, const char* key, const std::string& value) {
    out += ",\"";
    out += key;
    out += "\":";
    append_string(out, value);
}

}  // namespace

void TraceWriter::record(const std::string& kind, nlohmann::ordered_json fields) {
    if (!enabled()) return;
    std::string text;
    for (auto& [key, value] : fields.items()) {
        if (key == "seq" || key == "time" || key == "kind") continue;  // the writer's own
        text += ',';
        text += nlohmann::json(key).dump();
        text += ':';
        text += value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    append(kind.c_str(), text);
}

void TraceWriter::append(const char* kind, const std::string& fields) {
    std::function<void()> hook;
    bool wake_flusher = false;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (ended_ || failed_) return;
        const bool was_empty = buffer_.empty();
        const std::size_t start = buffer_.size();
        buffer_ += "{\"seq\":";
        buffer_ += std::to_string(++seq_);
        buffer_ += ",\"time\":\"";
        buffer_ += time_text(std::chrono::system_clock::now());
        buffer_ += "\",\"kind\":";
        append_string(buffer_, kind);
        buffer_ += fields;
        buffer_ += "}\n";
        const bool end = std::strcmp(kind, "end") == 0;
        if (end) ended_ = true;
        if (observer_ || listener_) {
            const std::string line = buffer_.substr(start, buffer_.size() - start - 1);
            if (observer_) observer_(line);
            if (listener_) listener_(seq_, kind, line);
        }
        if (!out_) {
            buffer_.clear();  // no file: the observer was all
            return;
        }
        if (end || seq_ == 1 || buffer_.size() >= 64 * 1024) {
            write_locked(&hook);
        } else if (was_empty) {
            if (!flusher_.joinable()) flusher_ = std::thread([this] { flusher_loop(); });
            wake_flusher = true;
        }
    }
    // After the unlock: woken under the lock, the flusher would only block
    // on it again, and the record's writer (the cycle, on its way to an
    // action) would pay for both.
    if (wake_flusher) flusher_wake_.notify_one();
    if (hook) hook();
}

void TraceWriter::flusher_loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        flusher_wake_.wait(lock, [&] { return stopping_ || !buffer_.empty(); });
        if (stopping_) return;  // the destructor writes the rest
        // Gather for a while: one write for every record of the interval.
        flusher_wake_.wait_for(lock, flush_interval, [&] { return stopping_; });
        if (stopping_) return;
        std::function<void()> hook;
        if (!failed_ && !buffer_.empty()) write_locked(&hook);
        if (hook) {
            lock.unlock();
            hook();
            lock.lock();
        }
    }
}

bool TraceWriter::write_locked(std::function<void()>* hook) {
    if (buffer_.empty()) return !failed_;
    errno = 0;
    const bool ok = std::fwrite(buffer_.data(), 1, buffer_.size(), out_) == buffer_.size() && std::fflush(out_) == 0;
    buffer_.clear();
    if (buffer_.capacity() > 1024 * 1024) buffer_.shrink_to_fit();
    if (!ok) {
        // A write error (full disk, closed pipe) ends the trace at the batch that met it.
        fail_locked(errno);
        *hook = on_failure_;
        return false;
    }
    return true;
}

bool TraceWriter::flush() {
    if (!out_) return true;
    std::function<void()> hook;
    bool ok;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        ok = !failed_ && write_locked(&hook);
    }
    if (hook) hook();
    return ok;
}

void TraceWriter::fail_locked(int error) {
    failure_ = "cannot write the trace " + name_ + ": " + (error ? std::strerror(error) : "write error");
    failed_ = true;
    log::error("trace") << failure_;
}

void TraceWriter::set_listener(Listener listener) {
    std::lock_guard<std::mutex> lock(mutex_);
    has_listener_ = listener != nullptr;
    listener_ = std::move(listener);
}

void TraceWriter::set_observer(std::function<void(const std::string&)> observer) {
    std::lock_guard<std::mutex> lock(mutex_);
    observer_ = std::move(observer);
    has_observer_ = static_cast<bool>(observer_);
}

void TraceWriter::set_end_reason(const std::string& reason) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (end_reason_.empty()) end_reason_ = reason;
}

void TraceWriter::on_failure(std::function<void()> hook) {
    std::lock_guard<std::mutex> lock(mutex_);
    on_failure_ = std::move(hook);
}

std::string TraceWriter::failure() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
}

std::string TraceWriter::reopen() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!out_) return "no trace to reopen";
    if (!owns_) return "the trace goes to stdout: nothing to reopen";
    if (ended_ || failed_) return "the trace is closed: nothing to reopen";
    std::function<void()> ignored;  // a failure here is logged; the hook runs on the next record
    if (!buffer_.empty() && !write_locked(&ignored)) return "the trace is closed: nothing to reopen";
    std::FILE* fresh = std::fopen(path_.c_str(), "a");
    if (!fresh) return "cannot reopen the trace " + path_ + " (" + std::strerror(errno) + "): writing on to the old file";
    std::fclose(out_);
    out_ = fresh;
    return "reopened the trace " + path_;
}

void TraceWriter::action(const std::string& term, const std::string& device, long number,
                         const std::optional<std::string>& outcome) {
    if (!enabled()) return;
    // Formatted by hand: the cycle writes one per action.
    std::string fields;
    fields.reserve(64 + term.size());
    append_member(fields, "term", term);
    append_member(fields, "device", device);
    fields += ",\"n\":" + std::to_string(number);
    if (outcome) append_member(fields, "outcome", *outcome);
    append("action", fields);
}

void TraceWriter::exog(const std::string& term, const std::string& source,
                       std::chrono::system_clock::time_point arrived) {
    if (!enabled()) return;
    std::string fields;
    append_member(fields, "term", term);
    append_member(fields, "source", source);
    append_member(fields, "arrived", iso8601(arrived));
    append("exog", fields);
}

void TraceWriter::system(const std::string& term) {
    if (!enabled()) return;
    std::string fields;
    append_member(fields, "term", term);
    append("system", fields);
}

void TraceWriter::device(const std::string& name, const std::string& event) {
    if (!enabled()) return;
    std::string fields;
    append_member(fields, "term", name);
    append_member(fields, "event", event);
    append("device", fields);
}

void TraceWriter::end(const std::string& program, const std::string& status, long history_length) {
    if (!enabled()) return;
    nlohmann::ordered_json fields = {{"term", program}, {"status", status}, {"history_length", history_length}};
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!end_reason_.empty()) fields["reason"] = end_reason_;
    }
    record("end", std::move(fields));
}

}  // namespace indigologd::trace
