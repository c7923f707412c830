#include "trace/trace_writer.hpp"

#include <ctime>
#include <stdexcept>

namespace indigologd::trace {

TraceWriter::TraceWriter(const std::string& path) {
    if (path.empty()) return;
    if (path == "-") {
        out_ = stdout;
        return;
    }
    out_ = std::fopen(path.c_str(), "a");
    if (!out_) throw std::runtime_error("cannot open trace file " + path);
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
    if (!out_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    nlohmann::ordered_json line = {{"seq", ++seq_},
                           {"time", iso8601(std::chrono::system_clock::now())},
                           {"kind", kind}};
    for (auto& [key, value] : fields.items()) line[key] = value;
    // Term texts come from Prolog and the network: never let a bad byte stop the trace.
    std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    text += '\n';
    std::fwrite(text.data(), 1, text.size(), out_);
    std::fflush(out_);
}

void TraceWriter::action(const std::string& term, const std::string& device, long number,
                         const std::optional<std::string>& outcome) {
    if (!out_) return;
    nlohmann::ordered_json fields = {{"term", term}, {"device", device}, {"n", number}};
    if (outcome) fields["outcome"] = *outcome;
    record("action", std::move(fields));
}

void TraceWriter::exog(const std::string& term, const std::string& source,
                       std::chrono::system_clock::time_point arrived) {
    if (!out_) return;
    record("exog", {{"term", term}, {"source", source}, {"arrived", iso8601(arrived)}});
}

void TraceWriter::system(const std::string& term) { record("system", {{"term", term}}); }

void TraceWriter::device(const std::string& name, const std::string& event) {
    record("device", {{"term", name}, {"event", event}});
}

void TraceWriter::end(const std::string& program, const std::string& status, long history_length) {
    record("end", {{"term", program}, {"status", status}, {"history_length", history_length}});
}

}  // namespace indigologd::trace
