#include "em/environment_manager.hpp"

#include <fcntl.h>
#include <sys/random.h>

#include <algorithm>
#include <boost/asio.hpp>
#include <cerrno>
#include <cstring>
#include <future>
#include <optional>
#include <stdexcept>

#include "wire/accept_backoff.hpp"
#include "em/device_connection.hpp"
#include "em/device_process.hpp"
#include "em/peer_process.hpp"
#include "log/log.hpp"

namespace indigologd::em {

namespace asio = boost::asio;

struct EnvironmentManager::Device {
    enum class Status { starting, connected, dead, terminating, terminated };
    DeviceSpec spec;
    Status status = Status::starting;
    std::unique_ptr<DeviceProcess> process;
    std::shared_ptr<DeviceConnection> connection;
    std::string death;  // why it died, when dead
    bool exit_noticed = false;
    // The one-time secret of this start; cleared once shown, and at death.
    std::string token;
    bool verified = false;     // its connection showed the secret
    bool own_process = false;  // its connection comes from its own process group
    bool term_framed = false;  // its connection sent a frame in a term framing
    bool in_window = false;    // start_device() is waiting for it
    // The process group of the process spawned for this start (0: not
    // forked yet). Set on the io thread in the same handler as the fork, so
    // an accept handler (same thread) never sees the child without it.
    pid_t spawned_group = 0;
    std::chrono::steady_clock::time_point bound_at{};
};

struct EnvironmentManager::Pending {
    std::string device;
    bool done = false;
    bool cancelled = false;
    std::string outcome;
};

struct EnvironmentManager::Io {
    asio::io_context context;
    asio::executor_work_guard<asio::io_context::executor_type> work{asio::make_work_guard(context)};
    asio::ip::tcp::acceptor acceptor{context};
    asio::steady_timer accept_retry{context};
    asio::steady_timer process_timer{context};
    wire::AcceptBackoff backoff;
};

namespace {

// 128 random bits as hex, from the kernel's generator.
std::string new_token() {
    unsigned char bytes[16];
    std::size_t got = 0;
    while (got < sizeof bytes) {
        const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw std::runtime_error(std::string("no random bytes for a device secret: ") + std::strerror(errno));
        got += static_cast<std::size_t>(n);
    }
    static const char* digits = "0123456789abcdef";
    std::string token;
    for (unsigned char b : bytes) {
        token += digits[b >> 4];
        token += digits[b & 15];
    }
    return token;
}

// Comparison that takes as long whatever the first differing byte.
bool same_secret(const std::string& a, const std::string& b) {
    if (a.size() != b.size() || a.empty()) return false;
    unsigned char diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
    return diff == 0;
}

}  // namespace

const char* device_event_name(DeviceEvent::Kind kind) {
    switch (kind) {
        case DeviceEvent::Kind::started: return "started";
        case DeviceEvent::Kind::connected: return "connected";
        case DeviceEvent::Kind::died: return "died";
        case DeviceEvent::Kind::terminated: return "terminated";
    }
    return "unknown";
}

EnvironmentManager::EnvironmentManager(EnvironmentManagerConfig config, ActionExecutor* internal, ExogSink* sink,
                                       EventCallback on_event)
    : config_(std::move(config)), internal_(internal), sink_(sink), on_event_(std::move(on_event)),
      io_(std::make_unique<Io>()) {
    // The port is bound now, so that devices' command lines can name it and
    // nobody else takes it, but it listens only while a device starts: a
    // run without devices has no device port at all.
    try {
        const asio::ip::tcp::endpoint endpoint(asio::ip::make_address(config_.host), config_.port);
        io_->acceptor.open(endpoint.protocol());
        io_->acceptor.set_option(asio::ip::tcp::acceptor::reuse_address(true));
        ::fcntl(io_->acceptor.native_handle(), F_SETFD, FD_CLOEXEC);  // not for device processes
        io_->acceptor.bind(endpoint);
        port_ = io_->acceptor.local_endpoint().port();
    } catch (const boost::system::system_error& e) {
        throw std::runtime_error("environment manager cannot listen on " + config_.host + ":" +
                                 std::to_string(config_.port) + ": " + e.code().message());
    }
    watch_processes();
    io_thread_ = std::thread([this] { io_->context.run(); });
    log::debug("em") << "device port " << config_.host << ":" << port_ << " reserved (it listens only while a device starts)";
}

EnvironmentManager::~EnvironmentManager() { shutdown(); }

bool EnvironmentManager::listening() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return listening_;
}

