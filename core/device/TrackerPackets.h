#pragma once
// Parsers for network trackers' packets: pure functions over the bytes of one
// UDP datagram. Bad or truncated packets give an error (the receiver counts and
// drops them); nothing here reads a socket or keeps state.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/Expected.h"
#include "common/Pose.h"

namespace osteon::device {

// Poses are in tracker space: translation_mm is the body's position (mm), and the
// rotation's columns are the body's axes.

// --- ART DTrack2 ASCII output (the common tracker of CAVEs) ------------------
struct DTrackBody {
  int id = 0;
  double quality = 0;        // 0..1; negative when the body is not tracked
  std::optional<Pose> pose;  // none when not tracked
};

struct DTrackFlystick {
  int id = 0;
  double quality = 0;
  std::optional<Pose> pose;
  std::vector<bool> buttons;        // button n pressed; n = 0 is the trigger (any number of buttons)
  std::vector<double> controllers;  // joystick axes, −1..1 (any number)
};

struct DTrackFrame {
  uint64_t frame = 0;                     // "fr": DTrack's frame counter
  std::optional<double> timestamp_s;      // "ts": seconds since midnight (UTC)
  std::vector<DTrackBody> bodies;         // "6d"
  std::vector<DTrackFlystick> flysticks;  // "6df2"
  std::vector<std::string> bad_lines;     // why each malformed 6d or 6df2 line was skipped
};

// One datagram, as ART's DTrackSDK reads it: lines "fr", "ts", "6d", "6df2" are
// read; other line types (3d, 6dcal, 6dmt, gl, …) are skipped. A malformed 6d or
// 6df2 line is skipped and named in bad_lines, the other lines kept. An error (the
// datagram dropped) when there is no good "fr" line or "ts" is not a time.
Expected<DTrackFrame> parseDTrackPacket(std::string_view packet);

// --- opentrack "UDP over network" output (webcam and IR head trackers) ---------
// 48 bytes: six little-endian doubles x, y, z (cm), yaw, pitch, roll (degrees).
// Tracker space: x right, y up, z towards the viewer; rotation = Ry(yaw) · Rx(pitch) · Rz(roll).
Expected<Pose> parseOpentrackPacket(const uint8_t* data, size_t size);

}  // namespace osteon::device
