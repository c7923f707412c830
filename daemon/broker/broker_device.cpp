#include "broker/broker_device.hpp"

#include "broker/publish_code.hpp"
#include "log/log.hpp"

namespace indigologd::broker {

em::ActionOutcome BrokerDevice::execute(const em::ActionOrder& order) {
    em::ActionOutcome result;
    result.number = ++executed_;
    result.device = kName;
    result.outcome = "failed";
    std::string why;
    const std::optional<PublishCode> code = parse_publish_code(order.code, why);
    if (!code) {
        log::error("mqtt") << "action " << order.action << ": " << why << ": failed";
        return result;
    }
    switch (client_.publish_and_wait(code->topic, code->payload)) {
        case BrokerClient::Delivery::acknowledged:
            log::debug("mqtt") << "published " << code->payload << " on " << code->topic;
            result.outcome = "ok";
            break;
        case BrokerClient::Delivery::queued:
            log::info("mqtt") << "queued " << code->payload << " for " << code->topic
                              << (client_.connected() ? " (no acknowledgement yet)" : " (the broker is away)");
            result.outcome = "ok";
            break;
        case BrokerClient::Delivery::refused:
            log::error("mqtt") << "action " << order.action << ": the queue of publications is full ("
                               << client_.config().limits.max_actions << " actions wait for the broker "
                               << client_.config().address() << "): failed";
            break;
    }
    return result;
}

}  // namespace indigologd::broker
