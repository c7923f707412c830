#pragma once
// The `--sensing` script (prolog/check/sensing_script.pl reads it with the
// Prolog reader, once the domain is loaded): `Action Outcome` pairs handed
// to the internal device, and at the end of the run the lines never used.
#include <string>
#include <vector>

#include "em/internal_device.hpp"

namespace indigologd::cycle {

class SensingScript {
public:
    // Reads `path` and adds its outcomes to `device`. Throws
    // std::runtime_error naming path:line for a line that is no pair of
    // terms, has extra words, or names no sensing action of the domain.
    void load(const std::string& path, em::InternalDevice& device);

    // Warns, with path:line, about each line whose outcome was never taken.
    void report_unconsumed(em::InternalDevice& device) const;

private:
    struct Entry {
        long line;
        std::string action;  // as normalized by the internal device
        std::string text;    // `Action Outcome` as read
    };
    std::string path_;
    std::vector<Entry> entries_;
};

}  // namespace indigologd::cycle
