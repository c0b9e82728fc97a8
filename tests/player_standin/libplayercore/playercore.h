// A stand-in for the handful of Player 3.x declarations the formation driver's adapter
// (plugin/driver/player/formation_driver.cc) uses, written from Player's documented
// interface (libplayercore's Driver, ThreadedDriver, Device, ConfigFile, Message; the
// position2d, laser and planner interfaces). CI, which has no Player, compiles the adapter
// against it, and tests/player_standin/player_double.cpp defines it as a small behavioural
// double of Player's driver core, so CTest runs the adapter (driver_adapter_test.cpp).
// Public declarations are Player's; private members are the double's own. Values of codes
// and subtypes are Player's. scripts/check-player-standin compares it with a Player install.
#pragma once

#include <pthread.h>

#include <vector>

#include <cstddef>
#include <cstdint>
#include <cstdio>

#define PLAYER_MSGQUEUE_DEFAULT_MAXLEN 1024
#define PLAYER_MSGTYPE_DATA 1
#define PLAYER_MSGTYPE_CMD 2
#define PLAYER_MSGTYPE_REQ 3
#define PLAYER_MSGTYPE_RESP_ACK 4

#define PLAYER_POSITION2D_CODE 4
#define PLAYER_POSITION2D_DATA_STATE 1
#define PLAYER_POSITION2D_CMD_VEL 1
#define PLAYER_POSITION2D_CMD_POS 2
#define PLAYER_LASER_CODE 6
#define PLAYER_LASER_DATA_SCAN 1
#define PLAYER_LASER_REQ_GET_GEOM 1
#define PLAYER_PLANNER_CODE 44
#define PLAYER_PLANNER_DATA_STATE 1
#define PLAYER_PLANNER_CMD_GOAL 1
#define PLAYER_PLANNER_REQ_GET_WAYPOINTS 1

#define PLAYER_ERROR(msg) std::fprintf(stderr, "error: " msg "\n")
#define PLAYER_ERROR1(msg, a) std::fprintf(stderr, "error: " msg "\n", a)
#define PLAYER_ERROR2(msg, a, b) std::fprintf(stderr, "error: " msg "\n", a, b)
#define PLAYER_WARN(msg) std::fprintf(stderr, "warning: " msg "\n")
#define PLAYER_WARN1(msg, a) std::fprintf(stderr, "warning: " msg "\n", a)
#define PLAYER_WARN2(msg, a, b) std::fprintf(stderr, "warning: " msg "\n", a, b)
#define PLAYER_WARN3(msg, a, b, c) std::fprintf(stderr, "warning: " msg "\n", a, b, c)
#define PLAYER_MSG1(level, msg, a) std::fprintf(stderr, msg "\n", a)
#define PLAYER_MSG2(level, msg, a, b) std::fprintf(stderr, msg "\n", a, b)

typedef struct player_devaddr {
  uint32_t host;
  uint32_t robot;
  uint16_t interf;
  uint16_t index;
} player_devaddr_t;

typedef struct player_msghdr {
  player_devaddr_t addr;
  uint8_t type;
  uint8_t subtype;
  double timestamp;
  uint32_t seq;
  uint32_t size;
} player_msghdr_t;

typedef struct player_pose2d {
  double px, py, pa;
} player_pose2d_t;

typedef struct player_pose3d {
  double px, py, pz, proll, ppitch, pyaw;
} player_pose3d_t;

typedef struct player_bbox3d {
  double sw, sl, sh;
} player_bbox3d_t;

typedef struct player_position2d_data {
  player_pose2d_t pos;
  player_pose2d_t vel;
  uint8_t stall;
} player_position2d_data_t;

typedef struct player_position2d_cmd_vel {
  player_pose2d_t vel;
  uint8_t state;
} player_position2d_cmd_vel_t;

typedef struct player_position2d_cmd_pos {
  player_pose2d_t pos;
  player_pose2d_t vel;
  uint8_t state;
} player_position2d_cmd_pos_t;

typedef struct player_laser_data {
  float min_angle;
  float max_angle;
  float resolution;
  float max_range;
  uint32_t ranges_count;
  float* ranges;
  uint32_t intensity_count;
  uint8_t* intensity;
  uint32_t id;
} player_laser_data_t;

