#pragma once
// The environment manager (manual §3.2): the daemon's hands and eyes. It
// starts the device managers the application asks for, takes their
// connections on a loopback port, numbers the actions it is asked to
// execute, routes each to its device, and waits for the sensing message with
// that number. Devices' exogenous codes go to the ExogSink it is given.
// Sockets live on one io_context thread of its own; execute() blocks only its
// caller.
//
// Who may connect: only the devices it starts. The port is bound (reserved)
// from construction but listens only while a device is starting; a
// connection when none is starting is refused. A device it spawns gets a
// one-time secret in its environment (INDIGOLOGD_DEVICE_TOKEN); a device
// whose first frame is JSON must say hello with it, and the hello binds it
// to the device that holds that secret. A device speaking a term framing
// (2002-2015, 2024-25), which cannot carry one, is bound to the device
// being started when it connects: one connection per device started, in its
// start window, and (Linux) only if the kernel's socket tables show that one
// of the device's own processes holds the other end. Nothing from a refused connection is an event and it gets no
// order; a dead device's name is never taken over (its secret dies with it).
//
// Routing: device "internal" goes to the internal executor (the embedded
// device); a device started here goes over TCP; any other name fails with a
// logged error. A device that dies fails its pending action and, fast, every
// later one.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "em/action_executor.hpp"
#include "em/device_spec.hpp"
#include "em/exog_sink.hpp"
#include "wire/framing.hpp"

namespace indigologd::em {

class DeviceConnection;
class DeviceProcess;

struct EnvironmentManagerConfig {
    std::string host = "127.0.0.1";  // where the EM listens; devices get it on their command line
    unsigned short port = 0;         // 0: any free port (see EnvironmentManager::port())
    // How long execute() waits for an action's sensing message before the
    // action fails. Zero or less: wait for as long as the device lives.
    std::chrono::milliseconds action_timeout{30000};
    // How long start_device() waits for a started device to connect.
    std::chrono::milliseconds connect_timeout{10000};
    // At shutdown: how long devices get to close after `terminate`, and
    // their processes after SIGTERM, before SIGKILL.
    std::chrono::milliseconds terminate_grace{500};
    // A device connected in a term framing has this long to show its
    // framing by its first frame before start_device() takes it as a silent
    // legacy device. A JSON device is taken when its hello shows its secret.
    std::chrono::milliseconds settle_time{100};
    // Connections at most kept waiting for a hello beyond the one bound by
    // start order (a device that connects after an impostor took its slot).
    std::size_t max_extra_connections = 4;
    wire::FrameLimits limits;
    // Children read our stdin (the simulator asks a person for outcomes).
    bool children_inherit_stdin = false;
    std::string internal_device = "internal";
};

struct DeviceEvent {
    enum class Kind { started, connected, died, terminated };
    Kind kind = Kind::started;
    std::string device;
    std::string detail;  // the command, the peer, the cause of death
};
const char* device_event_name(DeviceEvent::Kind kind);

class EnvironmentManager : public ActionExecutor {
public:
    // Called on EM threads (or the caller of start_device/shutdown) with the
    // EM's lock held, so events come in the order they happened (a death
    // before the failure it causes): must be quick and must not call back
    // into the EM.
    using EventCallback = std::function<void(const DeviceEvent&)>;

    // Binds and starts listening (throws std::runtime_error when it cannot).
    // `internal` executes actions routed to config.internal_device (may be
    // null: they fail); `sink` receives devices' exogenous codes (may be
    // null: they are logged and dropped). Both must outlive the EM.
    EnvironmentManager(EnvironmentManagerConfig config, ActionExecutor* internal, ExogSink* sink,
                       EventCallback on_event = {});
    ~EnvironmentManager() override;
    EnvironmentManager(const EnvironmentManager&) = delete;
    EnvironmentManager& operator=(const EnvironmentManager&) = delete;

    unsigned short port() const { return port_; }
    const std::string& host() const { return config_.host; }

