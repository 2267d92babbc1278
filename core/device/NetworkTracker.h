#pragma once
// Network back-ends: a thread receives UDP datagrams from a tracker, parses each
// (TrackerPackets.h), counts and drops the bad ones, and keeps the newest state.
// poll() never blocks. A tracker that sends nothing for `lost_after_s` is
// reported lost (connected = false) until it sends again.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/Expected.h"
#include "device/TrackerDevice.h"

namespace osteon::device {

struct NetworkTrackerParams;

// Turns one datagram into a sample, its poses in display space (`params`'
// calibration applied); false for a malformed one (counted and dropped).
// `bad_lines`: parts of an accepted datagram skipped as malformed.
using PacketDecoder = bool (*)(const uint8_t* data, size_t size, const NetworkTrackerParams& params,
                               DeviceState& sample, uint64_t& bad_lines);

// The two protocols' decoders (TrackerPackets.h's parsers).
bool decodeDTrackPacket(const uint8_t* data, size_t size, const NetworkTrackerParams& params, DeviceState& sample,
                        uint64_t& bad_lines);
bool decodeOpentrackPacket(const uint8_t* data, size_t size, const NetworkTrackerParams& params, DeviceState& sample,
                           uint64_t& bad_lines);

struct NetworkTrackerParams {
  const char* protocol = "DTrack2";  // for messages
  PacketDecoder decode = decodeDTrackPacket;
  uint16_t port = 5000;        // UDP port to listen on; 0 = any free port (tests)
  bool loopback_only = false;  // listen on 127.0.0.1 only
  double lost_after_s = 0.5;   // no datagram for this long: reported lost
  Pose tracker_to_display;     // calibration, measured at set-up: tracker space → display space (mm)
  // DTrack2: which body is the glasses and which Flystick the stylus (its button 0,
  // the trigger, is the big button; button 1 the small one).
  int head_body_id = 0;
  int stylus_flystick_id = 0;
};

// No decoder, a non-positive lost_after_s, a negative body or Flystick id, or a calibration
// whose rotation is not a proper rotation is refused, by name.
Status validate(const NetworkTrackerParams& params);

// Listens on its own thread; poll() may be called from any one other thread.
class NetworkTracker : public TrackerDevice {
 public:
  // Errors: parameters outside validate()'s ranges; the port cannot be bound (in
  // use, no permission), naming it.
  static Expected<std::unique_ptr<NetworkTracker>> open(const NetworkTrackerParams& params);
  ~NetworkTracker() override;  // stops and joins the receiving thread

  DeviceState poll(double now_s) override;
  std::string describe() const override;
  uint16_t port() const { return port_; }

 private:
  NetworkTracker(const NetworkTrackerParams& params, int socket, uint16_t port);
  void receive();
  void accept(const uint8_t* data, size_t size);

  NetworkTrackerParams params_;
  int socket_;
  uint16_t port_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  DeviceState state_;  // the newest accepted sample (connected is decided in poll)
  double last_packet_s_ = -1e300;
  std::thread thread_;
};

}  // namespace osteon::device
