// The Wumpus world simulator: exact percepts and outcomes on fixed worlds,
// world files, seeded generation, the result line.
#include "wumpus_world.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

using indigologd::devices::Heading;
using indigologd::devices::Square;
using indigologd::devices::WorldLayout;
using indigologd::devices::WumpusWorld;

namespace {

// The textbook world (Russell & Norvig, fig. 7.2).
const char* const kTextbook =
    "# the textbook world\n"
    "size 4\n"
    "wumpus 1 3\n"
    "pit 3 1\n"
    "pit 3 3\n"
    "pit 4 4   # a comment after an item\n"
    "gold 2 3\n";

WumpusWorld textbook() { return WumpusWorld(WumpusWorld::parse(kTextbook, "textbook")); }

std::vector<std::string> run(WumpusWorld& w, const std::vector<std::string>& codes) {
    std::vector<std::string> out;
    for (const auto& c : codes) out.push_back(w.execute(c));
    return out;
}

}  // namespace

TEST(WumpusWorld, ParsesAWorldFile) {
    const WorldLayout l = WumpusWorld::parse(kTextbook, "textbook");
    EXPECT_EQ(l.size, 4);
    EXPECT_EQ(l.wumpus, (Square{1, 3}));
    ASSERT_EQ(l.pits.size(), 3u);
    EXPECT_EQ(l.pits[2], (Square{4, 4}));
    ASSERT_EQ(l.golds.size(), 1u);
    EXPECT_EQ(l.golds[0], (Square{2, 3}));
}

TEST(WumpusWorld, RejectsBadWorldFiles) {
    EXPECT_THROW(WumpusWorld::parse("wumpus 2 2\n", "x"), std::invalid_argument);          // size first
    EXPECT_THROW(WumpusWorld::parse("size 4\n", "x"), std::invalid_argument);              // no wumpus
    EXPECT_THROW(WumpusWorld::parse("size 4\nwumpus 1 1\n", "x"), std::invalid_argument);  // at the entrance
    EXPECT_THROW(WumpusWorld::parse("size 4\nwumpus 2 2\npit 5 1\n", "x"), std::invalid_argument);
    EXPECT_THROW(WumpusWorld::parse("size 4\nwumpus 2 2\npit 1 1\n", "x"), std::invalid_argument);
    EXPECT_THROW(WumpusWorld::parse("size 4\nwumpus 2 2\nwumpus 3 3\n", "x"), std::invalid_argument);
    EXPECT_THROW(WumpusWorld::parse("size 4\nwumpus 2 2\ndragon 3 3\n", "x"), std::invalid_argument);
    try {
        WumpusWorld::parse("size 4\n\nwumpus 2 2\npit x\n", "w.txt");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("w.txt:4"), std::string::npos) << e.what();
    }
}

TEST(WumpusWorld, NothingBeforeEntering) {
    WumpusWorld w = textbook();
    EXPECT_EQ(run(w, {"moveFwd", "smell", "climb"}), (std::vector<std::string>{"failed", "failed", "failed"}));
    EXPECT_EQ(w.execute("enter"), "ok");
    EXPECT_TRUE(w.inside());
    EXPECT_EQ(w.agent(), (Square{1, 1}));
    EXPECT_EQ(w.heading(), Heading::right);
}

TEST(WumpusWorld, PerceptsOfTheTextbookWorld) {
    WumpusWorld w = textbook();
    w.execute("enter");
    // (1,1): nothing
    EXPECT_EQ(run(w, {"smell", "senseBreeze", "senseGold"}), (std::vector<std::string>{"0", "0", "0"}));
    // (2,1): breeze from (3,1)
    w.execute("moveFwd");
    EXPECT_EQ(w.agent(), (Square{2, 1}));
    EXPECT_EQ(run(w, {"smell", "senseBreeze", "senseGold"}), (std::vector<std::string>{"0", "1", "0"}));
    // back to (1,1), up to (1,2): stench from (1,3)
    run(w, {"turn", "turn", "moveFwd", "turn", "moveFwd"});
    EXPECT_EQ(w.agent(), (Square{1, 2}));
    EXPECT_EQ(w.heading(), Heading::up);
    EXPECT_EQ(run(w, {"smell", "senseBreeze", "senseGold"}), (std::vector<std::string>{"1", "0", "0"}));
    // (2,2) then (2,3): stench, breeze and glitter
    run(w, {"turn", "moveFwd", "turn", "turn", "turn", "moveFwd"});
    EXPECT_EQ(w.agent(), (Square{2, 3}));
    EXPECT_EQ(run(w, {"smell", "senseBreeze", "senseGold", "senseGlitter"}),
              (std::vector<std::string>{"1", "1", "1", "1"}));
    EXPECT_EQ(w.execute("pickGold"), "ok");
    EXPECT_EQ(w.execute("senseGold"), "0");
    EXPECT_EQ(w.execute("pickGold"), "failed");
    EXPECT_EQ(w.gold_carried(), 1);
}

