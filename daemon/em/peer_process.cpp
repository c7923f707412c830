#include "em/peer_process.hpp"

#include <arpa/inet.h>
#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace indigologd::em {

namespace {

// "0100007F:A3C2" -> the raw 32-bit address (as the kernel printed it) and port.
bool parse_address(const std::string& text, unsigned long* address, unsigned* port) {
    const auto colon = text.find(':');
    if (colon != 8) return false;
    // strtoul's end pointer points into the text it read: keep each part alive.
    const std::string address_text = text.substr(0, 8);
    const std::string port_text = text.substr(9);
    char* end = nullptr;
    *address = std::strtoul(address_text.c_str(), &end, 16);
    if (*end) return false;
    *port = static_cast<unsigned>(std::strtoul(port_text.c_str(), &end, 16));
    return !*end;
}

// The inode of the socket whose local end is `from` and remote end `to`.
std::optional<unsigned long> socket_inode(in_addr from, unsigned short from_port, in_addr to, unsigned short to_port) {
    std::ifstream table("/proc/net/tcp");
    if (!table) return std::nullopt;
    std::string line;
    std::getline(table, line);  // header
    while (std::getline(table, line)) {
        std::istringstream fields(line);
        std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout;
        unsigned long inode = 0;
        if (!(fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode))
            continue;
        unsigned long la = 0, ra = 0;
        unsigned lp = 0, rp = 0;
        if (!parse_address(local, &la, &lp) || !parse_address(remote, &ra, &rp)) continue;
        if (la == from.s_addr && lp == from_port && ra == to.s_addr && rp == to_port) return inode;
    }
    return std::nullopt;
}

// The process group of `pid`, from /proc/PID/stat (the field after the
// parenthesised command name, which may itself hold spaces or parentheses).
pid_t group_of(const std::string& pid) {
    std::ifstream stat("/proc/" + pid + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close == std::string::npos) return -1;
    std::istringstream rest(text.substr(close + 1));
    std::string state;
    long ppid = 0, pgrp = -1;
    rest >> state >> ppid >> pgrp;
    return static_cast<pid_t>(pgrp);
}

bool holds_inode(const std::string& pid, const std::string& target) {
    const std::string path = "/proc/" + pid + "/fd";
    DIR* dir = ::opendir(path.c_str());
    if (!dir) return false;
    bool found = false;
    while (dirent* entry = ::readdir(dir)) {
        if (entry->d_name[0] == '.') continue;
        char buffer[128];
        const std::string link = path + "/" + entry->d_name;
        const ssize_t n = ::readlink(link.c_str(), buffer, sizeof buffer - 1);
        if (n <= 0) continue;
        buffer[n] = '\0';
        if (target == buffer) {
            found = true;
            break;
        }
    }
    ::closedir(dir);
    return found;
}

}  // namespace

std::optional<bool> peer_in_process_group(const std::string& peer_ip, unsigned short peer_port,
                                          const std::string& local_ip, unsigned short local_port, pid_t pgid) {
    if (pgid <= 0) return std::nullopt;
    in_addr peer{}, local{};
    if (::inet_pton(AF_INET, peer_ip.c_str(), &peer) != 1 || ::inet_pton(AF_INET, local_ip.c_str(), &local) != 1)
        return std::nullopt;
    const auto inode = socket_inode(peer, peer_port, local, local_port);
    if (!inode) return std::nullopt;  // gone already, or no table: cannot tell
    if (*inode == 0) return false;    // an orphaned socket belongs to nobody
    const std::string target = "socket:[" + std::to_string(*inode) + "]";
    DIR* proc = ::opendir("/proc");
    if (!proc) return std::nullopt;
    bool found = false;
    while (dirent* entry = ::readdir(proc)) {
        const std::string name = entry->d_name;
        if (name[0] < '0' || name[0] > '9') continue;
        if (group_of(name) != pgid) continue;
        if (holds_inode(name, target)) {
            found = true;
            break;
        }
    }
    ::closedir(proc);
    return found;
}

}  // namespace indigologd::em
