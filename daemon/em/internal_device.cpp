#include "em/internal_device.hpp"

#include <fstream>
#include <stdexcept>

#include "log/log.hpp"

namespace indigologd::em {

std::string InternalDevice::normalize(const std::string& term) {
    std::string out;
    char quote = 0;
    for (char c : term) {
        if (quote) {
            if (c == quote) quote = 0;
            out += c;
        } else if (c == '\'' || c == '"') {
            quote = c;
            out += c;
        } else if (c != ' ' && c != '\t') {
            out += c;
        }
    }
    return out;
}

void InternalDevice::load_script(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read sensing script " + path);
    scripted_ = true;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '%' || line[first] == '#') continue;
        auto last = line.find_last_not_of(" \t\r");
        std::string text = line.substr(first, last - first + 1);
        auto split = text.find_last_of(" \t");
        if (split == std::string::npos)
            throw std::runtime_error(path + ":" + std::to_string(number) +
                                     ": expected `Action Outcome`, found `" + text + "`");
        add_outcome(text.substr(0, split), text.substr(split + 1));
    }
}

void InternalDevice::add_outcome(const std::string& action, const std::string& outcome) {
    std::lock_guard<std::mutex> lock(mutex_);
    scripted_ = true;
    outcomes_[normalize(action)].push_back(outcome);
}

std::map<std::string, std::size_t> InternalDevice::remaining() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<std::string, std::size_t> left;
    for (const auto& entry : outcomes_)
        if (!entry.second.empty()) left[entry.first] = entry.second.size();
    return left;
}

ActionOutcome InternalDevice::execute(const ActionOrder& order) {
    std::lock_guard<std::mutex> lock(mutex_);
    ActionOutcome result;
    result.number = ++executed_;
    result.device = kName;
    if (!order.sensing) {
        result.outcome = "ok";
        return result;
    }
    auto it = outcomes_.find(normalize(order.action));
    if (it == outcomes_.end() || it->second.empty()) {
        log::error("internal") << "no sensing outcome for " << order.action
                               << (scripted_ ? ": the sensing script has none left for it"
                                             : ": no sensing script given (--sensing FILE)");
        result.outcome = "failed";
        return result;
    }
    result.outcome = it->second.front();
    it->second.pop_front();
    return result;
}

}  // namespace indigologd::em
