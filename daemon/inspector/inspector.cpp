#include "inspector/inspector.hpp"

namespace indigologd::inspector {

Inspector::Inspector(HttpServerConfig config, InspectorBackend& backend, InspectorLimits limits)
    : board_(limits.fluent_steps),
      ring_(limits.records),
      router_(board_, ring_, devices_, backend),
      server_(std::move(config), router_, ring_) {}

Inspector::~Inspector() { server_.stop(); }

void Inspector::on_trace_record(const nlohmann::ordered_json& record, const std::string& text) {
    const auto seq = record.find("seq");
    if (seq == record.end() || !seq->is_number_integer()) return;
    const auto kind = record.find("kind");
    if (kind != record.end() && kind->is_string()) {
        auto field = [&](const char* name) {
            const auto it = record.find(name);
            return it != record.end() && it->is_string() ? it->get<std::string>() : std::string();
        };
        if (*kind == "device") devices_.update(field("term"), field("event"), field("time"));
        else if (*kind == "end") board_.set_ended(field("status"));
    }
    ring_.append(seq->get<long>(), text);
}

}  // namespace indigologd::inspector