bool EnvironmentManager::set_listening(bool on) {
    auto done = std::make_shared<std::promise<bool>>();
    std::future<bool> result = done->get_future();
    asio::post(io_->context, [this, on, done] {
        if (on) {
            done->set_value(open_listener_io());
        } else {
            close_listener_io();
            done->set_value(true);
        }
    });
    // Bounded: after shutdown() the io thread may be gone, and then the
    // port is closed anyway.
    if (result.wait_for(std::chrono::seconds(5)) != std::future_status::ready) return false;
    try {
        return result.get();
    } catch (const std::future_error&) {
        return false;
    }
}

bool EnvironmentManager::open_listener_io() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (listening_) return true;
        if (shut_down_) return false;
    }
    try {
        if (!io_->acceptor.is_open()) {
            const asio::ip::tcp::endpoint endpoint(asio::ip::make_address(config_.host), port_);
            io_->acceptor.open(endpoint.protocol());
            io_->acceptor.set_option(asio::ip::tcp::acceptor::reuse_address(true));
            ::fcntl(io_->acceptor.native_handle(), F_SETFD, FD_CLOEXEC);
            io_->acceptor.bind(endpoint);
        }
        io_->acceptor.listen();
    } catch (const boost::system::system_error& e) {
        log::error("em") << "cannot listen for devices on " << config_.host << ":" << port_ << ": "
                         << e.code().message();
        boost::system::error_code ignored;
        io_->acceptor.close(ignored);
        return false;
    }
    bool first;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        listening_ = true;
        first = !listened_before_;
        listened_before_ = true;
    }
    if (first) log::info("em") << "listening for devices on " << config_.host << ":" << port_;
    else log::debug("em") << "device port open again: a device is starting";
    accept_next();
    return true;
}

void EnvironmentManager::close_listener_io() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!listening_) return;
        listening_ = false;
    }
    boost::system::error_code ignored;
    io_->acceptor.close(ignored);
    io_->accept_retry.cancel();
    log::debug("em") << "device port closed: no device is starting";
    // Keep the port bound (not listening) for a device started later.
    try {
        const asio::ip::tcp::endpoint endpoint(asio::ip::make_address(config_.host), port_);
        io_->acceptor.open(endpoint.protocol());
        io_->acceptor.set_option(asio::ip::tcp::acceptor::reuse_address(true));
        ::fcntl(io_->acceptor.native_handle(), F_SETFD, FD_CLOEXEC);
        io_->acceptor.bind(endpoint);
    } catch (const boost::system::system_error& e) {
        io_->acceptor.close(ignored);
        log::debug("em") << "device port " << port_ << " not kept reserved: " << e.code().message();
    }
}

