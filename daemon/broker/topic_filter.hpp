#pragma once
// MQTT topic names and filters (`team/+/calls`, `team/#`) as the
// application declares them (mqtt_subscribe/1) and as messages carry them.
// The rules are the MQTT standard's, applied by libmosquitto's own checks;
// what is ours is the one-line reason a refused filter gets at start.
#include <string>
#include <string_view>

namespace indigologd::broker {

// Empty when `filter` is a valid subscription filter (wildcards `+` and `#`
// only as whole levels, `#` last); otherwise why not.
std::string filter_problem(std::string_view filter);

// Empty when `topic` is a valid topic to publish on (no wildcards, not
// empty); otherwise why not.
std::string topic_problem(std::string_view topic);

// `topic` is one `filter` subscribes to. A filter starting with a wildcard
// does not match a topic starting with `$` (`#` does not take `$SYS/...`).
// False for an invalid filter or topic.
bool topic_matches(std::string_view filter, std::string_view topic);

}  // namespace indigologd::broker
