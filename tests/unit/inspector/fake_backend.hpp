#pragma once
// A backend for the inspector's router and server tests: it records what it
// is asked and answers as the port would for a tiny domain (on(N) is an
// event, anything else is not). The real bridge is tested in bridge_test.cpp.
#include <mutex>
#include <string>
#include <vector>

#include "inspector/inspector_backend.hpp"

namespace indigologd::test {

class FakeBackend : public inspector::InspectorBackend {
public:
    inspector::LiveStatus live() const override {
        std::lock_guard<std::mutex> lock(mutex_);
        return status;
    }
    std::string exog(std::string_view line) override {
        std::lock_guard<std::mutex> lock(mutex_);
        lines.emplace_back(line);
        if (line.rfind("on(", 0) == 0) return "ok " + std::string(line);
        return "error not an exogenous action: " + std::string(line);
    }
    std::string control(std::string_view command) override {
        std::lock_guard<std::mutex> lock(mutex_);
        commands.emplace_back(command);
        if (command == "pause") status.paused = true;
        if (command == "resume") status.paused = false;
        return "ok " + std::string(command);
    }

    mutable std::mutex mutex_;
    inspector::LiveStatus status;
    std::vector<std::string> lines;
    std::vector<std::string> commands;
};

}  // namespace indigologd::test