void EnvironmentManager::accept_next() {
    io_->acceptor.async_accept([this](const boost::system::error_code& ec, asio::ip::tcp::socket socket) {
        if (ec == asio::error::operation_aborted) return;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!listening_) return;
        }
        if (ec) {
            on_accept_failed(ec.message());
            return;
        }
        if (const long failures = io_->backoff.succeeded())
            log::info("em") << "device port: accepting again after " << failures << " failed accept(s)";
        // Who is calling: a process of the device being started, or not? The
        // kernel's tables tell, for the processes we started ourselves.
        pid_t group = 0;
        bool not_forked_yet = false;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!awaiting_.empty()) {
                const Device& front = *devices_.at(awaiting_.front());
                group = front.spawned_group;
                not_forked_yet = !front.spec.command.empty() && group <= 0;
            }
        }
        std::optional<bool> from_group;
        if (not_forked_yet) {
            from_group = false;  // the device we spawn does not exist yet: not its connection
        } else if (group > 0) {
            boost::system::error_code e1, e2;
            const auto remote = socket.remote_endpoint(e1);
            const auto local = socket.local_endpoint(e2);
            if (!e1 && !e2 && remote.address().is_v4())
                from_group = peer_in_process_group(remote.address().to_string(), remote.port(),
                                                   local.address().to_string(), local.port(), group);
        }
        DeviceConnection::Handlers handlers;
        handlers.on_message = [this](const auto& c, const wire::Message& m) { on_message(c, m); };
        handlers.on_closed = [this](const auto& c, const std::string& r) { on_closed(c, r); };
        on_accepted(std::make_shared<DeviceConnection>(std::move(socket), config_.limits, std::move(handlers)), group,
                    from_group);
        accept_next();
    });
}

void EnvironmentManager::on_accept_failed(const std::string& error) {
    // Out of descriptors the same connection fails again at once: wait, and
    // say so once in a while rather than once per try.
    const wire::AcceptBackoff::Retry retry = io_->backoff.failed();
    if (retry.log) {
        auto line = log::warn("em");
        line << "device port: accept failed: " << error << "; retrying in " << retry.delay.count() << " ms";
        if (retry.unlogged > 0) line << " (" << retry.unlogged << " more failures since the last line)";
    }
    io_->accept_retry.expires_after(retry.delay);
    io_->accept_retry.async_wait([this](const boost::system::error_code& ec) {
        if (ec) return;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!listening_) return;
        }
        accept_next();
    });
}

void EnvironmentManager::on_accepted(std::shared_ptr<DeviceConnection> connection, pid_t group,
                                     std::optional<bool> from_group) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (shut_down_) {
            refuse_locked(connection, "the environment manager is shutting down");
            return;
        }
        if (windows_open_ == 0) {
            refuse_locked(connection, "no device of ours is starting");
            return;
        }
        Device* front = awaiting_.empty() ? nullptr : devices_.at(awaiting_.front()).get();
        const bool same_group = front && group > 0 && front->spawned_group == group;
        // A device we spawn is only ever bound to a connection of its own
        // processes (before its fork, nobody's is); one started some other
        // way (no command) by order alone.
        const bool stranger =
            front && !front->spec.command.empty() && (!same_group || from_group == false);
        if (stranger) {
            // Not the device we started: only its secret could make it so.
            log::warn("em") << "device port: connection from " << connection->peer()
                            << " is not from the processes of device " << front->spec.name
                            << " (starting): not taken for it";
        }
        if (front && !stranger) {
            awaiting_.erase(awaiting_.begin());
            bind_locked(*front, connection);
            front->own_process = same_group && from_group == true;
        } else if (unbound_.size() < config_.max_extra_connections) {
            // Maybe the device itself, after someone else took its slot by
            // connecting first: its hello will tell.
            unbound_.push_back(connection);
            log::info("em") << "connection from " << connection->peer()
                            << " beyond the devices starting: it must say hello with a device's secret";
        } else {
            refuse_locked(connection, "more connections than devices starting");
            return;
        }
    }
    connection->start();
}

void EnvironmentManager::refuse_locked(const std::shared_ptr<DeviceConnection>& connection, const std::string& why) {
    log::warn("em") << "device port: connection from " << connection->peer() << " refused: " << why;
    unbound_.erase(std::remove(unbound_.begin(), unbound_.end(), connection), unbound_.end());
    if (Device* device = device_of_locked(connection)) unbind_locked(*device, why);
    connection->close("refused: " + why);
}