TEST(WumpusWorld, TurnIsClockwise) {
    WumpusWorld w = textbook();
    w.execute("enter");
    std::vector<Heading> seen;
    for (int i = 0; i < 4; ++i) {
        w.execute("turn");
        seen.push_back(w.heading());
    }
    EXPECT_EQ(seen, (std::vector<Heading>{Heading::down, Heading::left, Heading::up, Heading::right}));
}

TEST(WumpusWorld, WallBumpStays) {
    WumpusWorld w = textbook();
    w.execute("enter");
    run(w, {"turn", "turn"});  // facing left at (1,1)
    EXPECT_EQ(w.execute("moveFwd"), "ok");
    EXPECT_EQ(w.agent(), (Square{1, 1}));
    EXPECT_TRUE(w.alive());
}

TEST(WumpusWorld, PitKills) {
    WumpusWorld w = textbook();
    w.execute("enter");
    EXPECT_EQ(run(w, {"moveFwd", "moveFwd"}), (std::vector<std::string>{"ok", "failed"}));
    EXPECT_FALSE(w.alive());
    EXPECT_EQ(w.execute("turn"), "failed");  // the dead do nothing
    EXPECT_EQ(w.execute("climb"), "failed");
}

TEST(WumpusWorld, LiveWumpusKillsDeadOneDoesNot) {
    {
        WumpusWorld w = textbook();
        w.execute("enter");
        EXPECT_EQ(run(w, {"turn", "turn", "turn", "moveFwd", "moveFwd"}),
                  (std::vector<std::string>{"ok", "ok", "ok", "ok", "failed"}));
        EXPECT_FALSE(w.alive());
    }
    WumpusWorld w = textbook();
    w.execute("enter");
    run(w, {"turn", "turn", "turn"});  // facing up at (1,1): the Wumpus at (1,3) in line
    EXPECT_FALSE(w.take_scream());
    EXPECT_EQ(w.execute("shootFwd"), "ok");
    EXPECT_TRUE(w.take_scream());
    EXPECT_FALSE(w.take_scream());  // once
    EXPECT_FALSE(w.wumpus_alive());
    EXPECT_EQ(w.execute("shootFwd"), "failed");  // one arrow
    EXPECT_EQ(run(w, {"moveFwd", "moveFwd"}), (std::vector<std::string>{"ok", "ok"}));
    EXPECT_TRUE(w.alive());
    EXPECT_EQ(w.execute("smell"), "1");  // a dead Wumpus still stinks
}

TEST(WumpusWorld, MissDoesNotScream) {
    WumpusWorld w = textbook();
    w.execute("enter");
    EXPECT_EQ(w.execute("shootFwd"), "ok");  // along row 1: no Wumpus there
    EXPECT_FALSE(w.take_scream());
    EXPECT_TRUE(w.wumpus_alive());
}

TEST(WumpusWorld, ClimbOnlyAtTheEntrance) {
    WumpusWorld w = textbook();
    w.execute("enter");
    w.execute("moveFwd");
    EXPECT_EQ(w.execute("climb"), "failed");
    run(w, {"turn", "turn", "moveFwd"});
    EXPECT_EQ(w.execute("climb"), "ok");
    EXPECT_TRUE(w.climbed());
    EXPECT_FALSE(w.inside());
    EXPECT_EQ(w.execute("moveFwd"), "failed");
}

TEST(WumpusWorld, ResultLineAndScore) {
    WumpusWorld w = textbook();
    // to the gold and back: 1000 - 19 actions
    run(w, {"enter", "turn", "turn", "turn", "moveFwd", "turn", "moveFwd", "turn", "turn", "turn", "moveFwd",
            "pickGold", "turn", "turn", "moveFwd", "moveFwd", "turn", "moveFwd", "climb"});
    EXPECT_EQ(w.actions(), 19);
    EXPECT_EQ(w.score(), 1000 - 19);
    EXPECT_EQ(w.result_line(), "wumpus result: world=textbook size=4 actions=19 gold=1 alive=1 climbed=1 score=981");
}

TEST(WumpusWorld, ResetRestoresTheWorld) {
    WumpusWorld w = textbook();
    run(w, {"enter", "turn", "turn", "turn", "shootFwd", "moveFwd"});
    EXPECT_EQ(w.execute("reset"), "ok");
    EXPECT_FALSE(w.inside());
    EXPECT_TRUE(w.wumpus_alive());
    EXPECT_EQ(w.actions(), 0);
    run(w, {"enter", "turn", "turn", "turn", "moveFwd"});
    EXPECT_EQ(w.execute("moveFwd"), "failed");  // the Wumpus is back
}

