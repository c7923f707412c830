#include "trace/trace_writer.hpp"

#include <cerrno>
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

void TraceWriter::record(const std::string& kind, nlohmann::ordered_json fields) {
    if (!enabled()) return;
    std::function<void()> hook;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (ended_ || failed_) return;
        nlohmann::ordered_json line = {{"seq", ++seq_},
                                       {"time", iso8601(std::chrono::system_clock::now())},
                                       {"kind", kind}};
        for (auto& [key, value] : fields.items()) line[key] = value;
        // Term texts come from Prolog and the network: never let a bad byte stop the trace.
        std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        if (listener_) listener_(seq_, kind, text);
        if (kind == "end") ended_ = true;
        if (!out_) return;
        text += '\n';
        errno = 0;
        // Flushed per record: a reader follows the run, and a write error
        // (full disk, closed pipe) shows at the record that met it.
        if (std::fwrite(text.data(), 1, text.size(), out_) != text.size() || std::fflush(out_) != 0) {
            fail_locked(errno);
            hook = on_failure_;
        }
    }
    if (hook) hook();
}

void TraceWriter::fail_locked(int error) {
    failure_ = "cannot write the trace " + name_ + ": " + (error ? std::strerror(error) : "write error");
    failed_ = true;
    log::error("trace") << failure_;
}

void TraceWriter::set_end_reason(const std::string& reason) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (end_reason_.empty()) end_reason_ = reason;
}

void TraceWriter::set_listener(Listener listener) {
    std::lock_guard<std::mutex> lock(mutex_);
    has_listener_ = listener != nullptr;
    listener_ = std::move(listener);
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
    std::FILE* fresh = std::fopen(path_.c_str(), "a");
    if (!fresh) return "cannot reopen the trace " + path_ + " (" + std::strerror(errno) + "): writing on to the old file";
    std::fclose(out_);
    out_ = fresh;
    return "reopened the trace " + path_;
}

void TraceWriter::action(const std::string& term, const std::string& device, long number,
                         const std::optional<std::string>& outcome) {
    if (!enabled()) return;
    nlohmann::ordered_json fields = {{"term", term}, {"device", device}, {"n", number}};
    if (outcome) fields["outcome"] = *outcome;
    record("action", std::move(fields));
}

void TraceWriter::exog(const std::string& term, const std::string& source,
                       std::chrono::system_clock::time_point arrived) {
    if (!enabled()) return;
    record("exog", {{"term", term}, {"source", source}, {"arrived", iso8601(arrived)}});
}

void TraceWriter::system(const std::string& term) { record("system", {{"term", term}}); }

void TraceWriter::device(const std::string& name, const std::string& event) {
    record("device", {{"term", name}, {"event", event}});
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
