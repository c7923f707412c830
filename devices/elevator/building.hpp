#pragma once
// The simulated building of the elevator example: a car between floors
// lowest..highest, a call button per floor that lights up when someone
// calls, a temperature and a smoke detector. It answers what the agent's
// actions ask truthfully: look(N) says whether button N is lit.
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace indigologd::devices {

class Building {
public:
    Building(int lowest, int highest, int start);

    // The outcome of executing `code` (term text): "ok", "on"/"off" for
    // look(N), or "failed" when the building cannot do it (up at the top).
    std::string execute(const std::string& code);

    // A call at `floor`; false when its button was lit already or no such floor.
    bool call(int floor);
    void heat() { std::lock_guard<std::mutex> l(mutex_); temperature_ += 5; }
    void cool() { std::lock_guard<std::mutex> l(mutex_); temperature_ -= 5; }
    void smoke() { std::lock_guard<std::mutex> l(mutex_); smoke_ = true; }

    int floor() const;
    bool lit(int floor) const;
    int lowest() const { return lowest_; }
    int highest() const { return highest_; }
    std::string describe() const;

private:
    static std::optional<int> floor_argument(const std::string& code, const std::string& name);

    mutable std::mutex mutex_;
    int lowest_, highest_, floor_;
    bool door_open_ = false;
    bool fan_on_ = false;
    int temperature_ = 20;
    bool smoke_ = false;
    std::set<int> lit_;
};

}  // namespace indigologd::devices
