#pragma once
// The Wumpus world (manual §7.1): an N×N grid of squares (x, y), x the
// column and y the row, both 1..N, (1,1) the entrance. Pits, one Wumpus
// and some gold; an agent that enters at (1,1) facing right. A pure
// simulator: execute() takes the agent's action codes and returns their
// outcomes; nothing here does I/O, so it can be tested square by square.
//
// A world file is text, one item per line, `#` starts a comment:
//   size 4          the grid is 4×4 (required, first)
//   wumpus 3 1      the Wumpus's square (exactly one)
//   pit 2 3         a pit (any number)
//   gold 3 1        a piece of gold (any number; may share the Wumpus's square)
#include <optional>
#include <string>
#include <vector>

namespace indigologd::devices {

struct Square {
    int x = 1, y = 1;
    bool operator==(const Square& o) const { return x == o.x && y == o.y; }
};

enum class Heading { right, down, left, up };  // clockwise order

// Whose rules the world plays by. `own`: the agent must `enter`, walking
// into danger or acting when it cannot answers `failed`. `legacy`: the
// rules of the 2002-2015 standard device (Env/env_wumpus.pl) that legacy
// Wumpus domains were written against: the agent starts inside at (1,1)
// facing right with one arrow (their domains never `enter`); moveFwd,
// turn, shootFwd and pickGold answer 1 while the agent lives (moveFwd into
// a pit, the live Wumpus or off the grid kills it), every action is
// `failed` for a dead agent except the ones the old device did not know
// (climb, enter, ...), which answer `ok` always.
enum class WumpusRules { own, legacy };

struct WorldLayout {
    int size = 8;
    Square wumpus{2, 2};
    std::vector<Square> pits;
    std::vector<Square> golds;
    std::string id;  // "seed:42", "file:worlds/a.txt"
};

class WumpusWorld {
public:
    explicit WumpusWorld(WorldLayout layout, WumpusRules rules = WumpusRules::own);

    // A random world: each square but (1,1) a pit with probability
    // ppits percent; the Wumpus and `golds` pieces of gold on squares that
    // are neither the entrance nor pits (gold may lie under the Wumpus).
    // The same seed gives the same world.
    static WorldLayout generate(int size, int ppits, int golds, unsigned long seed);
    // A random world drawn the way the old device drew it: the Wumpus and
    // the gold on squares with both coordinates in 1..size-1 (its random
    // squares never reached the last row or column), never on the entrance
    // or each other; then each remaining square a pit with probability
    // ppits/99; gold never under the Wumpus nor in a pit.
    static WorldLayout generate_legacy(int size, int ppits, int golds, unsigned long seed);
    // Throws std::invalid_argument with the line number on bad input.
    static WorldLayout parse(const std::string& text, const std::string& id);
    static WorldLayout load(const std::string& path);

    // The outcome of action `code`: "ok", "1"/"0" for the sensing actions
    // (smell, senseBreeze, senseGold or senseGlitter), "failed" for an
    // action that cannot be done (not entered, dead, climbing elsewhere
    // than (1,1), picking where there is no gold, no arrow, unknown code)
    // and for walking into a pit or a live Wumpus (the agent dies).
    // Under WumpusRules::legacy see WumpusRules (and `shoot`, a sensing
    // shot: 1 when it killed the Wumpus, else 0).
    std::string execute(const std::string& code);
    // True once after the arrow killed the Wumpus: report `scream` (under
    // the legacy rules before the outcome of the shot, as the old device did).
    bool take_scream();
    WumpusRules rules() const { return rules_; }

    std::string render() const;       // the grid, top row first
    std::string result_line() const;  // world, actions, gold, alive, climbed, score

    const WorldLayout& layout() const { return layout_; }
    Square agent() const { return agent_; }
    Heading heading() const { return heading_; }
    bool inside() const { return inside_; }
    bool alive() const { return alive_; }
    bool climbed() const { return climbed_; }
    bool wumpus_alive() const { return wumpus_alive_; }
    int gold_carried() const { return carried_; }
    int actions() const { return actions_; }
    int score() const;

private:
    bool in_grid(Square s) const { return s.x >= 1 && s.y >= 1 && s.x <= layout_.size && s.y <= layout_.size; }
    bool pit_at(Square s) const;
    bool gold_at(Square s) const;
    std::optional<Square> ahead(Square s, Heading h) const;
    bool breeze() const;
    bool stench() const;
    void restart();
    std::string execute_legacy(const std::string& code);
    bool adjacent(Square a, Square b) const;

    WorldLayout layout_;
    WumpusRules rules_ = WumpusRules::own;
    std::vector<Square> golds_left_;
    Square agent_{1, 1};
    Heading heading_ = Heading::right;
    bool inside_ = false, alive_ = true, climbed_ = false;
    bool wumpus_alive_ = true, arrow_ = true, scream_ = false;
    int carried_ = 0, actions_ = 0, shots_ = 0;
};

}  // namespace indigologd::devices
