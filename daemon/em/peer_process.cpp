#include "em/peer_process.hpp"

#include <arpa/inet.h>
#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace indigologd::em {

namespace {

// The inode of the socket whose local end is `from` and remote end `to`.
// One sscanf per line (a busy machine has hundreds of sockets).
std::optional<unsigned long> socket_inode(in_addr from, unsigned short from_port, in_addr to, unsigned short to_port) {
    std::FILE* table = std::fopen("/proc/net/tcp", "re");
    if (!table) return std::nullopt;
    char line[512];
    std::optional<unsigned long> found;
    bool header = true;
    while (std::fgets(line, sizeof line, table)) {
        if (header) {
            header = false;
            continue;
        }
        unsigned long la = 0, ra = 0, inode = 0;
        unsigned lp = 0, rp = 0;
        // sl local rem st tx:rx tr:when retrnsmt uid timeout inode
        if (std::sscanf(line, " %*s %8lx:%4x %8lx:%4x %*s %*s %*s %*s %*s %*s %lu", &la, &lp, &ra, &rp, &inode) != 5)
            continue;
        if (la == from.s_addr && lp == from_port && ra == to.s_addr && rp == to_port) {
            found = inode;
            break;
        }
    }
    std::fclose(table);
    return found;
}

// The process group of `pid`, from /proc/PID/stat (the field after the
// parenthesised command name, which may itself hold spaces or parentheses).
pid_t group_of(const std::string& pid) {
    // One open and one read: the whole machine's processes are read this way.
    const std::string path = "/proc/" + pid + "/stat";
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    char text[1024];
    const ssize_t n = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (n <= 0) return -1;
    text[n] = '\0';
    const char* close = std::strrchr(text, ')');
    if (!close) return -1;
    char state = 0;
    long ppid = 0, pgrp = -1;
    if (std::sscanf(close + 1, " %c %ld %ld", &state, &ppid, &pgrp) != 3) return -1;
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

// `pid` or one of its descendants in group `pgid` holds `target`
// (depth-limited: a device's processes are a few levels below the keeper).
bool descendant_holds(const std::string& pid, pid_t pgid, const std::string& target, int depth) {
    if (depth > 8) return false;
    if (group_of(pid) == pgid && holds_inode(pid, target)) return true;
    const std::string tasks = "/proc/" + pid + "/task";
    DIR* dir = ::opendir(tasks.c_str());
    if (!dir) return false;
    std::vector<std::string> children;
    while (dirent* entry = ::readdir(dir)) {
        if (entry->d_name[0] == '.') continue;
        std::ifstream list(tasks + "/" + entry->d_name + "/children");
        std::string child;
        while (list >> child) children.push_back(child);
    }
    ::closedir(dir);
    for (const std::string& child : children)
        if (descendant_holds(child, pgid, target, depth + 1)) return true;
    return false;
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
    // A socket the daemon's own process holds is never a device's: a fork
    // copies the daemon's descriptors into the keeper until it closes them,
    // so without this a connection made from inside the daemon in that
    // window would look like the device's own.
    if (holds_inode(std::to_string(::getpid()), target)) return false;
    // First the group leader and its descendants (/proc/PID/task/TID/children):
    // a device is the keeper's child or grandchild, so this finds it
    // without reading every process of the machine.
    if (descendant_holds(std::to_string(pgid), pgid, target, 0)) return true;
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
