#pragma once
// The `mqtt` device: where the environment manager sends the actions the
// application declares with mqtt_action/3 (prolog/em/mqtt.pl routes them
// here with the code mqtt_publish(Topic, Payload)). Executing one publishes
// its payload on its topic (QoS 1); the outcome is `ok` once the broker
// acknowledged it or, the broker being away or slow, once it waits in the
// bounded queue (sent again after a reconnect); `failed` when the code is
// no publication or the queue is full.
#include <string>

#include "broker/broker_client.hpp"
#include "em/action_executor.hpp"

namespace indigologd::broker {

class BrokerDevice : public em::ActionExecutor {
public:
    static constexpr const char* kName = "mqtt";

    explicit BrokerDevice(BrokerClient& client) : client_(client) {}

    em::ActionOutcome execute(const em::ActionOrder& order) override;
    void cancel_pending() override { client_.cancel_waits(); }

private:
    BrokerClient& client_;
    long executed_ = 0;
};

}  // namespace indigologd::broker
