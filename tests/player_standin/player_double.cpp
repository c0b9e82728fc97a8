// The Player double: definitions of the stand-in's declarations (libplayercore/playercore.h)
// that behave as Player's driver core does for one driver (its cfg tuples and device
// addresses, device lookup and subscription, requests and replies, the message queue, the
// driver thread with MainSetup, Main and MainQuit), recording what the driver does for the
// tests (player_double.h). Player's own semantics where they matter are noted.
#include "player_double.h"

#include <chrono>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace player_double {
namespace {

constexpr uint32_t kLocalhost = 16777343;  // 127.0.0.1 packed, as Player's LOCALHOST_ADDR

struct DeviceState {
  player_devaddr_t addr{};
  Reply reply;
  int subscribers = 0;
  std::vector<Recorded> sent, asked;
};

struct Queued {
  player_msghdr_t header{};
  std::vector<unsigned char> payload;
  std::vector<float> ranges;
};

struct World {
  std::mutex mutex;
  std::map<std::string, std::vector<std::string>> options;
  std::map<Device*, DeviceState> devices;
  std::vector<std::unique_ptr<Device>> device_objects;
  std::vector<Recorded> published;
  std::vector<player_devaddr_t> interfaces;
  std::map<std::string, DriverInitFn> drivers;
  std::deque<Queued> queue;
  std::optional<int> main_setup_result;
  int error_code = 0;
  double now_s = 0.0;
};

World& world() {
  static World w;
  return w;
}

// The payload's size for the messages the formation driver sends, by interface, type and
// subtype, as Player's XDR tables would give it; arrays it points to are copied apart.
Recorded record(const player_devaddr_t& addr, uint8_t type, uint8_t subtype, const void* src, std::size_t size) {
  Recorded r;
  r.addr = addr;
  r.type = type;
  r.subtype = subtype;
  if (size == 0 && src) {
    if (addr.interf == PLAYER_POSITION2D_CODE && type == PLAYER_MSGTYPE_DATA) size = sizeof(player_position2d_data_t);
    if (addr.interf == PLAYER_POSITION2D_CODE && type == PLAYER_MSGTYPE_CMD) {
      size = subtype == PLAYER_POSITION2D_CMD_VEL ? sizeof(player_position2d_cmd_vel_t) : sizeof(player_position2d_cmd_pos_t);
    }
    if (addr.interf == PLAYER_LASER_CODE && type == PLAYER_MSGTYPE_DATA) size = sizeof(player_laser_data_t);
    if (addr.interf == PLAYER_PLANNER_CODE && type == PLAYER_MSGTYPE_DATA) size = sizeof(player_planner_data_t);
    if (addr.interf == PLAYER_PLANNER_CODE && type == PLAYER_MSGTYPE_RESP_ACK) size = sizeof(player_planner_waypoints_req_t);
  }
  if (src) r.payload.assign(static_cast<const unsigned char*>(src), static_cast<const unsigned char*>(src) + size);
  if (src && addr.interf == PLAYER_LASER_CODE && type == PLAYER_MSGTYPE_DATA && size >= sizeof(player_laser_data_t)) {
    const auto* scan = static_cast<const player_laser_data_t*>(src);
    r.ranges.assign(scan->ranges, scan->ranges + scan->ranges_count);
  }
  if (src && addr.interf == PLAYER_PLANNER_CODE && type == PLAYER_MSGTYPE_RESP_ACK &&
      size >= sizeof(player_planner_waypoints_req_t)) {
    const auto* reply = static_cast<const player_planner_waypoints_req_t*>(src);
    r.waypoints.assign(reply->waypoints, reply->waypoints + reply->waypoints_count);
  }
  return r;
}

DeviceState* state_of(const player_devaddr_t& addr) {
  for (auto& [device, state] : world().devices) {
    if (Device::MatchDeviceAddress(state.addr, addr)) return &state;
  }
  return nullptr;
}

class DoubleTime : public PlayerTime {
 public:
  int GetTimeDouble(double* time) override {
    std::lock_guard<std::mutex> lock(world().mutex);
    *time = world().now_s;
    return 0;
  }
};

// Player's ConfigFile::ReadDeviceAddr on one value: "key:host:robot:interface:index",
// split from the right, leading fields optional.
bool parse_address(const std::string& text, player_devaddr_t* addr, std::string* key, bool* has_key) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  if (parts.size() < 2 || parts.size() > 5) return false;
  // Player's: the key is the fifth field from the right, absent unless all five are written.
  *has_key = parts.size() == 5;
  while (parts.size() < 5) parts.insert(parts.begin(), std::string());
  *key = parts[0];
  const std::string& host = parts[1];
  addr->host = host.empty() ? 0 : host == "localhost" ? kLocalhost : static_cast<uint32_t>(std::strtoul(host.c_str(), nullptr, 10));
  addr->robot = parts[2].empty() ? 6665 : static_cast<uint32_t>(std::atoi(parts[2].c_str()));
  const std::map<std::string, uint16_t> codes{
      {"position2d", PLAYER_POSITION2D_CODE}, {"laser", PLAYER_LASER_CODE}, {"planner", PLAYER_PLANNER_CODE}};
  const auto code = codes.find(parts[3]);
  if (code == codes.end()) return false;
  addr->interf = code->second;
  addr->index = static_cast<uint16_t>(std::atoi(parts[4].c_str()));
  return true;
}

}  // namespace