    // Starts the device (spec.command through /bin/sh, the EM address on
    // its command line, its secret in its environment; or, with no command,
    // calls `launch` if given, which starts it some other way) and waits
    // until it connects. False, logged, when it cannot start (`launch`
    // returning false), exits first or does not connect in time; its actions
    // then fail. Devices are started one at a time so that connection order
    // binds them unambiguously; the port listens only meanwhile.
    bool start_device(const DeviceSpec& spec, const std::function<bool()>& launch = {});

    // An executor inside the daemon that takes the actions routed to
    // `name`, as the internal device does (the broker's `mqtt`, issue 16).
    // Call before the run; `executor` must outlive the EM. The EM numbers
    // its actions with the others and passes cancel_pending() on to it.
    void attach_executor(const std::string& name, ActionExecutor* executor);

    ActionOutcome execute(const ActionOrder& order) override;

    // The run is ending (a signal, a halt): every action waiting for its
    // outcome fails now and every later one fails at once, whatever the
    // devices do; a start_device() waiting for its device returns now, and
    // later ones fail. Any thread; idempotent. Devices stay up until shutdown().
    void cancel_pending() override;

    // True while the port accepts connections (a device is starting).
    bool listening() const;

    // Devices known (started, connected, or dead), by name.
    std::vector<std::string> device_names() const;
    bool device_alive(const std::string& name) const;

    // Sends `terminate` to every device, waits for them to close, stops and
    // reaps their processes, fails what is pending. Idempotent.
    void shutdown();

private:
    struct Device;
    struct Pending;

    void accept_next();
    void on_accept_failed(const std::string& error);
    // `group`: the process group of the device being started (0: none we
    // spawned); `from_group`: whether the connection comes from it (nullopt:
    // cannot tell).
    void on_accepted(std::shared_ptr<DeviceConnection> connection, pid_t group, std::optional<bool> from_group);
    void on_message(const std::shared_ptr<DeviceConnection>& connection, const wire::Message& message);
    void on_closed(const std::shared_ptr<DeviceConnection>& connection, const std::string& reason);
    void on_hello(const std::shared_ptr<DeviceConnection>& connection, const wire::Message& hello);
    bool set_listening(bool on);  // from a caller thread: runs on the io thread, waits
    bool open_listener_io();
    void close_listener_io();
    void bind_locked(Device& device, const std::shared_ptr<DeviceConnection>& connection);
    // Refuses the connection (once, with a warning naming its peer) and
    // gives its device, if it was bound to one, back to its start window or
    // to death.
    void refuse_locked(const std::shared_ptr<DeviceConnection>& connection, const std::string& why);
    void unbind_locked(Device& device, const std::string& why);
    bool settled_locked(const Device& device) const;
    void mark_dead_locked(Device& device, const std::string& reason);
    // Every action still waiting for its outcome fails (cancelled).
    void fail_pending_locked();
    Device* device_of_locked(const std::shared_ptr<DeviceConnection>& connection);
    void watch_processes();
    void emit_locked(const DeviceEvent& event);
    ActionOutcome failed(long number, const std::string& device);

    EnvironmentManagerConfig config_;
    ActionExecutor* internal_;
    std::map<std::string, ActionExecutor*> attached_;  // set before the run, read only after
    ExogSink* sink_;
    EventCallback on_event_;

    struct Io;  // io_context, acceptor, timer: Boost kept out of this header
    std::unique_ptr<Io> io_;
    unsigned short port_ = 0;
    std::thread io_thread_;

    mutable std::mutex mutex_;
    std::condition_variable changed_;  // a device connected or died, an outcome arrived
    std::map<std::string, std::unique_ptr<Device>> devices_;
    std::vector<std::string> awaiting_;  // started, not yet connected, in start order
    std::vector<std::shared_ptr<DeviceConnection>> unbound_;
    std::map<long, Pending> pending_;
    long next_number_ = 0;
    int windows_open_ = 0;  // start_device calls waiting for their device
    bool listening_ = false;
    bool listened_before_ = false;
    bool cancelled_ = false;
    bool shut_down_ = false;
};

}  // namespace indigologd::em
