#include "inspector/api_router.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "inspector/web_assets.hpp"

namespace indigologd::inspector {

namespace {

using json = nlohmann::ordered_json;

std::string dump(const json& value) {
    // Term texts come from Prolog and the network: a bad byte is replaced,
    // never an exception.
    return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

HttpResponse json_response(const json& value) {
    HttpResponse response;
    response.body = dump(value);
    return response;
}

HttpResponse text_response(int status, std::string text) {
    HttpResponse response;
    response.status = status;
    response.content_type = "text/plain; charset=utf-8";
    response.body = std::move(text) + "\n";
    return response;
}

HttpResponse method_not_allowed(const char* allow) {
    HttpResponse response = error_response(405, "method not allowed");
    response.allow = allow;
    return response;
}

// The body as one line: one trailing newline (and CR) is allowed, no other.
bool single_line(const std::string& body, std::string& line) {
    line = body;
    if (!line.empty() && line.back() == '\n') line.pop_back();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line.find('\n') == std::string::npos;
}

std::string trimmed(const std::string& text) {
    std::size_t begin = 0, end = text.size();
    while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
    while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
    return text.substr(begin, end - begin);
}

double round_ms(double ms) { return std::round(ms * 1000) / 1000; }

}  // namespace

HttpResponse error_response(int status, const std::string& message) {
    HttpResponse response;
    response.status = status;
    response.body = dump(json{{"error", message}});
    return response;
}

bool loopback_host(const std::string& host) {
    std::string name = host;
    if (!name.empty() && name.front() == '[') {
        const std::size_t close = name.find(']');
        if (close == std::string::npos) return false;
        const std::string rest = name.substr(close + 1);
        if (!rest.empty() && rest.front() != ':') return false;
        return name.substr(1, close - 1) == "::1";
    }
    const std::size_t colon = name.find(':');
    if (colon != std::string::npos) {
        const std::string port = name.substr(colon + 1);
        if (port.empty() || port.find_first_not_of("0123456789") != std::string::npos) return false;
        name = name.substr(0, colon);
    }
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (name == "localhost") return true;
    // 127.x.y.z, digits and dots only
    int parts = 0;
    std::size_t start = 0;
    while (start <= name.size()) {
        std::size_t dot = name.find('.', start);
        if (dot == std::string::npos) dot = name.size();
        const std::string part = name.substr(start, dot - start);
        if (part.empty() || part.size() > 3 || part.find_first_not_of("0123456789") != std::string::npos) return false;
        if (std::atoi(part.c_str()) > 255) return false;
        if (parts == 0 && part != "127") return false;
        ++parts;
        start = dot + 1;
        if (dot == name.size()) break;
    }
    return parts == 4;
}

bool query_long(const std::string& query, const std::string& name, long& value, bool& bad) {
    bad = false;
    std::size_t start = 0;
    while (start <= query.size()) {
        std::size_t amp = query.find('&', start);
        if (amp == std::string::npos) amp = query.size();
        const std::string pair = query.substr(start, amp - start);
        const std::size_t eq = pair.find('=');
        if (pair.substr(0, eq) == name) {
            const std::string text = eq == std::string::npos ? "" : pair.substr(eq + 1);
            if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos) {
                bad = true;
                return true;
            }
            value = std::atol(text.c_str());
            return true;
        }
        if (amp == query.size()) break;
        start = amp + 1;
    }
    return false;
}

HttpResponse ApiRouter::handle(const HttpRequest& request) const {
    if (!loopback_host(request.host))
        return error_response(403, "the Host header must name a loopback address (127.0.0.1, localhost, [::1])");
    // A page of any other origin may POST to a loopback port (a "simple"
    // cross-origin request needs no preflight): only our own page may.
    if (request.method == "POST" && !request.origin.empty() && request.origin != "http://" + request.host)
        return error_response(403, "requests from another origin are refused: " + request.origin);

    const std::size_t question = request.target.find('?');
    const std::string path = request.target.substr(0, question);
    const std::string query = question == std::string::npos ? "" : request.target.substr(question + 1);
    const bool get = request.method == "GET";

    if (path == "/api/state") {
        if (!get) return method_not_allowed("GET");
        HttpResponse response;
        response.body = state_json();
        return response;
    }
    if (path == "/api/history") return get ? history(query) : method_not_allowed("GET");
    if (path == "/api/fluents") return get ? fluents(query) : method_not_allowed("GET");
    if (path == "/api/stream") return get ? stream(query) : method_not_allowed("GET");
    if (path == "/api/exog") return request.method == "POST" ? exog(request) : method_not_allowed("POST");
    if (path == "/api/control") return request.method == "POST" ? control(request) : method_not_allowed("POST");
    if (path.rfind("/api/", 0) == 0 || path == "/api") return error_response(404, "no such API: " + path);
    if (const WebAsset* asset = find_web_asset(path)) {
        if (!get) return method_not_allowed("GET");
        HttpResponse response;
        response.content_type = std::string(asset->content_type);
        response.body = std::string(asset->body);
        return response;
    }
    return error_response(404, "not found: " + path);
}

std::string ApiRouter::state_json() const {
    const std::shared_ptr<const Snapshot> snapshot = board_.latest();
    const LiveStatus live = backend_.live();
    const std::string ended = board_.ended();
    std::string status = !ended.empty() ? ended
                         : !snapshot    ? "starting"
                         : live.paused  ? "paused"
                         : live.waiting ? "waiting"
                                        : "running";
    json devices = json::array();
    for (const DeviceTable::Device& device : devices_.list())
        devices.push_back({{"name", device.name}, {"status", device.status}, {"since", device.since}});
    json step = json::object();
    const auto running = board_.step_running_for();
    step["computing"] = running.has_value();
    step["elapsed_ms"] = running ? round_ms(std::chrono::duration<double, std::milli>(*running).count())
                                 : snapshot ? round_ms(snapshot->step_elapsed_ms) : 0.0;
    step["last_elapsed_ms"] = snapshot ? round_ms(snapshot->step_elapsed_ms) : 0.0;
    step["count"] = snapshot ? snapshot->steps : 0;
    json state = {{"status", status},
                  {"program", snapshot ? snapshot->program : ""},
                  // The live count: events that entered since the snapshot count too.
                  {"history_length", std::max(live.history_length, snapshot ? snapshot->history_length : 0L)},
                  {"fluents_at", snapshot ? snapshot->history_length : 0L},
                  {"fluents", snapshot && snapshot->fluents ? *snapshot->fluents : json::object()},
                  {"devices", devices},
                  {"step", step},
                  {"pending_events", live.pending_events},
                  {"paused", live.paused},
                  {"waiting", live.waiting},
                  {"last_actions", live.last_actions},
                  {"trace_seq", ring_.last_seq()}};
    return dump(state);
}

HttpResponse ApiRouter::history(const std::string& query) const {
    long from = 1, limit = 1000;
    bool bad = false;
    if (query_long(query, "from", from, bad) && bad)
        return error_response(400, "from must be a record's seq (a non-negative integer)");
    if (query_long(query, "limit", limit, bad) && (bad || limit == 0))
        return error_response(400, "limit must be a positive integer");
    const RecordRing::Slice slice =
        ring_.since(from, std::min<std::size_t>(static_cast<std::size_t>(limit), kHistoryLimit));
    // The records are spliced in as the trace wrote them: no parse, no re-dump.
    std::string body = "{\"from\":" + std::to_string(from) + ",\"first_kept\":" + std::to_string(slice.first_kept) +
                       ",\"last\":" + std::to_string(slice.last) +
                       ",\"truncated\":" + (slice.first_kept > 0 && from < slice.first_kept ? "true" : "false") +
                       ",\"more\":" +
                       (!slice.records.empty() && slice.records.back().seq < slice.last ? "true" : "false") +
                       ",\"records\":[";
    for (std::size_t i = 0; i < slice.records.size(); ++i) {
        if (i) body += ',';
        body += slice.records[i].json;
    }
    body += "]}";
    HttpResponse response;
    response.body = std::move(body);
    return response;
}

HttpResponse ApiRouter::fluents(const std::string& query) const {
    long at = 0;
    bool bad = false;
    const std::vector<SnapshotBoard::FluentsAt> kept = board_.kept();
    json reachable = json::object();
    if (!kept.empty()) reachable = {{"from", kept.front().at}, {"to", kept.back().at}, {"count", kept.size()}};
    if (!query_long(query, "at", at, bad)) {
        // No `at`: which steps can be asked for.
        json steps = json::array();
        for (const auto& entry : kept) steps.push_back({{"at", entry.at}, {"seq", entry.seq}});
        const auto snapshot = board_.latest();
        return json_response({{"current", snapshot ? snapshot->history_length : 0L},
                              {"capacity", board_.capacity()},
                              {"reachable", reachable},
                              {"steps", steps}});
    }
    if (bad) return error_response(400, "at must be a history length (a non-negative integer)");
    const auto entry = board_.fluents_at(at);
    if (!entry) {
        HttpResponse response = error_response(
            404, "no fluent values kept after " + std::to_string(at) +
                     " history entries: the inspector keeps those published after each step, the last " +
                     std::to_string(board_.capacity()));
        response.body = dump({{"error", json::parse(response.body)["error"]}, {"reachable", reachable}});
        return response;
    }
    return json_response({{"at", entry->at}, {"seq", entry->seq}, {"fluents", *entry->fluents}});
}

HttpResponse ApiRouter::exog(const HttpRequest& request) const {
    std::string line;
    if (!single_line(request.body, line)) return text_response(400, "error one event per request");
    const std::string reply = backend_.exog(line);
    return text_response(reply.rfind("ok", 0) == 0 ? 200 : 422, reply);
}

HttpResponse ApiRouter::control(const HttpRequest& request) const {
    const std::string command = trimmed(request.body);
    if (command != "pause" && command != "resume" && command != "step" && command != "halt")
        return text_response(400, "error unknown control request `" + command.substr(0, 40) +
                                      "` (pause, resume, step, halt)");
    const std::string reply = backend_.control(command);
    return text_response(reply.rfind("ok", 0) == 0 ? 200 : 422, reply);
}

HttpResponse ApiRouter::stream(const std::string& query) const {
    long from = 0;
    bool bad = false;
    if (query_long(query, "from", from, bad) && bad)
        return error_response(400, "from must be a record's seq (a non-negative integer)");
    HttpResponse response;
    response.stream = true;
    // Without `from`: only what comes from now on.
    response.stream_from = from > 0 ? from : ring_.last_seq() + 1;
    response.content_type = "text/event-stream";
    return response;
}

}  // namespace indigologd::inspector