void reset() {
  World& w = world();
  std::lock_guard<std::mutex> lock(w.mutex);
  w.options.clear();
  w.devices.clear();
  w.device_objects.clear();
  w.published.clear();
  w.interfaces.clear();
  w.drivers.clear();
  w.queue.clear();
  w.main_setup_result.reset();
  w.error_code = 0;
  w.now_s = 0.0;
}

void set_option(const std::string& name, std::vector<std::string> values) {
  std::lock_guard<std::mutex> lock(world().mutex);
  world().options[name] = std::move(values);
}

player_devaddr_t address(const std::string& text) {
  player_devaddr_t addr{};
  std::string key;
  bool has_key = false;
  if (!parse_address(text, &addr, &key, &has_key)) std::abort();
  return addr;
}

void add_device(const player_devaddr_t& addr, Reply reply) {
  World& w = world();
  std::lock_guard<std::mutex> lock(w.mutex);
  w.device_objects.push_back(std::make_unique<Device>());
  DeviceState& state = w.devices[w.device_objects.back().get()];
  state.addr = addr;
  state.reply = std::move(reply);
}

std::vector<Recorded> sent_to(const player_devaddr_t& addr) {
  std::lock_guard<std::mutex> lock(world().mutex);
  const DeviceState* s = state_of(addr);
  return s ? s->sent : std::vector<Recorded>{};
}

std::vector<Recorded> asked_of(const player_devaddr_t& addr) {
  std::lock_guard<std::mutex> lock(world().mutex);
  const DeviceState* s = state_of(addr);
  return s ? s->asked : std::vector<Recorded>{};
}

int subscribers(const player_devaddr_t& addr) {
  std::lock_guard<std::mutex> lock(world().mutex);
  const DeviceState* s = state_of(addr);
  return s ? s->subscribers : 0;
}

std::vector<Recorded> published() {
  std::lock_guard<std::mutex> lock(world().mutex);
  return world().published;
}

int error_code() {
  std::lock_guard<std::mutex> lock(world().mutex);
  return world().error_code;
}

std::vector<player_devaddr_t> interfaces() {
  std::lock_guard<std::mutex> lock(world().mutex);
  return world().interfaces;
}

DriverInitFn registered(const std::string& name) {
  std::lock_guard<std::mutex> lock(world().mutex);
  const auto it = world().drivers.find(name);
  return it == world().drivers.end() ? nullptr : it->second;
}

ConfigFile* cfg() {
  static ConfigFile file;
  return &file;
}

