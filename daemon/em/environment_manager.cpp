#include "em/environment_manager.hpp"

#include <fcntl.h>

#include <algorithm>
#include <boost/asio.hpp>
#include <stdexcept>

#include "em/device_connection.hpp"
#include "em/device_process.hpp"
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
};

struct EnvironmentManager::Pending {
    std::string device;
    bool done = false;
    std::string outcome;
};

struct EnvironmentManager::Io {
    asio::io_context context;
    asio::executor_work_guard<asio::io_context::executor_type> work{asio::make_work_guard(context)};
    asio::ip::tcp::acceptor acceptor{context};
    asio::steady_timer process_timer{context};
};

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
    try {
        const asio::ip::tcp::endpoint endpoint(asio::ip::make_address(config_.host), config_.port);
        io_->acceptor.open(endpoint.protocol());
        io_->acceptor.set_option(asio::ip::tcp::acceptor::reuse_address(true));
        ::fcntl(io_->acceptor.native_handle(), F_SETFD, FD_CLOEXEC);  // not for device processes
        io_->acceptor.bind(endpoint);
        io_->acceptor.listen();
        port_ = io_->acceptor.local_endpoint().port();
    } catch (const boost::system::system_error& e) {
        throw std::runtime_error("environment manager cannot listen on " + config_.host + ":" +
                                 std::to_string(config_.port) + ": " + e.code().message());
    }
    accept_next();
    watch_processes();
    io_thread_ = std::thread([this] { io_->context.run(); });
    log::info("em") << "listening for devices on " << config_.host << ":" << port_;
}

EnvironmentManager::~EnvironmentManager() { shutdown(); }

void EnvironmentManager::accept_next() {
    io_->acceptor.async_accept([this](const boost::system::error_code& ec, asio::ip::tcp::socket socket) {
        if (ec == asio::error::operation_aborted || !io_->acceptor.is_open()) return;
        if (ec) {
            log::warn("em") << "accept failed: " << ec.message();
        } else {
            DeviceConnection::Handlers handlers;
            handlers.on_message = [this](const auto& c, const Message& m) { on_message(c, m); };
            handlers.on_closed = [this](const auto& c, const std::string& r) { on_closed(c, r); };
            on_accepted(std::make_shared<DeviceConnection>(std::move(socket), config_.limits, std::move(handlers)));
        }
        accept_next();
    });
}

void EnvironmentManager::on_accepted(std::shared_ptr<DeviceConnection> connection) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (shut_down_) {
            connection->close("shutting down");
            return;
        }
        if (!awaiting_.empty()) {
            Device& device = *devices_.at(awaiting_.front());
            awaiting_.erase(awaiting_.begin());
            bind_locked(device, connection);
        } else {
            unbound_.push_back(connection);
            log::info("em") << "connection from " << connection->label()
                            << " while no device is starting: waiting for its hello";
        }
    }
    connection->start();
}

void EnvironmentManager::bind_locked(Device& device, const std::shared_ptr<DeviceConnection>& connection) {
    device.connection = connection;
    device.status = Device::Status::connected;
    device.death.clear();
    connection->prefer_framing(device.spec.framing);
    const std::string peer = connection->label();
    connection->set_label(device.spec.name);
    log::info("em") << "device " << device.spec.name << " connected from " << peer;
    emit_locked({DeviceEvent::Kind::connected, device.spec.name, peer});
    changed_.notify_all();
}

EnvironmentManager::Device* EnvironmentManager::device_of_locked(const std::shared_ptr<DeviceConnection>& connection) {
    for (auto& [name, device] : devices_)
        if (device->connection == connection) return device.get();
    return nullptr;
}