void EnvironmentManager::unbind_locked(Device& device, const std::string& why) {
    device.connection.reset();
    device.verified = false;
    device.own_process = false;
    device.term_framed = false;
    if (device.status == Device::Status::terminating) {
        device.status = Device::Status::terminated;  // nothing left to wait for
        changed_.notify_all();
        return;
    }
    if (device.status != Device::Status::connected) return;
    if (device.in_window) {
        device.status = Device::Status::starting;
        awaiting_.insert(awaiting_.begin(), device.spec.name);
        log::info("em") << "device " << device.spec.name << ": still waiting for its own connection";
        changed_.notify_all();
    } else {
        mark_dead_locked(device, "its connection was refused (" + why + ")");
    }
}

void EnvironmentManager::bind_locked(Device& device, const std::shared_ptr<DeviceConnection>& connection) {
    device.connection = connection;
    device.status = Device::Status::connected;
    device.death.clear();
    device.verified = false;
    device.own_process = false;
    device.term_framed = false;
    device.bound_at = std::chrono::steady_clock::now();
    connection->prefer_framing(device.spec.framing);
    const std::string peer = connection->peer();
    connection->set_label(device.spec.name);
    log::info("em") << "device " << device.spec.name << " connected from " << peer;
    emit_locked({DeviceEvent::Kind::connected, device.spec.name, peer});
    changed_.notify_all();
}

bool EnvironmentManager::settled_locked(const Device& device) const {
    return device.verified || device.term_framed || device.own_process ||
           std::chrono::steady_clock::now() - device.bound_at >= config_.settle_time;
}

EnvironmentManager::Device* EnvironmentManager::device_of_locked(const std::shared_ptr<DeviceConnection>& connection) {
    for (auto& [name, device] : devices_)
        if (device->connection == connection) return device.get();
    return nullptr;
}

void EnvironmentManager::on_message(const std::shared_ptr<DeviceConnection>& connection, const wire::Message& message) {
    std::unique_lock<std::mutex> lock(mutex_);
    Device* device = device_of_locked(connection);
    const bool extra = std::find(unbound_.begin(), unbound_.end(), connection) != unbound_.end();
    // A connection refused already: its refusal was logged, its frames are nothing.
    if (!device && !extra) return;
    if (message.type == wire::MessageType::hello) {
        on_hello(connection, message);
        return;
    }
    if (!device) {
        refuse_locked(connection, std::string("its first message is ") + wire::message_type_name(message.type) +
                                      ", not a hello with a device's secret");
        return;
    }
    if (!device->verified) {
        if (connection->read_framing() == wire::Framing::json_lines) {
            refuse_locked(connection, std::string("JSON ") + wire::message_type_name(message.type) +
                                          " before a hello with the device's secret");
            return;
        }
        if (!device->term_framed) {
            device->term_framed = true;  // a legacy device: start order is all it can show
            changed_.notify_all();
        }
    }
    switch (message.type) {
        case wire::MessageType::hello: return;  // handled above
        case wire::MessageType::sensing: {
            const auto it = pending_.find(message.number);
            if (it == pending_.end() || it->second.done) {
                log::warn("em") << "device " << device->spec.name << ": sensing for action " << message.number
                                << ", which is not waiting (late after a timeout?), dropped: " << message.text;
            } else if (it->second.device != device->spec.name) {
                log::warn("em") << "device " << device->spec.name << ": sensing for action " << message.number
                                << ", which was sent to " << it->second.device << ", dropped";
            } else {
                it->second.done = true;
                it->second.outcome = message.text;
                lock.unlock();  // the woken caller needs the lock at once
                changed_.notify_all();
            }
            return;
        }
        case wire::MessageType::exog: {
            const std::string name = device->spec.name;
            lock.unlock();
            if (!sink_) {
                log::warn("em") << "device " << name << ": exogenous code with nowhere to go: " << message.text;
            } else {
                ExogEvent event;
                event.kind = ExogEvent::Kind::device_code;
                event.text = message.text;
                event.source = name;
                sink_->push(std::move(event));
            }
            return;
        }
        case wire::MessageType::terminate:
            log::info("em") << "device " << device->spec.name << " says it terminates";
            return;
        case wire::MessageType::execute:
            log::warn("em") << "device " << device->spec.name << " sent an execute order: ignored";
            return;
    }
}