void set_time(double now_s) {
  std::lock_guard<std::mutex> lock(world().mutex);
  world().now_s = now_s;
}

void deliver(const player_devaddr_t& addr, uint8_t type, uint8_t subtype, const void* payload, std::size_t size) {
  Queued q;
  q.header.addr = addr;
  q.header.type = type;
  q.header.subtype = subtype;
  q.header.size = static_cast<uint32_t>(size);
  std::lock_guard<std::mutex> lock(world().mutex);
  q.header.timestamp = world().now_s;
  if (payload) q.payload.assign(static_cast<const unsigned char*>(payload), static_cast<const unsigned char*>(payload) + size);
  world().queue.push_back(std::move(q));
}

namespace {
// A data message stamped `timestamp_s`, with the ranges its scan points to.
void queue_data(const player_devaddr_t& addr, uint8_t subtype, const void* payload, std::size_t size,
                double timestamp_s, const std::vector<float>& ranges) {
  Queued q;
  q.header.addr = addr;
  q.header.type = PLAYER_MSGTYPE_DATA;
  q.header.subtype = subtype;
  q.header.size = static_cast<uint32_t>(size);
  q.header.timestamp = timestamp_s;
  q.payload.assign(static_cast<const unsigned char*>(payload), static_cast<const unsigned char*>(payload) + size);
  q.ranges = ranges;
  std::lock_guard<std::mutex> lock(world().mutex);
  world().queue.push_back(std::move(q));
}
}  // namespace

void deliver_scan(const player_devaddr_t& addr, const std::vector<float>& ranges, double min_angle_rad,
                  double resolution_rad, double max_range_m, double timestamp_s) {
  player_laser_data_t scan{};
  scan.min_angle = static_cast<float>(min_angle_rad);
  scan.resolution = static_cast<float>(resolution_rad);
  scan.max_angle = static_cast<float>(min_angle_rad + resolution_rad * (ranges.size() - 1));
  scan.max_range = static_cast<float>(max_range_m);
  scan.ranges_count = static_cast<uint32_t>(ranges.size());
  queue_data(addr, PLAYER_LASER_DATA_SCAN, &scan, sizeof scan, timestamp_s, ranges);
}

void deliver_state(const player_devaddr_t& addr, const player_pose2d_t& pose, const player_pose2d_t& velocity,
                   double timestamp_s) {
  player_position2d_data_t state{};
  state.pos = pose;
  state.vel = velocity;
  queue_data(addr, PLAYER_POSITION2D_DATA_STATE, &state, sizeof state, timestamp_s, {});
}

bool queue_empty() {
  std::lock_guard<std::mutex> lock(world().mutex);
  return world().queue.empty();
}

std::optional<int> main_setup_result() {
  std::lock_guard<std::mutex> lock(world().mutex);
  return world().main_setup_result;
}

