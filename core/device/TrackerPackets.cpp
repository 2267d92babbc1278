#include "device/TrackerPackets.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace osteon::device {
namespace {

constexpr size_t kOpentrackPacketBytes = 48;

// Reads the numbers of the next "[...]" block of `line` from `pos` on.
bool readBlock(std::string_view line, size_t& pos, std::vector<double>& numbers) {
  numbers.clear();
  const size_t open = line.find('[', pos);
  if (open == std::string_view::npos) return false;
  const size_t close = line.find(']', open);
  if (close == std::string_view::npos) return false;
  // strtod needs a terminated string: copy the block (a few dozen bytes).
  const std::string block(line.substr(open + 1, close - open - 1));
  const char* p = block.c_str();
  char* end = nullptr;
  for (;;) {
    while (*p == ' ' || *p == '\t') ++p;
    if (*p == '\0') break;
    const double v = std::strtod(p, &end);
    if (end == p || !std::isfinite(v)) return false;
    numbers.push_back(v);
    p = end;
  }
  pos = close + 1;
  return true;
}

bool readCount(std::string_view line, size_t& pos, long& count) {
  while (pos < line.size() && line[pos] == ' ') ++pos;
  const std::string word(line.substr(pos, line.find(' ', pos) - pos));
  char* end = nullptr;
  count = std::strtol(word.c_str(), &end, 10);
  if (word.empty() || *end != '\0' || count < 0 || count > 1000) return false;
  pos += word.size();
  return true;
}

// A whole number from 0 to `most` (an id, a count), or nullopt: a double beyond a
// long must not be cast (found by fuzz_dtrack_packet: 4e110 buttons).
std::optional<long> wholeNumber(double v, long most) {
  if (!(v >= 0 && v <= static_cast<double>(most)) || v != std::floor(v)) return std::nullopt;
  return static_cast<long>(v);
}

// DTrack sends the rotation column by column: b0 b1 b2 is the body's x axis.
Pose poseFrom(const std::vector<double>& position, const std::vector<double>& b) {
  Pose pose;
  pose.translation_mm = {position[0], position[1], position[2]};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pose.rotation[r][c] = b[static_cast<size_t>(3 * c + r)];
  return pose;
}

Status parseBodies(std::string_view line, size_t pos, DTrackFrame& frame) {
  long count = 0;
  if (!readCount(line, pos, count)) return badInput("6d line: no body count");
  std::vector<double> head, position, rotation;
  for (long n = 0; n < count; ++n) {
    if (!readBlock(line, pos, head) || head.size() != 2 || !readBlock(line, pos, position) || position.size() != 6 ||
        !readBlock(line, pos, rotation) || rotation.size() != 9)
      return badInput("6d line: body " + std::to_string(n + 1) + " of " + std::to_string(count) + " is incomplete");
    const auto id = wholeNumber(head[0], 1000000);
    if (!id)
      return badInput("6d line: body " + std::to_string(n + 1) + " of " + std::to_string(count) + " has no valid id");
    DTrackBody body;
    body.id = static_cast<int>(*id);
    body.quality = head[1];
    if (body.quality >= 0) body.pose = poseFrom(position, rotation);
    frame.bodies.push_back(std::move(body));
  }
  return {};
}

// As ART's DTrackSDK reads it: [id qu nbt nct][sx sy sz][b0 … b8][bt0 … ct0 ct1 …],
// the last block holding the button words (button n in bit n % 32 of word n / 32)
// and then the controllers.
Status parseFlysticks(std::string_view line, size_t pos, DTrackFrame& frame) {
  long defined = 0, count = 0;
  if (!readCount(line, pos, defined) || !readCount(line, pos, count)) return badInput("6df2 line: no flystick counts");
  std::vector<double> head, position, rotation, inputs;
  for (long n = 0; n < count; ++n) {
    const std::string which = "6df2 line: flystick " + std::to_string(n + 1) + " of " + std::to_string(count);
    if (!readBlock(line, pos, head) || head.size() != 4 || !readBlock(line, pos, position) || position.size() != 3 ||
        !readBlock(line, pos, rotation) || rotation.size() != 9 || !readBlock(line, pos, inputs))
      return badInput(which + " is incomplete");
    const auto id = wholeNumber(head[0], 1000000), buttons = wholeNumber(head[2], 1024),
               controllers = wholeNumber(head[3], 1024);
    if (!id || !buttons || !controllers)
      return badInput(which + ": its id, button count or controller count is not a whole number in range");
    const long button_count = *buttons, controller_count = *controllers;
    const long words = (button_count + 31) / 32;
    if (static_cast<long>(inputs.size()) != words + controller_count)
      return badInput(which + ": " + std::to_string(inputs.size()) + " button and controller values, but " +
                      std::to_string(words) + " button word(s) and " + std::to_string(controller_count) +
                      " controller(s) announced");
    DTrackFlystick stick;
    stick.id = static_cast<int>(*id);
    stick.quality = head[1];
    if (stick.quality >= 0) stick.pose = poseFrom(position, rotation);
    for (long b = 0; b < button_count; ++b) {
      const double word = inputs[static_cast<size_t>(b / 32)];
      if (!(word >= 0 && word <= 4294967295.0)) return badInput(which + ": a button word is not a 32-bit number");
      stick.buttons.push_back((static_cast<uint32_t>(word) >> (b % 32)) & 1u);
    }
    stick.controllers.assign(inputs.begin() + words, inputs.end());
    frame.flysticks.push_back(std::move(stick));
  }
  return {};
}

Mat3 rotationAbout(int axis, double degrees) {
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  if (axis == 0) return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  if (axis == 1) return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

double littleEndianDouble(const uint8_t* bytes) {
  uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = (bits << 8) | bytes[i];
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace

Expected<DTrackFrame> parseDTrackPacket(std::string_view packet) {
  DTrackFrame frame;
  bool has_frame = false;
  size_t start = 0;
  while (start < packet.size()) {
    size_t end = packet.find('\n', start);
    if (end == std::string_view::npos) end = packet.size();
    std::string_view line = packet.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const size_t space = line.find(' ');
    const std::string_view type = line.substr(0, space);
    const size_t rest = space == std::string_view::npos ? line.size() : space + 1;
    if (type == "fr") {
      const std::string word(line.substr(rest));
      char* stop = nullptr;
      const long value = std::strtol(word.c_str(), &stop, 10);
      if (word.empty() || *stop != '\0' || value < 0) return badInput("fr line: '" + word + "' is not a frame number");
      frame.frame = static_cast<uint64_t>(value);
      has_frame = true;
    } else if (type == "ts") {
      const std::string word(line.substr(rest));
      char* stop = nullptr;
      const double t = std::strtod(word.c_str(), &stop);
      if (word.empty() || *stop != '\0' || !std::isfinite(t)) return badInput("ts line: '" + word + "' is not a time");
      frame.timestamp_s = t;
    } else if (type == "6d" || type == "6df2") {
      // A bad line costs only itself: the glasses' line stays good when the Flystick's is not.
      DTrackFrame line_frame;
      const Status s = type == "6d" ? parseBodies(line, rest, line_frame) : parseFlysticks(line, rest, line_frame);
      if (!s) {
        frame.bad_lines.push_back(s.error().message);
        continue;
      }
      for (DTrackBody& b : line_frame.bodies) frame.bodies.push_back(std::move(b));
      for (DTrackFlystick& f : line_frame.flysticks) frame.flysticks.push_back(std::move(f));
    }
  }
  if (!has_frame) return badInput("no 'fr' line: not a DTrack2 ASCII packet");
  return frame;
}

Expected<Pose> parseOpentrackPacket(const uint8_t* data, size_t size) {
  if (size != kOpentrackPacketBytes)
    return badInput("opentrack packet of " + std::to_string(size) + " bytes; expected 48 (six doubles)");
  double v[6];
  for (int i = 0; i < 6; ++i) {
    v[i] = littleEndianDouble(data + 8 * i);
    if (!std::isfinite(v[i])) return badInput("opentrack packet: value " + std::to_string(i + 1) + " is not finite");
  }
  Pose pose;
  pose.translation_mm = {v[0] * 10, v[1] * 10, v[2] * 10};
  pose.rotation = rotationAbout(1, v[3]) * rotationAbout(0, v[4]) * rotationAbout(2, v[5]);
  return pose;
}

}  // namespace osteon::device