void EnvironmentManager::on_hello(const std::shared_ptr<DeviceConnection>& connection, const wire::Message& hello) {
    // mutex_ held (from on_message).
    Device* bound = device_of_locked(connection);
    if (bound && bound->verified) {
        if (bound->spec.name != hello.device)
            log::warn("em") << "device " << bound->spec.name << " says hello again as " << hello.device
                            << ": ignored";
        return;
    }
    if (shut_down_) {
        // Too late to matter: a device of ours is being told to terminate,
        // anyone else is refused.
        if (!bound) refuse_locked(connection, "the environment manager is shutting down");
        return;
    }
    Device* owner = nullptr;
    for (auto& [name, device] : devices_) {
        const bool open = device->status == Device::Status::starting ||
                          (device->status == Device::Status::connected && !device->verified);
        if (open && same_secret(device->token, hello.token)) owner = device.get();
    }
    if (!owner) {
        const bool dead = devices_.count(hello.device) && devices_.at(hello.device)->status == Device::Status::dead;
        refuse_locked(connection, "hello as " + hello.device +
                                      (hello.token.empty() ? " without a device secret" : " with a secret that is not valid") +
                                      (dead ? " (that device is dead and stays so)" : ""));
        return;
    }
    if (bound && bound != owner) unbind_locked(*bound, "its connection belongs to device " + owner->spec.name);
    if (owner->connection && owner->connection != connection) {
        // Took the device's slot by connecting first, without its secret.
        auto other = owner->connection;
        log::warn("em") << "device port: connection from " << other->peer() << " refused: device "
                        << owner->spec.name << " itself said hello from " << connection->peer();
        owner->connection.reset();
        other->close("refused: not device " + owner->spec.name);
    }
    unbound_.erase(std::remove(unbound_.begin(), unbound_.end(), connection), unbound_.end());
    awaiting_.erase(std::remove(awaiting_.begin(), awaiting_.end(), owner->spec.name), awaiting_.end());
    if (owner->connection != connection) bind_locked(*owner, connection);
    owner->verified = true;
    owner->token.clear();  // one time
    if (owner->spec.name != hello.device)
        log::debug("em") << "device " << owner->spec.name << " says hello as " << hello.device << ": keeping "
                        << owner->spec.name << " (its secret says which it is)";
    changed_.notify_all();
}

void EnvironmentManager::on_closed(const std::shared_ptr<DeviceConnection>& connection, const std::string& reason) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        unbound_.erase(std::remove(unbound_.begin(), unbound_.end(), connection), unbound_.end());
        Device* device = device_of_locked(connection);
        if (!device) return;
        device->connection.reset();
        if (device->status == Device::Status::terminating) {
            device->status = Device::Status::terminated;
            log::info("em") << "device " << device->spec.name << " terminated";
            emit_locked({DeviceEvent::Kind::terminated, device->spec.name, reason});
            changed_.notify_all();
        } else {
            mark_dead_locked(*device, reason);
        }
    }
}

void EnvironmentManager::mark_dead_locked(Device& device, const std::string& reason) {
    device.status = Device::Status::dead;
    device.death = reason;
    device.token.clear();  // nobody takes over a dead device's name
    device.verified = false;
    awaiting_.erase(std::remove(awaiting_.begin(), awaiting_.end(), device.spec.name), awaiting_.end());
    if (device.connection) {
        device.connection->close(reason);
        device.connection.reset();
    }
    // The death is reported before its waiters wake, so that whoever traces
    // both sees the device die before its action fail.
    emit_locked({DeviceEvent::Kind::died, device.spec.name, reason});
    std::string failed_numbers;
    for (auto& [number, pending] : pending_) {
        if (pending.device != device.spec.name || pending.done) continue;
        pending.done = true;
        pending.outcome = "failed";
        failed_numbers += " " + std::to_string(number);
    }
    log::error("em") << "device " << device.spec.name << " died (" << reason << ")"
                     << (failed_numbers.empty() ? std::string() : "; failed action(s):" + failed_numbers);
    changed_.notify_all();
}

