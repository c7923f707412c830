#include "building.hpp"

#include <sstream>

#include "wire/term_text.hpp"

namespace indigologd::devices {

Building::Building(int lowest, int highest, int start) : lowest_(lowest), highest_(highest), floor_(start) {}

std::optional<int> Building::floor_argument(const std::string& code, const std::string& name) {
    const std::string prefix = name + "(";
    std::string c;
    for (char ch : code)
        if (ch != ' ') c.push_back(ch);
    if (c.rfind(prefix, 0) != 0 || c.back() != ')') return std::nullopt;
    const std::string number = c.substr(prefix.size(), c.size() - prefix.size() - 1);
    try {
        std::size_t used = 0;
        const int n = std::stoi(number, &used);
        if (used == number.size()) return n;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

std::string Building::execute(const std::string& raw) {
    const std::string code(wire::trim(raw));
    std::lock_guard<std::mutex> lock(mutex_);
    if (code == "up" || code == "down") {
        if (door_open_) return "failed";
        const int next = floor_ + (code == "up" ? 1 : -1);
        if (next < lowest_ || next > highest_) return "failed";
        floor_ = next;
        return "ok";
    }
    if (code == "open" || code == "close") {
        door_open_ = code == "open";
        return "ok";
    }
    if (code == "toggle") {
        fan_on_ = !fan_on_;
        if (fan_on_ && temperature_ > 20) temperature_ -= 5;
        return "ok";
    }
    if (code == "ring") return "ok";
    if (code == "reset") {
        smoke_ = false;
        return "ok";
    }
    if (auto n = floor_argument(code, "off")) {
        if (*n < lowest_ || *n > highest_) return "failed";
        lit_.erase(*n);
        return "ok";
    }
    if (auto n = floor_argument(code, "look")) {
        if (*n < lowest_ || *n > highest_) return "failed";
        return lit_.count(*n) ? "on" : "off";
    }
    if (code == "temperature") return std::to_string(temperature_);
    if (code == "where" || code == "floor") return std::to_string(floor_);
    return "ok";
}

bool Building::call(int floor) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (floor < lowest_ || floor > highest_) return false;
    return lit_.insert(floor).second;
}

int Building::floor() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return floor_;
}

bool Building::lit(int floor) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return lit_.count(floor) > 0;
}

std::string Building::describe() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::ostringstream out;
    out << "car at " << floor_ << (door_open_ ? " (open)" : "") << ", lit:";
    for (int f : lit_) out << " " << f;
    out << ", " << temperature_ << " C" << (smoke_ ? ", smoke" : "") << (fan_on_ ? ", fan on" : "");
    return out.str();
}

}  // namespace indigologd::devices
