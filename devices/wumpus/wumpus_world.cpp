#include "wumpus_world.hpp"

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace indigologd::devices {

namespace {

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

char heading_mark(Heading h) {
    switch (h) {
        case Heading::right: return '>';
        case Heading::down: return 'v';
        case Heading::left: return '<';
        case Heading::up: return '^';
    }
    return '?';
}

}  // namespace

WumpusWorld::WumpusWorld(WorldLayout layout, WumpusRules rules) : layout_(std::move(layout)), rules_(rules) {
    restart();
}

void WumpusWorld::restart() {
    golds_left_ = layout_.golds;
    agent_ = {1, 1};
    heading_ = Heading::right;
    inside_ = rules_ == WumpusRules::legacy;  // the old device's robot starts inside
    alive_ = true;
    climbed_ = false;
    wumpus_alive_ = true;
    arrow_ = true;
    scream_ = false;
    carried_ = actions_ = shots_ = 0;
}

WorldLayout WumpusWorld::generate(int size, int ppits, int golds, unsigned long seed) {
    if (size < 2) throw std::invalid_argument("size must be at least 2");
    std::mt19937 random(static_cast<std::mt19937::result_type>(seed));
    WorldLayout w;
    w.size = size;
    w.id = "seed:" + std::to_string(seed);
    std::vector<Square> free;
    for (int y = 1; y <= size; ++y)
        for (int x = 1; x <= size; ++x) {
            if (x == 1 && y == 1) continue;
            if (static_cast<int>(random() % 100) < ppits)
                w.pits.push_back({x, y});
            else
                free.push_back({x, y});
        }
    if (free.empty()) free.push_back({size, size});
    w.wumpus = free[random() % free.size()];
    for (int g = 0; g < golds && !free.empty(); ++g) {
        const std::size_t i = random() % free.size();
        w.golds.push_back(free[i]);
        free.erase(free.begin() + static_cast<long>(i));
    }
    return w;
}

WorldLayout WumpusWorld::generate_legacy(int size, int ppits, int golds, unsigned long seed) {
    if (size < 3) throw std::invalid_argument("size must be at least 3");
    std::mt19937 random(static_cast<std::mt19937::result_type>(seed));
    WorldLayout w;
    w.size = size;
    w.id = "legacy-seed:" + std::to_string(seed);
    std::vector<Square> taken{{1, 1}};
    const auto is_taken = [&](Square s) { return std::find(taken.begin(), taken.end(), s) != taken.end(); };
    // Squares strictly inside 1..size-1 on both axes: (size-1)^2 - 1 >= 3 free.
    const auto random_free = [&] {
        for (;;) {
            const Square s{1 + static_cast<int>(random() % static_cast<unsigned>(size - 1)),
                           1 + static_cast<int>(random() % static_cast<unsigned>(size - 1))};
            if (!is_taken(s)) return s;
        }
    };
    w.wumpus = random_free();
    taken.push_back(w.wumpus);
    for (int y = 1; y <= size; ++y)
        for (int x = 1; x <= size; ++x) {
            const Square s{x, y};
            if (is_taken(s)) continue;
            if (1 + static_cast<int>(random() % 99) <= ppits) w.pits.push_back(s);
        }
    taken.insert(taken.end(), w.pits.begin(), w.pits.end());
    for (int g = 0; g < golds; ++g) {
        bool room = false;
        for (int y = 1; y < size && !room; ++y)
            for (int x = 1; x < size && !room; ++x) room = !is_taken({x, y});
        if (!room) break;
        w.golds.push_back(random_free());
        taken.push_back(w.golds.back());
    }
    return w;
}

WorldLayout WumpusWorld::parse(const std::string& text, const std::string& id) {
    WorldLayout w;
    w.id = id;
    bool sized = false, wumpus = false;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    auto fail = [&](const std::string& why) {
        throw std::invalid_argument(id + ":" + std::to_string(number) + ": " + why);
    };
    while (std::getline(in, line)) {
        ++number;
        line = trimmed(line.substr(0, line.find('#')));
        if (line.empty()) continue;
        std::istringstream words(line);
        std::string item;
        words >> item;
        if (item == "size") {
            if (!(words >> w.size) || w.size < 2) fail("size N with N >= 2 expected");
            sized = true;
            continue;
        }
        Square s;
        if (!(words >> s.x >> s.y)) fail("`" + item + " X Y` expected");
        if (!sized) fail("the size must come first");
        if (s.x < 1 || s.y < 1 || s.x > w.size || s.y > w.size) fail("square outside the grid");
        if (item == "wumpus") {
            if (wumpus) fail("a second wumpus");
            if (s == Square{1, 1}) fail("the wumpus cannot be at the entrance");
            w.wumpus = s;
            wumpus = true;
        } else if (item == "pit") {
            if (s == Square{1, 1}) fail("no pit at the entrance");
            w.pits.push_back(s);
        } else if (item == "gold") {
            w.golds.push_back(s);
        } else {
            fail("unknown item `" + item + "`");
        }
    }
    if (!sized) fail("no size");
    if (!wumpus) fail("no wumpus");
    return w;
}

WorldLayout WumpusWorld::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument("cannot read world file " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), "file:" + path);
}