TEST(WumpusWorld, UnknownCodeFails) {
    WumpusWorld w = textbook();
    w.execute("enter");
    EXPECT_EQ(w.execute("fly"), "failed");
    EXPECT_EQ(w.actions(), 1);
}

TEST(WumpusWorld, SeededGenerationRepeatsAndRespectsTheRules) {
    const WorldLayout a = WumpusWorld::generate(8, 10, 1, 42);
    const WorldLayout b = WumpusWorld::generate(8, 10, 1, 42);
    EXPECT_EQ(a.pits, b.pits);
    EXPECT_EQ(a.wumpus, b.wumpus);
    EXPECT_EQ(a.golds, b.golds);
    EXPECT_EQ(a.id, "seed:42");
    std::set<std::string> different;
    for (unsigned long seed = 1; seed <= 50; ++seed) {
        const WorldLayout w = WumpusWorld::generate(8, 10, 1, seed);
        ASSERT_EQ(w.golds.size(), 1u);
        EXPECT_FALSE(w.wumpus == (Square{1, 1}));
        EXPECT_FALSE(w.golds[0] == (Square{1, 1}));
        for (const Square& p : w.pits) {
            EXPECT_FALSE(p == (Square{1, 1}));
            EXPECT_FALSE(p == w.wumpus);
            EXPECT_FALSE(p == w.golds[0]);
        }
        different.insert(std::to_string(w.wumpus.x) + "," + std::to_string(w.wumpus.y));
    }
    EXPECT_GT(different.size(), 10u);
    const WorldLayout none = WumpusWorld::generate(8, 0, 2, 3);
    EXPECT_TRUE(none.pits.empty());
    EXPECT_EQ(none.golds.size(), 2u);
    const WorldLayout all = WumpusWorld::generate(4, 100, 1, 3);
    EXPECT_EQ(all.pits.size(), 15u);
}

TEST(WumpusWorld, RendersTheGrid) {
    WumpusWorld w = textbook();
    w.execute("enter");
    const std::string grid = w.render();
    EXPECT_NE(grid.find("| W   .g  P   .  |"), std::string::npos) << grid;
    EXPECT_NE(grid.find("|A>   .   P   .  |"), std::string::npos) << grid;
}

// The rules of the 2002-2015 standard device (Env/env_wumpus.pl), which
// legacy Wumpus domains were written against (WumpusRules::legacy).
namespace {
WumpusWorld legacy_textbook() {
    return WumpusWorld(WumpusWorld::parse(kTextbook, "textbook"), indigologd::devices::WumpusRules::legacy);
}
}  // namespace

TEST(WumpusWorldLegacy, StartsInsideAtTheEntranceWithoutEnter) {
    WumpusWorld w = legacy_textbook();
    EXPECT_TRUE(w.inside());
    EXPECT_EQ(w.agent(), (Square{1, 1}));
    EXPECT_EQ(w.heading(), Heading::right);
    EXPECT_EQ(w.execute("senseBreeze"), "0");
    EXPECT_EQ(w.execute("moveFwd"), "1");  // to (2,1), next to the pit at (3,1)
    EXPECT_EQ(w.execute("senseBreeze"), "1");
    EXPECT_EQ(w.execute("smell"), "0");
}

TEST(WumpusWorldLegacy, WalkingIntoAPitAnswersOneAndKills) {
    WumpusWorld w = legacy_textbook();
    EXPECT_EQ(run(w, {"moveFwd", "moveFwd"}), (std::vector<std::string>{"1", "1"}));  // (3,1) is a pit
    EXPECT_FALSE(w.alive());
    // Dead: the actions the old device knew fail, the others are ok.
    EXPECT_EQ(run(w, {"moveFwd", "turn", "smell", "senseBreeze", "senseGold", "pickGold", "shootFwd"}),
              (std::vector<std::string>(7, "failed")));
    EXPECT_EQ(w.execute("climb"), "ok");
    EXPECT_EQ(w.execute("enter"), "ok");
}

TEST(WumpusWorldLegacy, WalkingOffTheGridKills) {
    WumpusWorld w = legacy_textbook();
    EXPECT_EQ(run(w, {"turn", "moveFwd"}), (std::vector<std::string>{"1", "1"}));  // down from (1,1)
    EXPECT_FALSE(w.alive());
}

