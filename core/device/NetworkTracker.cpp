#include "device/NetworkTracker.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "device/TrackerBackends.h"
#include "device/TrackerFactory.h"

namespace osteon::device {
namespace {

constexpr size_t kMaxDatagram = 65536;

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Status validate(const NetworkTrackerParams& p) {
  const std::string what = std::string(p.protocol) + " tracker: ";
  if (!p.decode) return internalError(what + "no packet decoder");
  if (!(p.lost_after_s > 0) || !std::isfinite(p.lost_after_s))
    return badInput(what + "the time after which it is lost must be a positive number of seconds");
  if (p.head_body_id < 0 || p.stylus_flystick_id < 0)
    return badInput(what + "body and Flystick ids must not be negative");
  if (!isRotation(p.tracker_to_display.rotation))
    return badInput(what + "the calibration's rotation is not a proper rotation matrix");
  return {};
}

Expected<std::unique_ptr<NetworkTracker>> NetworkTracker::open(const NetworkTrackerParams& params) {
  if (Status s = validate(params); !s) return s.error();
  const std::string what = std::string(params.protocol) + " tracker on UDP port " + std::to_string(params.port);
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (s < 0) return badInput(what + ": cannot create a socket (" + std::strerror(errno) + ")");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(params.port);
  address.sin_addr.s_addr = htonl(params.loopback_only ? INADDR_LOOPBACK : INADDR_ANY);
  if (::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    const std::string why = std::strerror(errno);
    ::close(s);
    return badInput(what + ": cannot listen (" + why + ")");
  }
  // Wake up regularly to notice stop_, without a second descriptor.
  timeval timeout{0, 100000};
  ::setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  socklen_t length = sizeof address;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&address), &length);
  return std::unique_ptr<NetworkTracker>(new NetworkTracker(params, s, ntohs(address.sin_port)));
}

NetworkTracker::NetworkTracker(const NetworkTrackerParams& params, int socket, uint16_t port)
    : params_(params), socket_(socket), port_(port), thread_([this] { receive(); }) {}

NetworkTracker::~NetworkTracker() {
  stop_ = true;
  thread_.join();
  ::close(socket_);
}

void NetworkTracker::receive() {
  std::vector<uint8_t> buffer(kMaxDatagram);
  while (!stop_) {
    const ssize_t n = ::recv(socket_, buffer.data(), buffer.size(), 0);
    if (n >= 0) accept(buffer.data(), static_cast<size_t>(n));
  }
}

bool decodeOpentrackPacket(const uint8_t* data, size_t size, const NetworkTrackerParams& params, DeviceState& sample,
                           uint64_t& /*bad_lines*/) {
  auto head = parseOpentrackPacket(data, size);
  if (!head) return false;
  sample.head = params.tracker_to_display * *head;
  return true;
}

bool decodeDTrackPacket(const uint8_t* data, size_t size, const NetworkTrackerParams& params, DeviceState& sample,
                        uint64_t& bad_lines) {
  auto frame = parseDTrackPacket(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!frame) return false;
  bad_lines = frame->bad_lines.size();
  sample.time_s = frame->timestamp_s.value_or(0);
  for (const DTrackBody& body : frame->bodies)
    if (body.id == params.head_body_id && body.pose) sample.head = params.tracker_to_display * *body.pose;
  for (const DTrackFlystick& stick : frame->flysticks) {
    if (stick.id != params.stylus_flystick_id) continue;
    if (stick.pose) sample.stylus = params.tracker_to_display * *stick.pose;
    sample.big_button = !stick.buttons.empty() && stick.buttons[0] ? 1.0 : 0.0;
    sample.small_button = stick.buttons.size() > 1 && stick.buttons[1];
  }
  return true;
}

void NetworkTracker::accept(const uint8_t* data, size_t size) {
  DeviceState sample;
  uint64_t bad_lines = 0;
  const bool good = params_.decode(data, size, params_, sample, bad_lines);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!good) {
    ++state_.dropped;
    return;
  }
  sample.packets = state_.packets + 1;
  sample.dropped = state_.dropped;
  sample.bad_lines = state_.bad_lines + bad_lines;
  state_ = sample;
  last_packet_s_ = steadySeconds();
}

DeviceState NetworkTracker::poll(double /*now_s*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  DeviceState state = state_;
  state.connected = steadySeconds() - last_packet_s_ <= params_.lost_after_s;
  return state;
}

std::string NetworkTracker::describe() const {
  return std::string(params_.protocol) + " on UDP port " + std::to_string(port_);
}

namespace detail {
namespace {

Expected<std::unique_ptr<TrackerDevice>> openNetworkTracker(const DisplayConfig& display, const char* protocol,
                                                            PacketDecoder decode, const Pose& tracker_to_display) {
  const TrackerConfig& t = display.tracker;
  NetworkTrackerParams p;
  p.protocol = protocol;
  p.decode = decode;
  p.port = t.port;
  p.lost_after_s = t.lost_after_s;
  p.tracker_to_display = tracker_to_display;
  p.head_body_id = t.head_body_id;
  p.stylus_flystick_id = t.stylus_flystick_id;
  auto tracker = NetworkTracker::open(p);
  if (!tracker) return tracker.error();
  return std::unique_ptr<TrackerDevice>(std::move(*tracker));
}

}  // namespace

extern const TrackerBackend kDTrackBackend{
    "dtrack", "dtrack2", TrackerArgument::Port, "ART DTrack2's UDP output: glasses and a Flystick (CAVEs)",
    [](const DisplayConfig& display, const TimelineReader&) {
      return openNetworkTracker(display, "DTrack2", decodeDTrackPacket, display.tracker.tracker_to_display);
    }};

extern const TrackerBackend kOpentrackBackend{
    "opentrack", nullptr, TrackerArgument::Port, "opentrack's UDP output: a webcam or IR head tracker",
    [](const DisplayConfig& display, const TimelineReader&) {
      const TrackerConfig& t = display.tracker;
      return openNetworkTracker(display, "opentrack", decodeOpentrackPacket,
                                t.calibrated ? t.tracker_to_display : opentrackAtRest(display));
    }};

}  // namespace detail

}  // namespace osteon::device