void EnvironmentManager::watch_processes() {
    io_->process_timer.expires_after(std::chrono::milliseconds(100));
    io_->process_timer.async_wait([this](const boost::system::error_code& ec) {
        if (ec) return;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            for (auto& [name, device] : devices_) {
                if (!device->process || device->exit_noticed || !device->process->poll_exited()) continue;
                device->exit_noticed = true;
                const std::string how = device->process->exit_description();
                if (device->status == Device::Status::starting) {
                    mark_dead_locked(*device, "process " + how + " before connecting");
                } else {
                    log::info("em") << "device " << name << ": process " << how;
                }
            }
            if (shut_down_) return;
        }
            watch_processes();
    });
}

void EnvironmentManager::emit_locked(const DeviceEvent& event) {
    if (on_event_) on_event_(event);
}

bool EnvironmentManager::start_device(const DeviceSpec& spec, const std::function<bool()>& launch) {
    const std::string command =
        spec.command.empty() ? "(started elsewhere)" : device_command_line(spec, config_.host, port_);
    Device* device = nullptr;
    std::string token;
    try {
        token = spec.token.empty() ? new_token() : spec.token;
    } catch (const std::exception& e) {
        log::error("em") << "device " << spec.name << ": " << e.what();
        return false;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (shut_down_ || cancelled_) return false;
        const auto it = devices_.find(spec.name);
        if (it != devices_.end() && (it->second->status == Device::Status::starting ||
                                     it->second->status == Device::Status::connected)) {
            log::error("em") << "device " << spec.name << " is already started";
            return false;
        }
        // A device started again keeps its object: a caller still waiting
        // on the earlier start must not be left with a dangling pointer.
        std::unique_ptr<Device>& slot = devices_[spec.name];
        if (!slot) slot = std::make_unique<Device>();
        device = slot.get();
        device->spec = spec;
        device->spec.token.clear();
        device->status = Device::Status::starting;
        device->process.reset();
        device->connection.reset();
        device->death.clear();
        device->exit_noticed = false;
        device->token = token;
        device->verified = false;
        device->term_framed = false;
        device->in_window = true;
        device->spawned_group = 0;
        ++windows_open_;
        awaiting_.push_back(spec.name);
        log::info("em") << "device " << spec.name << " starting: " << command;
        emit_locked({DeviceEvent::Kind::started, spec.name, command});
    }
    // Closes the start window; the port closes with the last one.
    const auto end_window = [&](std::unique_lock<std::mutex>& lock) {
        device->in_window = false;
        const bool last = --windows_open_ == 0;
        if (last) {
            const auto extras = unbound_;
            for (const auto& c : extras) refuse_locked(c, "no device is starting any more");
        }
        lock.unlock();
        if (last) set_listening(false);
    };
    if (!set_listening(true)) {
        std::unique_lock<std::mutex> lock(mutex_);
        mark_dead_locked(*device, "the device port cannot listen");
        end_window(lock);
        return false;
    }
    if (spec.command.empty() && launch && !launch()) {
        std::unique_lock<std::mutex> lock(mutex_);
        mark_dead_locked(*device, "could not be launched");
        end_window(lock);
        return false;
    }
    if (!spec.command.empty()) {
        try {
            // Forked on the EM's own thread, which lives until the devices
            // are stopped: the kernel ties a device's life to the thread
            // that started it (PR_SET_PDEATHSIG), and a caller's thread may
            // be gone long before.
            auto spawned = std::make_shared<std::promise<std::unique_ptr<DeviceProcess>>>();
            auto future = spawned->get_future();
            const bool inherit = config_.children_inherit_stdin;
            asio::post(io_->context, [this, device, spawned, command, inherit, token] {
                try {
                    auto process = DeviceProcess::spawn(command, inherit, token);
                    {
                        std::lock_guard<std::mutex> lock(mutex_);
                        device->spawned_group = process->pid();  // the keeper shell leads the group
                    }
                    spawned->set_value(std::move(process));
                } catch (...) {
                    spawned->set_exception(std::current_exception());
                }
            });
            if (future.wait_for(std::chrono::seconds(10)) != std::future_status::ready)
                throw std::runtime_error("cannot start `" + command + "`: the environment manager is stopping");
            auto process = future.get();
            std::lock_guard<std::mutex> lock(mutex_);
            device->process = std::move(process);
        } catch (const std::exception& e) {
            std::unique_lock<std::mutex> lock(mutex_);
            mark_dead_locked(*device, e.what());
            end_window(lock);
            return false;
        }
    }
    std::unique_lock<std::mutex> lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() + config_.connect_timeout;
    for (;;) {
        if (device->status != Device::Status::starting && device->status != Device::Status::connected) break;
        if (device->status == Device::Status::connected && settled_locked(*device)) break;
        if (cancelled_) break;  // the run ends before it starts
        const auto now = std::chrono::steady_clock::now();
        if (now >= deadline) break;
        auto wake = deadline;
        if (device->status == Device::Status::connected) wake = std::min(wake, device->bound_at + config_.settle_time);
        changed_.wait_until(lock, wake);
    }
    const bool connected = device->status == Device::Status::connected;
    DeviceProcess* to_stop = nullptr;
    if (device->status == Device::Status::starting) {
        mark_dead_locked(*device, cancelled_ ? std::string("the run ended before it connected")
                                             : "did not connect within " +
                                                   std::to_string(config_.connect_timeout.count()) + " ms");
        to_stop = device->process.get();
    }
    end_window(lock);
    if (to_stop) to_stop->stop(config_.terminate_grace);
    return connected;
}

