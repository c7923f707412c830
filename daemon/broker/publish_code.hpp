#pragma once
// The code of an action routed to the `mqtt` device: prolog/em/mqtt.pl
// turns `mqtt_action(Action, Topic, Payload)` into the code
// `mqtt_publish(Topic, Payload)`, which reaches the broker part as writeq
// text. Here that text is taken apart without Prolog: the topic is an atom
// (quoted when it has a `/`), the payload the term text as written.
#include <optional>
#include <string>
#include <string_view>

namespace indigologd::broker {

struct PublishCode {
    std::string topic;
    std::string payload;  // term text, without a full stop
};

// The topic and payload of `code`, or nullopt with `why` set.
std::optional<PublishCode> parse_publish_code(std::string_view code, std::string& why);

// The text of a writeq-quoted atom (`'team/calls'` gives team/calls; an
// unquoted atom is itself); nullopt for an escape other than \\ \' \" \n
// \t or a doubled quote.
std::optional<std::string> unquote_atom(std::string_view text);

}  // namespace indigologd::broker
