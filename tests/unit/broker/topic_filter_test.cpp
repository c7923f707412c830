#include "broker/topic_filter.hpp"

#include <gtest/gtest.h>

using namespace indigologd::broker;

TEST(TopicFilter, ExactTopicMatchesItself) {
    EXPECT_TRUE(topic_matches("team/answers", "team/answers"));
    EXPECT_FALSE(topic_matches("team/answers", "team/answers/1"));
    EXPECT_FALSE(topic_matches("team/answers", "team"));
    EXPECT_FALSE(topic_matches("team/answers", "Team/answers"));
}

TEST(TopicFilter, PlusTakesOneLevel) {
    EXPECT_TRUE(topic_matches("team/+/calls", "team/floor3/calls"));
    EXPECT_TRUE(topic_matches("team/+/calls", "team//calls"));  // an empty level is a level
    EXPECT_FALSE(topic_matches("team/+/calls", "team/a/b/calls"));
    EXPECT_FALSE(topic_matches("team/+", "team"));
}

TEST(TopicFilter, HashTakesTheRest) {
    EXPECT_TRUE(topic_matches("team/#", "team/a/b"));
    EXPECT_TRUE(topic_matches("team/#", "team"));  // the parent level too (MQTT 4.7.1.2)
    EXPECT_TRUE(topic_matches("#", "anything/at/all"));
    EXPECT_FALSE(topic_matches("team/#", "other/a"));
}

TEST(TopicFilter, WildcardsDoNotTakeDollarTopics) {
    EXPECT_FALSE(topic_matches("#", "$SYS/broker/uptime"));
    EXPECT_FALSE(topic_matches("+/broker/uptime", "$SYS/broker/uptime"));
    EXPECT_TRUE(topic_matches("$SYS/#", "$SYS/broker/uptime"));
}

TEST(TopicFilter, InvalidFiltersAreRefusedWithAReason) {
    EXPECT_EQ(filter_problem("team/+/calls"), "");
    EXPECT_EQ(filter_problem("#"), "");
    EXPECT_NE(filter_problem(""), "");
    EXPECT_NE(filter_problem("team/#/calls"), "");
    EXPECT_NE(filter_problem("team/a+"), "");
    EXPECT_NE(filter_problem("team/#x"), "");
    EXPECT_NE(filter_problem(std::string("a\0b", 3)), "");
    EXPECT_NE(filter_problem("\xff\xfe"), "");
    EXPECT_FALSE(topic_matches("team/#/calls", "team/x/calls"));
}

TEST(TopicFilter, TopicsToPublishOnHaveNoWildcard) {
    EXPECT_EQ(topic_problem("team/answers"), "");
    EXPECT_NE(topic_problem("team/+"), "");
    EXPECT_NE(topic_problem("team/#"), "");
    EXPECT_NE(topic_problem(""), "");
    EXPECT_FALSE(topic_matches("team/+", "team/+"));
}
