#include "inspector/inspector.hpp"

namespace indigologd::inspector {

Inspector::Inspector(HttpServerConfig config, InspectorBackend& backend, InspectorLimits limits)
    : board_(limits.fluent_steps),
      ring_(limits.records),
      router_(board_, ring_, devices_, backend),
      server_(std::move(config), router_, ring_) {}

Inspector::~Inspector() { server_.stop(); }

void Inspector::on_trace_record(long seq, const std::string& kind, const std::string& line) {
    if (kind == "device" || kind == "end") {
        const nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
        auto field = [&](const char* name) {
            const auto it = record.is_object() ? record.find(name) : record.end();
            return it != record.end() && it->is_string() ? it->get<std::string>() : std::string();
        };
        if (kind == "device") devices_.update(field("term"), field("event"), field("time"));
        else board_.set_ended(field("status"));
    }
    ring_.append(seq, line);
}

}  // namespace indigologd::inspector
