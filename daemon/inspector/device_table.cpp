#include "inspector/device_table.hpp"

namespace indigologd::inspector {

void DeviceTable::update(const std::string& name, const std::string& status, const std::string& since) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (Device& device : devices_) {
        if (device.name == name) {
            device.status = status;
            device.since = since;
            return;
        }
    }
    devices_.push_back({name, status, since});
}

std::vector<DeviceTable::Device> DeviceTable::list() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return devices_;
}

}  // namespace indigologd::inspector