bool wait_for(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace player_double

using player_double::world;

// --- libplayercore, as the double defines it ---

QueuePointer::QueuePointer() = default;

Message::Message(const struct player_msghdr& Header, void* data, bool)
    : header_(Header), payload_(static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + Header.size) {}
player_msghdr_t* Message::GetHeader() { return &header_; }
void* Message::GetPayload() { return payload_.data(); }
Message::~Message() = default;

// Player's: a negative type or subtype matches any; the address must be equal.
bool Message::MatchMessage(player_msghdr_t* hdr, int type, int subtype, player_devaddr_t addr) {
  return (type < 0 || hdr->type == static_cast<uint8_t>(type)) &&
         (subtype < 0 || hdr->subtype == static_cast<uint8_t>(subtype)) && hdr->addr.host == addr.host &&
         hdr->addr.robot == addr.robot && hdr->addr.interf == addr.interf && hdr->addr.index == addr.index;
}

// Player's: host 0 and localhost are the same host.
bool Device::MatchDeviceAddress(player_devaddr_t a, player_devaddr_t b) {
  const bool same_host = a.host == b.host || (a.host == 0 && b.host == player_double::kLocalhost) ||
                         (a.host == player_double::kLocalhost && b.host == 0);
  return same_host && a.robot == b.robot && a.interf == b.interf && a.index == b.index;
}

int Device::Subscribe(QueuePointer&) {
  std::lock_guard<std::mutex> lock(world().mutex);
  ++world().devices.at(this).subscribers;
  return 0;
}

int Device::Unsubscribe(QueuePointer&) {
  std::lock_guard<std::mutex> lock(world().mutex);
  --world().devices.at(this).subscribers;
  return 0;
}

void Device::PutMsg(QueuePointer&, uint8_t type, uint8_t subtype, void* src, size_t size, double*) {
  std::lock_guard<std::mutex> lock(world().mutex);
  player_double::DeviceState& state = world().devices.at(this);
  state.sent.push_back(player_double::record(state.addr, type, subtype, src, size));
}

Message* Device::Request(QueuePointer&, uint8_t type, uint8_t subtype, void* src, size_t size, double*, bool) {
  player_double::Reply reply;
  player_devaddr_t addr{};
  {
    std::lock_guard<std::mutex> lock(world().mutex);
    player_double::DeviceState& state = world().devices.at(this);
    state.asked.push_back(player_double::record(state.addr, type, subtype, src, size));
    reply = state.reply;
    addr = state.addr;
  }
  if (!reply) return nullptr;
  std::optional<std::vector<unsigned char>> answer = reply(subtype, src);
  if (!answer) return nullptr;
  player_msghdr_t header{};
  header.addr = addr;
  header.type = PLAYER_MSGTYPE_RESP_ACK;
  header.subtype = subtype;
  header.size = static_cast<uint32_t>(answer->size());
  return new Message(header, answer->data());
}

Device* DeviceTable::GetDevice(player_devaddr_t addr, bool) {
  std::lock_guard<std::mutex> lock(world().mutex);
  for (auto& [device, state] : world().devices) {
    if (Device::MatchDeviceAddress(state.addr, addr)) return device;
  }
  return nullptr;
}

int ConfigFile::GetTupleCount(int, const char* name) {
  std::lock_guard<std::mutex> lock(world().mutex);
  const auto it = world().options.find(name);
  return it == world().options.end() ? 0 : static_cast<int>(it->second.size());
}

const char* ConfigFile::ReadTupleString(int, const char* name, int index, const char* value) {
  std::lock_guard<std::mutex> lock(world().mutex);
  const auto it = world().options.find(name);
  if (it == world().options.end() || index < 0 || index >= static_cast<int>(it->second.size())) return value;
  return it->second[static_cast<std::size_t>(index)].c_str();
}

const char* ConfigFile::ReadFilename(int section, const char* name, const char* value) {
  return ReadTupleString(section, name, 0, value);
}

// Player's: the first value whose interface matches `code` (and index, when >= 0); with a
// key, the value's key must be that key; without one, any value matches.
int ConfigFile::ReadDeviceAddr(player_devaddr_t* addr, int, const char* name, int code, int index, const char* key) {
  std::lock_guard<std::mutex> lock(world().mutex);
  const auto it = world().options.find(name);
  if (it == world().options.end()) return -1;
  for (std::size_t i = 0; i < it->second.size(); ++i) {
    player_devaddr_t candidate{};
    std::string value_key;
    bool has_key = false;
    if (!player_double::parse_address(it->second[i], &candidate, &value_key, &has_key)) return -1;
    if (code > 0 && candidate.interf != code) continue;
    if (index >= 0 && static_cast<int>(i) != index) continue;
    if (key && (!has_key || value_key != key)) continue;
    *addr = candidate;
    return 0;
  }
  return -1;
}

PlayerTime::~PlayerTime() = default;
namespace {
player_double::DoubleTime double_time;
DeviceTable double_table;
}  // namespace
DeviceTable* deviceTable = &double_table;
PlayerTime* GlobalTime = &double_time;

Driver::Driver(ConfigFile*, int, bool, size_t) : device_addr{} {}
Driver::~Driver() = default;

int Driver::AddInterface(player_devaddr_t addr) {
  std::lock_guard<std::mutex> lock(world().mutex);
  world().interfaces.push_back(addr);
  return 0;
}

void Driver::SetError(int code) {
  std::lock_guard<std::mutex> lock(world().mutex);
  world().error_code = code;
}

void Driver::Publish(player_devaddr_t addr, QueuePointer&, uint8_t type, uint8_t subtype, void* src, size_t size,
                     double*, bool) {
  std::lock_guard<std::mutex> lock(world().mutex);
  world().published.push_back(player_double::record(addr, type, subtype, src, size));
}

void Driver::Publish(player_devaddr_t addr, uint8_t type, uint8_t subtype, void* src, size_t size, double* timestamp,
                     bool copy) {
  QueuePointer all;
  Publish(addr, all, type, subtype, src, size, timestamp, copy);
}

void Driver::Publish(QueuePointer& queue, player_msghdr_t* hdr, void* src, bool copy) {
  Publish(hdr->addr, queue, hdr->type, hdr->subtype, src, hdr->size, &hdr->timestamp, copy);
}

void Driver::Publish(player_msghdr_t* hdr, void* src, bool copy) {
  QueuePointer all;
  Publish(all, hdr, src, copy);
}

int Driver::ProcessMessage(QueuePointer&, player_msghdr*, void*) { return -1; }

// Each queued message in turn, its arrays pointing into the message's own storage.
void Driver::ProcessMessages() {
  for (;;) {
    player_double::Queued q;
    {
      std::lock_guard<std::mutex> lock(world().mutex);
      if (world().queue.empty()) return;
      q = std::move(world().queue.front());
      world().queue.pop_front();
    }
    if (q.header.addr.interf == PLAYER_LASER_CODE && q.header.type == PLAYER_MSGTYPE_DATA) {
      reinterpret_cast<player_laser_data_t*>(q.payload.data())->ranges = q.ranges.data();
    }
    ProcessMessage(InQueue, &q.header, q.payload.data());
  }
}

int Driver::Setup() { return 0; }
int Driver::Shutdown() { return 0; }

ThreadedDriver::ThreadedDriver(ConfigFile* cf, int section, bool overwrite_cmds, size_t queue_maxlen)
    : Driver(cf, section, overwrite_cmds, queue_maxlen) {}
int ThreadedDriver::MainSetup() { return 0; }
void ThreadedDriver::MainQuit() {}

// Player's: the thread runs MainSetup, then Main until cancelled; MainQuit runs as the
// thread ends, when MainSetup succeeded.
void* ThreadedDriver::DummyMain(void* driver) {
  auto* self = static_cast<ThreadedDriver*>(driver);
  self->SetupSuccessful = false;
  pthread_cleanup_push(&ThreadedDriver::DummyMainQuit, driver);
  const int result = self->MainSetup();
  {
    std::lock_guard<std::mutex> lock(world().mutex);
    world().main_setup_result = result;
  }
  if (result == 0) {
    self->SetupSuccessful = true;
    self->Main();
  }
  pthread_cleanup_pop(1);
  return nullptr;
}

void ThreadedDriver::DummyMainQuit(void* driver) {
  auto* self = static_cast<ThreadedDriver*>(driver);
  if (self->SetupSuccessful) self->MainQuit();
}

int ThreadedDriver::Setup() {
  if (running_) return -1;
  running_ = pthread_create(&driverthread, nullptr, &ThreadedDriver::DummyMain, this) == 0;
  return running_ ? 0 : -1;
}

int ThreadedDriver::Shutdown() {
  if (!running_) return 0;
  pthread_cancel(driverthread);
  pthread_join(driverthread, nullptr);
  running_ = false;
  return 0;
}

int DriverTable::AddDriver(const char* name, DriverInitFn initfunc) {
  std::lock_guard<std::mutex> lock(world().mutex);
  world().drivers[name] = initfunc;
  return 0;
}