bool WumpusWorld::pit_at(Square s) const {
    return std::find(layout_.pits.begin(), layout_.pits.end(), s) != layout_.pits.end();
}

bool WumpusWorld::gold_at(Square s) const {
    return std::find(golds_left_.begin(), golds_left_.end(), s) != golds_left_.end();
}

std::optional<Square> WumpusWorld::ahead(Square s, Heading h) const {
    switch (h) {
        case Heading::right: ++s.x; break;
        case Heading::down: --s.y; break;
        case Heading::left: --s.x; break;
        case Heading::up: ++s.y; break;
    }
    if (!in_grid(s)) return std::nullopt;
    return s;
}

bool WumpusWorld::breeze() const {
    for (Heading h : {Heading::right, Heading::down, Heading::left, Heading::up})
        if (auto n = ahead(agent_, h); n && pit_at(*n)) return true;
    return false;
}

// The stench is felt on the Wumpus's square and next to it, dead or alive.
bool WumpusWorld::stench() const {
    if (agent_ == layout_.wumpus) return true;
    for (Heading h : {Heading::right, Heading::down, Heading::left, Heading::up})
        if (auto n = ahead(agent_, h); n && *n == layout_.wumpus) return true;
    return false;
}

bool WumpusWorld::adjacent(Square a, Square b) const {
    for (Heading h : {Heading::right, Heading::down, Heading::left, Heading::up})
        if (auto n = ahead(a, h); n && *n == b) return true;
    return false;
}

// The rules of Env/env_wumpus.pl (2002-2015), learnt from its behaviour.
std::string WumpusWorld::execute_legacy(const std::string& code) {
    ++actions_;
    const auto one_if = [](bool b) { return std::string(b ? "1" : "0"); };
    if (code == "moveFwd") {
        if (!alive_) return "failed";
        Square next = agent_;
        switch (heading_) {
            case Heading::right: ++next.x; break;
            case Heading::down: --next.y; break;
            case Heading::left: --next.x; break;
            case Heading::up: ++next.y; break;
        }
        agent_ = next;  // off the grid too: the robot falls off and dies
        if (!in_grid(agent_) || pit_at(agent_) || (wumpus_alive_ && agent_ == layout_.wumpus)) alive_ = false;
        return "1";
    }
    if (code == "turn") {
        if (!alive_) return "failed";
        heading_ = static_cast<Heading>((static_cast<int>(heading_) + 1) % 4);
        return "1";
    }
    if (code == "shootFwd" || code == "shoot") {
        if (!alive_ || !arrow_) return "failed";
        arrow_ = false;
        ++shots_;
        // In line with the robot, its own square included; a dead Wumpus
        // in line screams again, as it did on the old device.
        bool hit = false;
        for (std::optional<Square> s = agent_; s; s = ahead(*s, heading_))
            if (*s == layout_.wumpus) hit = true;
        if (hit) wumpus_alive_ = false;
        if (code == "shoot") return one_if(hit);
        scream_ = hit;
        return "1";
    }
    if (code == "smell") return alive_ ? one_if(adjacent(agent_, layout_.wumpus)) : "failed";
    if (code == "senseBreeze") {
        if (!alive_) return "failed";
        bool breeze_here = false;
        for (const Square& p : layout_.pits) breeze_here = breeze_here || adjacent(agent_, p);
        return one_if(breeze_here);
    }
    if (code == "senseGold") return alive_ ? one_if(gold_at(agent_)) : "failed";
    if (code == "pickGold") {
        if (!alive_) return "failed";
        const auto before = golds_left_.size();
        golds_left_.erase(std::remove(golds_left_.begin(), golds_left_.end(), agent_), golds_left_.end());
        carried_ += static_cast<int>(before - golds_left_.size());
        return "1";
    }
    if (code == "climb" && agent_ == Square{1, 1} && alive_) climbed_ = true;
    return "ok";  // any other action: the old device printed it and answered ok
}

