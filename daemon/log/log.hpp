#pragma once
// Leveled logging to stderr, shared by every part of the daemon. Logs are for
// people; the trace (trace/) is the machine-readable record of a run.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace indigologd::log {

enum class Level { error = 0, warn = 1, info = 2, debug = 3 };

inline std::atomic<int>& threshold() {
    static std::atomic<int> level{static_cast<int>(Level::info)};
    return level;
}
inline void set_level(Level level) { threshold() = static_cast<int>(level); }
inline bool enabled(Level level) { return static_cast<int>(level) <= threshold(); }

// Parses "error", "warn", "info", "debug"; false for anything else.
inline bool parse_level(std::string_view name, Level& out) {
    if (name == "error") out = Level::error;
    else if (name == "warn" || name == "warning") out = Level::warn;
    else if (name == "info") out = Level::info;
    else if (name == "debug") out = Level::debug;
    else return false;
    return true;
}

inline void write(Level level, std::string_view component, std::string_view message) {
    static std::mutex mutex;
    static const char* names[] = {"ERROR", "WARN ", "INFO ", "DEBUG"};
    auto now = std::chrono::system_clock::now();
    std::time_t secs = std::chrono::system_clock::to_time_t(now);
    int millis = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
    std::tm tm{};
    gmtime_r(&secs, &tm);
    // ISO 8601 in UTC, as the trace's times: a log kept for days still says
    // when each line was written, and lines up with the trace.
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
    std::lock_guard<std::mutex> lock(mutex);
    std::fprintf(stderr, "%s.%03dZ %s %.*s: %.*s\n", stamp, millis, names[static_cast<int>(level)],
                 static_cast<int>(component.size()), component.data(),
                 static_cast<int>(message.size()), message.data());
}

// log::info("em") << "device " << name << " connected";
// The stream is made only when the level is on: a disabled line on a hot
// path (a debug line per step) costs one comparison.
class Line {
public:
    Line(Level level, std::string_view component) : level_(level), component_(component) {
        if (enabled(level_)) out_.emplace();
    }
    Line(const Line&) = delete;
    ~Line() {
        if (out_) write(level_, component_, out_->str());
    }
    template <typename T>
    Line& operator<<(const T& value) {
        if (out_) *out_ << value;
        return *this;
    }

private:
    Level level_;
    std::string_view component_;
    std::optional<std::ostringstream> out_;
};

inline Line error(std::string_view component) { return Line(Level::error, component); }
inline Line warn(std::string_view component) { return Line(Level::warn, component); }
inline Line info(std::string_view component) { return Line(Level::info, component); }
inline Line debug(std::string_view component) { return Line(Level::debug, component); }

}  // namespace indigologd::log