TEST(WumpusWorldLegacy, TheShotScreamsOnceAndTheArrowIsGone) {
    WumpusWorld w = legacy_textbook();  // the Wumpus at (1,3): face up from (1,1)
    EXPECT_EQ(run(w, {"turn", "turn", "turn"}), (std::vector<std::string>{"1", "1", "1"}));
    EXPECT_EQ(w.heading(), Heading::up);
    EXPECT_EQ(w.execute("smell"), "0");
    EXPECT_EQ(w.execute("shootFwd"), "1");
    EXPECT_TRUE(w.take_scream());
    EXPECT_FALSE(w.take_scream());
    EXPECT_FALSE(w.wumpus_alive());
    EXPECT_EQ(w.execute("shootFwd"), "failed");  // one arrow
    EXPECT_EQ(run(w, {"moveFwd", "moveFwd"}), (std::vector<std::string>{"1", "1"}));  // onto the dead Wumpus
    EXPECT_TRUE(w.alive());
}

TEST(WumpusWorldLegacy, AMissIsSilentAndTheSensingShotAnswersZero) {
    WumpusWorld a = legacy_textbook();
    EXPECT_EQ(a.execute("shootFwd"), "1");  // right along y=1: no Wumpus
    EXPECT_FALSE(a.take_scream());
    WumpusWorld b = legacy_textbook();
    EXPECT_EQ(b.execute("shoot"), "0");
    WumpusWorld c = legacy_textbook();
    EXPECT_EQ(run(c, {"turn", "turn", "turn", "shoot"}), (std::vector<std::string>{"1", "1", "1", "1"}));
    EXPECT_FALSE(c.take_scream());  // the sensing shot tells by its outcome
}

TEST(WumpusWorldLegacy, GoldAndUnknownActions) {
    WumpusWorld w = legacy_textbook();  // gold at (2,3)
    EXPECT_EQ(w.execute("pickGold"), "1");  // nothing here: still 1
    EXPECT_EQ(w.gold_carried(), 0);
    EXPECT_EQ(run(w, {"moveFwd", "turn", "turn", "turn", "moveFwd", "moveFwd", "senseGold", "pickGold", "senseGold"}),
              (std::vector<std::string>{"1", "1", "1", "1", "1", "1", "1", "1", "0"}));
    EXPECT_EQ(w.gold_carried(), 1);
    EXPECT_EQ(w.execute("dance"), "ok");
}

TEST(WumpusWorldLegacy, RandomWorldsKeepTheOldDevicesRanges) {
    for (unsigned long seed = 1; seed <= 50; ++seed) {
        const WorldLayout l = WumpusWorld::generate_legacy(8, 20, 2, seed);
        EXPECT_EQ(l.size, 8);
        EXPECT_FALSE(l.wumpus == (Square{1, 1}));
        EXPECT_LT(l.wumpus.x, 8);
        EXPECT_LT(l.wumpus.y, 8);
        ASSERT_EQ(l.golds.size(), 2u);
        for (const Square& g : l.golds) {
            EXPECT_LT(g.x, 8);
            EXPECT_LT(g.y, 8);
            EXPECT_FALSE(g == l.wumpus);
            for (const Square& p : l.pits) EXPECT_FALSE(g == p);
        }
        for (const Square& p : l.pits) EXPECT_FALSE(p == (Square{1, 1}) || p == l.wumpus);
    }
    EXPECT_EQ(WumpusWorld::generate_legacy(8, 20, 1, 7).pits, WumpusWorld::generate_legacy(8, 20, 1, 7).pits);
}

// The actions of the 2015 Wumpus-FLUX agent (its perform/2): enter and
// climb fall to the old device's catch-all (`ok`, nothing moves), the
// separate sensing actions answer 1/0, the sensing shot 1/0.
TEST(WumpusWorldLegacy, TheFluxAgentsActions) {
    WumpusWorld w = legacy_textbook();
    EXPECT_EQ(w.execute("enter"), "ok");
    EXPECT_EQ(w.agent(), (Square{1, 1}));
    EXPECT_EQ(w.heading(), Heading::right);
    EXPECT_EQ(run(w, {"smell", "senseBreeze", "senseGold"}), (std::vector<std::string>{"0", "0", "0"}));
    EXPECT_EQ(run(w, {"moveFwd", "smell", "senseBreeze", "senseGold"}),
              (std::vector<std::string>{"1", "0", "1", "0"}));  // (2,1): next to the pit at (3,1)
    EXPECT_EQ(w.execute("climb"), "ok");  // not at the entrance: answered, not climbed
    EXPECT_FALSE(w.climbed());
    EXPECT_EQ(run(w, {"turn", "turn", "moveFwd", "climb"}), (std::vector<std::string>{"1", "1", "1", "ok"}));
    EXPECT_TRUE(w.climbed());
    EXPECT_EQ(w.execute("shoot"), "0");  // left along y=1 from (1,1): no Wumpus
    EXPECT_EQ(w.execute("shoot"), "failed");  // no arrow left
}
