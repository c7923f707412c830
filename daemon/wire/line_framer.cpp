#include "wire/line_framer.hpp"

namespace indigologd::wire {

LineFramer::Status LineFramer::feed(std::string_view bytes, const LineCallback& on_line) {
    if (spent_) return Status::stopped;
    while (!bytes.empty()) {
        const std::size_t newline = bytes.find('\n');
        if (newline == std::string_view::npos) {
            if (partial_.size() + bytes.size() > max_line_bytes_) {
                spent_ = true;
                partial_.clear();
                return Status::line_too_long;
            }
            partial_.append(bytes);
            return Status::ok;
        }
        std::string_view piece = bytes.substr(0, newline);
        bytes.remove_prefix(newline + 1);
        Status status;
        if (partial_.empty()) {
            // The common case: the whole line is in this chunk, no copy.
            status = deliver(piece, on_line);
        } else {
            partial_.append(piece);
            std::string line;
            line.swap(partial_);
            status = deliver(line, on_line);
        }
        if (status != Status::ok) return status;
    }
    return Status::ok;
}

LineFramer::Status LineFramer::finish(const LineCallback& on_line) {
    if (spent_ || partial_.empty()) return spent_ ? Status::stopped : Status::ok;
    std::string line;
    line.swap(partial_);
    Status status = deliver(line, on_line);
    spent_ = true;
    return status;
}

LineFramer::Status LineFramer::deliver(std::string_view line, const LineCallback& on_line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.size() > max_line_bytes_) {
        spent_ = true;
        partial_.clear();
        return Status::line_too_long;
    }
    if (!on_line(line)) {
        spent_ = true;
        partial_.clear();
        return Status::stopped;
    }
    return Status::ok;
}

}  // namespace indigologd::wire