std::string WumpusWorld::execute(const std::string& raw) {
    const std::string code = trimmed(raw);
    if (rules_ == WumpusRules::legacy && code != "reset") return execute_legacy(code);
    if (code == "reset") {
        restart();
        return "ok";
    }
    ++actions_;
    if (code == "enter") {
        if (!alive_) return "failed";
        if (!inside_) {
            inside_ = true;
            climbed_ = false;
            agent_ = {1, 1};
            heading_ = Heading::right;
        }
        return "ok";
    }
    if (!inside_ || !alive_) return "failed";
    if (code == "moveFwd") {
        const auto next = ahead(agent_, heading_);
        if (!next) return "ok";  // bumped into the wall
        agent_ = *next;
        if (pit_at(agent_) || (wumpus_alive_ && agent_ == layout_.wumpus)) {
            alive_ = false;
            return "failed";
        }
        return "ok";
    }
    if (code == "turn") {
        heading_ = static_cast<Heading>((static_cast<int>(heading_) + 1) % 4);
        return "ok";
    }
    if (code == "shootFwd") {
        if (!arrow_) return "failed";
        arrow_ = false;
        ++shots_;
        for (auto s = ahead(agent_, heading_); s; s = ahead(*s, heading_))
            if (*s == layout_.wumpus && wumpus_alive_) {
                wumpus_alive_ = false;
                scream_ = true;
                break;
            }
        return "ok";
    }
    if (code == "pickGold") {
        const auto here = std::find(golds_left_.begin(), golds_left_.end(), agent_);
        if (here == golds_left_.end()) return "failed";
        golds_left_.erase(here);
        ++carried_;
        return "ok";
    }
    if (code == "climb") {
        if (!(agent_ == Square{1, 1})) return "failed";
        inside_ = false;
        climbed_ = true;
        return "ok";
    }
    if (code == "smell") return stench() ? "1" : "0";
    if (code == "senseBreeze") return breeze() ? "1" : "0";
    if (code == "senseGold" || code == "senseGlitter") return gold_at(agent_) ? "1" : "0";
    --actions_;
    return "failed";
}

bool WumpusWorld::take_scream() {
    const bool s = scream_;
    scream_ = false;
    return s;
}

int WumpusWorld::score() const {
    return (climbed_ ? 1000 * carried_ : 0) - actions_ - 10 * shots_ - (alive_ ? 0 : 1000);
}

std::string WumpusWorld::render() const {
    std::ostringstream out;
    const std::string rule = "+" + std::string(static_cast<std::size_t>(layout_.size) * 4, '-') + "+\n";
    out << rule;
    for (int y = layout_.size; y >= 1; --y) {
        out << "|";
        for (int x = 1; x <= layout_.size; ++x) {
            const Square s{x, y};
            std::string cell = " . ";
            if (pit_at(s)) cell = " P ";
            if (s == layout_.wumpus) cell = wumpus_alive_ ? " W " : " w ";
            if (gold_at(s)) cell[2] = 'g';
            if (inside_ && s == agent_) {
                cell[0] = alive_ ? 'A' : 'X';
                cell[1] = heading_mark(heading_);
            }
            out << cell << ' ';
        }
        out << "|\n";
    }
    out << rule;
    return out.str();
}

std::string WumpusWorld::result_line() const {
    std::ostringstream out;
    out << "wumpus result: world=" << layout_.id << " size=" << layout_.size << " actions=" << actions_
        << " gold=" << carried_ << " alive=" << (alive_ ? 1 : 0) << " climbed=" << (climbed_ ? 1 : 0)
        << " score=" << score();
    return out.str();
}

}  // namespace indigologd::devices
