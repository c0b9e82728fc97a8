#pragma once
// The test side of the Player double (player_double.cpp): a driver block's cfg, the devices
// Player would find, the clock, the messages a driver receives, and a record of what it
// published, sent and asked. One driver at a time; every function is thread-safe, since
// the driver under test runs its Main() in its own thread, as Player runs it.

#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <libplayercore/playercore.h>

namespace player_double {

/// A message as the double keeps it: header fields and the payload's bytes, with the
/// arrays a laser scan or a waypoint list points to copied out.
struct Recorded {
  player_devaddr_t addr{};
  uint8_t type = 0;
  uint8_t subtype = 0;
  std::vector<unsigned char> payload;
  std::vector<float> ranges;                   // a laser scan's
  std::vector<player_pose2d_t> waypoints;      // a waypoint reply's
  template <typename T>
  T as() const {
    T value{};
    if (payload.size() >= sizeof(T)) std::memcpy(&value, payload.data(), sizeof(T));
    return value;
  }
};

/// Forgets the cfg, devices, messages, records and the registered drivers; time 0.
void reset();

/// The driver block's options: `name` with its values (cfg section 1). Files are
/// returned by ReadFilename as given.
void set_option(const std::string& name, std::vector<std::string> values);

/// An address as a cfg writes it ("key:host:robot:interface:index", leading parts optional),
/// parsed as Player's ConfigFile::ReadDeviceAddr does (host 0 and robot 6665 by default).
player_devaddr_t address(const std::string& text);

/// A device Player can find at `addr`. `reply` answers its requests (empty: no reply).
using Reply = std::function<std::optional<std::vector<unsigned char>>(uint8_t subtype, const void* request)>;
void add_device(const player_devaddr_t& addr, Reply reply = {});
/// What was sent to the device at `addr` (PutMsg) and asked of it (Request).
std::vector<Recorded> sent_to(const player_devaddr_t& addr);
std::vector<Recorded> asked_of(const player_devaddr_t& addr);
int subscribers(const player_devaddr_t& addr);

/// What the driver published (to all subscribers or to a response queue).
std::vector<Recorded> published();
/// The last SetError code (0 until one is set) and the interfaces it added.
int error_code();
std::vector<player_devaddr_t> interfaces();

/// The driver registered under `name` by player_driver_init, or null.
DriverInitFn registered(const std::string& name);
ConfigFile* cfg();
/// The server's clock, read by GlobalTime->GetTimeDouble [s].
void set_time(double now_s);

/// Queues a message for the driver (it takes it at its next ProcessMessages).
void deliver(const player_devaddr_t& addr, uint8_t type, uint8_t subtype, const void* payload, std::size_t size);
void deliver_scan(const player_devaddr_t& addr, const std::vector<float>& ranges, double min_angle_rad,
                  double resolution_rad, double max_range_m, double timestamp_s);
void deliver_state(const player_devaddr_t& addr, const player_pose2d_t& pose, const player_pose2d_t& velocity,
                   double timestamp_s);
/// True when the driver has taken every queued message.
bool queue_empty();
/// What MainSetup returned in the driver's thread, once it has run.
std::optional<int> main_setup_result();

/// Waits up to `timeout_s` of wall time for `done()`; true when it came.
bool wait_for(const std::function<bool()>& done, double timeout_s = 5.0);

}  // namespace player_double