void EnvironmentManager::on_message(const std::shared_ptr<DeviceConnection>& connection, const Message& message) {
    switch (message.type) {
        case MessageType::hello:
            on_hello(connection, message.device);
            return;
        case MessageType::sensing: {
            std::unique_lock<std::mutex> lock(mutex_);
            const Device* device = device_of_locked(connection);
            if (!device) {
                log::warn("em") << "sensing from unbound connection " << connection->label() << " dropped";
                return;
            }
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
        case MessageType::exog: {
            std::string name;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (const Device* device = device_of_locked(connection)) name = device->spec.name;
            }
            if (name.empty()) {
                log::warn("em") << "exogenous code from unbound connection " << connection->label()
                                << " dropped: " << message.text;
            } else if (!sink_) {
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
        case MessageType::terminate:
            log::info("em") << "device " << connection->label() << " says it terminates";
            return;
        case MessageType::execute:
            log::warn("em") << "device " << connection->label() << " sent an execute order: ignored";
            return;
    }
}

void EnvironmentManager::on_hello(const std::shared_ptr<DeviceConnection>& connection, const std::string& name) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (const Device* bound = device_of_locked(connection)) {
            if (bound->spec.name != name)
                log::warn("em") << "device " << bound->spec.name << " says hello as " << name
                                << ": keeping " << bound->spec.name << " (bound by start order)";
            return;
        }
        unbound_.erase(std::remove(unbound_.begin(), unbound_.end(), connection), unbound_.end());
        if (shut_down_) {
            connection->close("shutting down");
            return;
        }
        auto it = devices_.find(name);
        if (it == devices_.end()) {
            auto device = std::make_unique<Device>();
            device->spec.name = name;
            device->spec.address_args = DeviceSpec::AddressArgs::none;
            device->spec.framing = Framing::json_lines;
            it = devices_.emplace(name, std::move(device)).first;
        } else if (it->second->status == Device::Status::connected) {
            log::warn("em") << "a second device says hello as " << name << ": closing it";
            connection->close("duplicate device name " + name);
            return;
        }
        awaiting_.erase(std::remove(awaiting_.begin(), awaiting_.end(), name), awaiting_.end());
        bind_locked(*it->second, connection);
    }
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
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (shut_down_) return false;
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
        device->status = Device::Status::starting;
        device->process.reset();
        device->connection.reset();
        device->death.clear();
        device->exit_noticed = false;
        awaiting_.push_back(spec.name);
        log::info("em") << "device " << spec.name << " starting: " << command;
        emit_locked({DeviceEvent::Kind::started, spec.name, command});
    }
    if (spec.command.empty() && launch && !launch()) {
        std::lock_guard<std::mutex> lock(mutex_);
        mark_dead_locked(*device, "could not be launched");
        return false;
    }
    if (!spec.command.empty()) {
        try {
            auto process = DeviceProcess::spawn(command, config_.children_inherit_stdin);
            std::lock_guard<std::mutex> lock(mutex_);
            device->process = std::move(process);
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex_);
            mark_dead_locked(*device, e.what());
            return false;
        }
    }

    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, config_.connect_timeout, [&] { return device->status != Device::Status::starting; });
    if (device->status == Device::Status::connected) return true;
    if (device->status == Device::Status::starting) {
        mark_dead_locked(*device, "did not connect within " + std::to_string(config_.connect_timeout.count()) + " ms");
        DeviceProcess* process = device->process.get();
        lock.unlock();
        if (process) process->stop(config_.terminate_grace);
    }
    return false;
}

ActionOutcome EnvironmentManager::failed(long number, const std::string& device) {
    ActionOutcome outcome;
    outcome.number = number;
    outcome.device = device;
    outcome.outcome = "failed";
    return outcome;
}

ActionOutcome EnvironmentManager::execute(const ActionOrder& order) {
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
    Message message;
    message.type = MessageType::execute;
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
    if (answered) outcome.outcome = entry->second.outcome;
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

void EnvironmentManager::shutdown() {
    std::vector<std::pair<std::string, DeviceProcess*>> processes;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (shut_down_) return;
        shut_down_ = true;
        Message terminate;
        terminate.type = MessageType::terminate;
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
        for (auto& [number, pending] : pending_) {
            if (pending.done) continue;
            pending.done = true;
            pending.outcome = "failed";
        }
        changed_.notify_all();
        const auto all_closed = [&] {
            return std::none_of(devices_.begin(), devices_.end(),
                                [](const auto& d) { return d.second->status == Device::Status::terminating; });
        };
        if (!changed_.wait_for(lock, config_.terminate_grace, all_closed)) {
            for (auto& [name, device] : devices_) {
                if (device->status != Device::Status::terminating) continue;
                log::warn("em") << "device " << name << " did not close after terminate: closing it";
                device->connection->close("terminate not honoured in time");
            }
        }
    }
    for (auto& [name, process] : processes) {
        // A device that honoured `terminate` is exiting already: let it, so
        // that its exit status (not our SIGTERM) is what gets logged.
        if (!process->wait_exit(config_.terminate_grace)) process->stop(config_.terminate_grace);
        log::info("em") << "device " << name << ": process " << process->exit_description();
    }
    asio::post(io_->context, [this] {
        boost::system::error_code ignored;
        io_->acceptor.close(ignored);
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