typedef struct player_laser_geom {
  player_pose3d_t pose;
  player_bbox3d_t size;
} player_laser_geom_t;

typedef struct player_planner_data {
  uint8_t valid;
  uint8_t done;
  player_pose2d_t pos;
  player_pose2d_t goal;
  player_pose2d_t waypoint;
  int32_t waypoint_idx;
  uint32_t waypoints_count;
} player_planner_data_t;

typedef struct player_planner_cmd {
  player_pose2d_t goal;
} player_planner_cmd_t;

typedef struct player_planner_waypoints_req {
  double waypoints_distance;
  uint32_t waypoints_count;
  player_pose2d_t* waypoints;
} player_planner_waypoints_req_t;

class MessageQueue;
class QueuePointer {
 public:
  QueuePointer();
};

class Message {
 public:
  Message(const struct player_msghdr& Header, void* data, bool copy = true);
  static bool MatchMessage(player_msghdr_t* hdr, int type, int subtype, player_devaddr_t addr);
  player_msghdr_t* GetHeader();
  void* GetPayload();
  ~Message();

 private:
  player_msghdr_t header_;
  std::vector<unsigned char> payload_;
};

class ConfigFile {
 public:
  int GetTupleCount(int section, const char* name);
  const char* ReadTupleString(int section, const char* name, int index, const char* value);
  const char* ReadFilename(int section, const char* name, const char* value);
  int ReadDeviceAddr(player_devaddr_t* addr, int section, const char* name, int code, int index, const char* key);
};

class Device {
 public:
  static bool MatchDeviceAddress(player_devaddr_t addr1, player_devaddr_t addr2);
  int Subscribe(QueuePointer& sub_queue);
  int Unsubscribe(QueuePointer& sub_queue);
  void PutMsg(QueuePointer& resp_queue, uint8_t type, uint8_t subtype, void* src, size_t deprecated, double* timestamp);
  Message* Request(QueuePointer& resp_queue, uint8_t type, uint8_t subtype, void* src, size_t deprecated,
                   double* timestamp, bool threaded = true);
};

class DeviceTable {
 public:
  Device* GetDevice(player_devaddr_t addr, bool lookup_remote = true);
};

class PlayerTime {
 public:
  virtual ~PlayerTime();
  virtual int GetTimeDouble(double* time) = 0;
};

extern DeviceTable* deviceTable;
extern PlayerTime* GlobalTime;

class Driver {
 public:
  Driver(ConfigFile* cf, int section, bool overwrite_cmds = true, size_t queue_maxlen = PLAYER_MSGQUEUE_DEFAULT_MAXLEN);
  virtual ~Driver();
  int AddInterface(player_devaddr_t addr);
  void SetError(int code);
  virtual void Publish(player_devaddr_t addr, QueuePointer& queue, uint8_t type, uint8_t subtype, void* src = nullptr,
                       size_t deprecated = 0, double* timestamp = nullptr, bool copy = true);
  virtual void Publish(player_devaddr_t addr, uint8_t type, uint8_t subtype, void* src = nullptr,
                       size_t deprecated = 0, double* timestamp = nullptr, bool copy = true);
  virtual void Publish(QueuePointer& queue, player_msghdr_t* hdr, void* src, bool copy = true);
  virtual void Publish(player_msghdr_t* hdr, void* src, bool copy = true);
  virtual int ProcessMessage(QueuePointer& resp_queue, player_msghdr* hdr, void* data);
  void ProcessMessages();
  virtual int Setup();
  virtual int Shutdown();
  QueuePointer InQueue;
  player_devaddr_t device_addr;
};

class ThreadedDriver : public Driver {
 public:
  ThreadedDriver(ConfigFile* cf, int section, bool overwrite_cmds = true,
                 size_t queue_maxlen = PLAYER_MSGQUEUE_DEFAULT_MAXLEN);
  int Setup() override;
  int Shutdown() override;
  virtual int MainSetup();
  virtual void MainQuit();

 private:
  virtual void Main() = 0;
  static void* DummyMain(void* driver);
  static void DummyMainQuit(void* driver);
  pthread_t driverthread{};
  bool running_ = false;
  bool SetupSuccessful = false;
};

typedef Driver* (*DriverInitFn)(ConfigFile* cf, int section);

class DriverTable {
 public:
  int AddDriver(const char* name, DriverInitFn initfunc);
};
