#include "broker/publish_queue.hpp"

#include <gtest/gtest.h>

using namespace indigologd::broker;

namespace {

Publication make(Publication::Kind kind, const std::string& payload) {
    Publication p;
    p.kind = kind;
    p.topic = "t";
    p.payload = payload;
    return p;
}

}  // namespace

TEST(PublishQueue, SendsInOrderAndForgetsWhatIsAcknowledged) {
    PublishQueue queue;
    const auto a = queue.push(make(Publication::Kind::action, "a"));
    const auto b = queue.push(make(Publication::Kind::action, "b"));
    ASSERT_TRUE(a && b);
    auto first = queue.next_to_send();
    ASSERT_TRUE(first);
    EXPECT_EQ(first->payload, "a");
    queue.sent(first->id, 7);
    auto second = queue.next_to_send();
    ASSERT_TRUE(second);
    EXPECT_EQ(second->payload, "b");
    queue.sent(second->id, 8);
    EXPECT_FALSE(queue.next_to_send());
    EXPECT_EQ(queue.in_flight(), 2u);
    EXPECT_EQ(queue.acknowledged(8), b);
    EXPECT_TRUE(queue.done(*b));
    EXPECT_FALSE(queue.done(*a));
    EXPECT_EQ(queue.acknowledged(7), a);
    EXPECT_TRUE(queue.empty());
    EXPECT_FALSE(queue.acknowledged(7));  // once only
}

TEST(PublishQueue, WhatWasInFlightWhenTheConnectionWentIsSentAgain) {
    PublishQueue queue;
    queue.push(make(Publication::Kind::action, "a"));
    queue.push(make(Publication::Kind::action, "b"));
    auto a = queue.next_to_send();
    queue.sent(a->id, 1);
    queue.connection_lost();  // no PUBACK came for it
    EXPECT_EQ(queue.in_flight(), 0u);
    auto again = queue.next_to_send();
    ASSERT_TRUE(again);
    EXPECT_EQ(again->payload, "a");
    queue.sent(again->id, 1);  // ids restart with a new connection
    EXPECT_EQ(queue.next_to_send()->payload, "b");
    EXPECT_EQ(queue.size(), 2u);
    EXPECT_TRUE(queue.acknowledged(1));
    EXPECT_EQ(queue.size(), 1u);
}

TEST(PublishQueue, ActionsBeyondTheBoundAreRefusedNeverDropped) {
    PublishQueue::Limits limits;
    limits.max_actions = 2;
    PublishQueue queue(limits);
    EXPECT_TRUE(queue.push(make(Publication::Kind::action, "1")));
    EXPECT_TRUE(queue.push(make(Publication::Kind::action, "2")));
    EXPECT_FALSE(queue.push(make(Publication::Kind::action, "3")));
    EXPECT_EQ(queue.actions(), 2u);
    EXPECT_EQ(queue.next_to_send()->payload, "1");
    // Room again once one is acknowledged.
    auto second = queue.next_to_send();
    queue.sent(second->id, 5);
    queue.acknowledged(5);
    EXPECT_TRUE(queue.push(make(Publication::Kind::action, "3")));
}

TEST(PublishQueue, TraceRecordsBeyondTheBoundDropTheOldest) {
    PublishQueue::Limits limits;
    limits.max_trace = 2;
    PublishQueue queue(limits);
    queue.push(make(Publication::Kind::trace, "t1"));
    queue.push(make(Publication::Kind::trace, "t2"));
    queue.push(make(Publication::Kind::action, "a"));
    queue.push(make(Publication::Kind::trace, "t3"));
    EXPECT_EQ(queue.take_dropped(), 1u);
    EXPECT_EQ(queue.take_dropped(), 0u);
    EXPECT_EQ(queue.next_to_send()->payload, "t2");
    EXPECT_EQ(queue.next_to_send()->payload, "a");
    EXPECT_EQ(queue.next_to_send()->payload, "t3");
}

TEST(PublishQueue, TheNewestStatusWinsAndGoesFirst) {
    PublishQueue queue;
    queue.push(make(Publication::Kind::action, "a"));
    queue.push(make(Publication::Kind::status, "s1"));
    queue.push(make(Publication::Kind::status, "s2"));
    EXPECT_EQ(queue.size(), 2u);
    EXPECT_EQ(queue.next_to_send()->payload, "s2");
    EXPECT_EQ(queue.next_to_send()->payload, "a");
}

TEST(PublishQueue, AtMostMaxInFlightAreSentAtOnce) {
    PublishQueue::Limits limits;
    limits.max_in_flight = 2;
    PublishQueue queue(limits);
    for (int i = 0; i < 5; ++i) queue.push(make(Publication::Kind::action, std::to_string(i)));
    auto p0 = queue.next_to_send();
    auto p1 = queue.next_to_send();
    EXPECT_FALSE(queue.next_to_send());
    queue.sent(p0->id, 10);
    queue.sent(p1->id, 11);
    queue.acknowledged(10);
    auto p2 = queue.next_to_send();
    ASSERT_TRUE(p2);
    EXPECT_EQ(p2->payload, "2");
}

TEST(PublishQueue, UnsentGoesBackAndDiscardedIsGone) {
    PublishQueue queue;
    queue.push(make(Publication::Kind::action, "a"));
    auto a = queue.next_to_send();
    queue.unsend(a->id);
    EXPECT_EQ(queue.in_flight(), 0u);
    a = queue.next_to_send();
    EXPECT_EQ(a->payload, "a");
    queue.discard(a->id);
    EXPECT_TRUE(queue.empty());
    EXPECT_EQ(queue.in_flight(), 0u);
    EXPECT_TRUE(queue.done(a->id));
}