ActionOutcome EnvironmentManager::failed(long number, const std::string& device) {
    ActionOutcome outcome;
    outcome.number = number;
    outcome.device = device;
    outcome.outcome = "failed";
    return outcome;
}

void EnvironmentManager::attach_executor(const std::string& name, ActionExecutor* executor) {
    std::lock_guard<std::mutex> lock(mutex_);
    attached_[name] = executor;
}

ActionOutcome EnvironmentManager::execute(const ActionOrder& order) {
    if (const auto it = attached_.find(order.device); it != attached_.end()) {
        long number;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            number = ++next_number_;
            if (cancelled_) return failed(number, order.device);
        }
        ActionOutcome outcome = it->second->execute(order);
        outcome.number = number;
        outcome.device = order.device;
        return outcome;
    }
    if (order.device == config_.internal_device) {
        long number;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            number = ++next_number_;
        }
        if (!internal_) {
            log::error("em") << "action " << order.action << " routed to " << order.device
                             << ", but there is no internal device: failed";
            return failed(number, order.device);
        }
        ActionOutcome outcome = internal_->execute(order);
        outcome.number = number;
        outcome.device = order.device;
        return outcome;
    }

    std::unique_lock<std::mutex> lock(mutex_);
    const long number = ++next_number_;
    if (cancelled_) {
        log::info("em") << "action " << number << " " << order.action << " on " << order.device
                        << ": the run is ending: failed";
        return failed(number, order.device);
    }
    const auto it = devices_.find(order.device);
    if (it == devices_.end()) {
        log::error("em") << "action " << number << " " << order.action << ": no device named " << order.device
                         << ": failed";
        return failed(number, order.device);
    }
    Device& device = *it->second;
    if (device.status != Device::Status::connected) {
        log::warn("em") << "action " << number << " " << order.action << ": device " << order.device
                        << " is not connected" << (device.death.empty() ? "" : " (" + device.death + ")")
                        << ": failed";
        return failed(number, order.device);
    }
    pending_[number].device = device.spec.name;
    wire::Message message;
    message.type = wire::MessageType::execute;
    message.number = number;
    message.sensing_action = order.sensing;
    message.text = order.code;
    device.connection->send(message);

    const auto done = [&] { return pending_.at(number).done; };
    bool answered;
    if (config_.action_timeout.count() > 0)
        answered = changed_.wait_for(lock, config_.action_timeout, done);
    else
        answered = (changed_.wait(lock, done), true);
    const auto entry = pending_.find(number);
    ActionOutcome outcome = failed(number, order.device);
    if (answered && entry->second.cancelled)
        log::warn("em") << "action " << number << " " << order.action << " on " << order.device
                        << ": the run is ending before its outcome: failed";
    else if (answered) outcome.outcome = entry->second.outcome;
    else
        log::warn("em") << "action " << number << " " << order.action << " on " << order.device
                        << ": no sensing within " << config_.action_timeout.count() << " ms: failed";
    pending_.erase(entry);
    return outcome;
}

