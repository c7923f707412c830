#pragma once
// The devices of the run and what was last heard of each (started,
// connected, died, terminated), from the trace's device records, so that the
// inspector needs nothing from the environment manager.
#include <mutex>
#include <string>
#include <vector>

namespace indigologd::inspector {

class DeviceTable {
public:
    struct Device {
        std::string name;
        std::string status;  // the last event: started, connected, died, terminated
        std::string since;   // the time of that record (ISO 8601), if known
    };

    void update(const std::string& name, const std::string& status, const std::string& since = "");
    std::vector<Device> list() const;  // in order of first appearance

private:
    mutable std::mutex mutex_;
    std::vector<Device> devices_;
};

}  // namespace indigologd::inspector
