#pragma once
// Whether a loopback TCP connection comes from a given process group: the
// kernel's socket table (/proc/net/tcp) gives the inode of the peer's end,
// and the descriptors of the group's processes (/proc/PID/fd, readable for
// our own children) show who holds it. This is how the device port tells
// the device it started from any other local process when the device
// speaks a framing that cannot carry a secret. Linux only; elsewhere, or
// when the tables cannot be read, the answer is "cannot tell".
#include <sys/types.h>

#include <optional>
#include <string>

namespace indigologd::em {

// `peer` is the connecting side (the accepted socket's remote end), `local`
// our side; IPv4 dotted quads. True: a process of group `pgid` holds the
// peer's socket; false: none does; nullopt: cannot tell.
std::optional<bool> peer_in_process_group(const std::string& peer_ip, unsigned short peer_port,
                                          const std::string& local_ip, unsigned short local_port, pid_t pgid);

}  // namespace indigologd::em