std::vector<std::string> EnvironmentManager::device_names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> names;
    for (const auto& [name, device] : devices_) names.push_back(name);
    return names;
}

bool EnvironmentManager::device_alive(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = devices_.find(name);
    return it != devices_.end() && it->second->status == Device::Status::connected;
}

void EnvironmentManager::cancel_pending() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        cancelled_ = true;  // also ends the wait of a device starting now
        fail_pending_locked();
    }
    changed_.notify_all();
    for (const auto& entry : attached_) entry.second->cancel_pending();
}

void EnvironmentManager::fail_pending_locked() {
    for (auto& [number, pending] : pending_) {
        if (pending.done) continue;
        pending.done = true;
        pending.cancelled = true;
        pending.outcome = "failed";
    }
}

void EnvironmentManager::shutdown() {
    std::vector<std::pair<std::string, DeviceProcess*>> processes;
    std::vector<std::string> unresponsive;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (shut_down_) return;
        shut_down_ = true;
        cancelled_ = true;
        wire::Message terminate;
        terminate.type = wire::MessageType::terminate;
        for (auto& [name, device] : devices_) {
            if (device->status == Device::Status::connected) {
                device->status = Device::Status::terminating;
                device->connection->send(terminate);
            } else if (device->status == Device::Status::starting) {
                device->status = Device::Status::terminated;
            }
            if (device->process) processes.emplace_back(name, device->process.get());
        }
        awaiting_.clear();
        fail_pending_locked();
        changed_.notify_all();
        const auto all_closed = [&] {
            return std::none_of(devices_.begin(), devices_.end(),
                                [](const auto& d) { return d.second->status == Device::Status::terminating; });
        };
        if (!changed_.wait_for(lock, config_.terminate_grace, all_closed)) {
            for (auto& [name, device] : devices_) {
                if (device->status != Device::Status::terminating) continue;
                log::warn("em") << "device " << name << " did not close after terminate: closing it";
                unresponsive.push_back(name);
                if (device->connection) device->connection->close("terminate not honoured in time");
            }
        }
    }
    for (auto& [name, process] : processes) {
        // A device that honoured `terminate` is exiting already: let it, so
        // that its exit status (not our SIGTERM) is what gets logged. One
        // that did not has had its grace: SIGTERM, and SIGKILL after another.
        const bool honoured = std::find(unresponsive.begin(), unresponsive.end(), name) == unresponsive.end();
        if (!honoured || !process->wait_exit(config_.terminate_grace)) process->stop(config_.terminate_grace);
        log::info("em") << "device " << name << ": process " << process->exit_description();
    }
    asio::post(io_->context, [this] {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            listening_ = false;
        }
        boost::system::error_code ignored;
        io_->acceptor.close(ignored);
        io_->accept_retry.cancel();
        io_->process_timer.cancel();
        std::vector<std::shared_ptr<DeviceConnection>> open;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            open = unbound_;
            for (auto& [name, device] : devices_)
                if (device->connection) open.push_back(device->connection);
        }
        for (auto& c : open) c->close("environment manager stopped");
    });
    io_->work.reset();
    if (io_thread_.joinable()) io_thread_.join();
}

}  // namespace indigologd::em
