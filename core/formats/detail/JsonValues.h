#pragma once
// Parsing JSON and reading numbers, points and rotations from it, for the io module's
// file formats; errors say where (`where` names the file and the entry).

#include <string>

#include <nlohmann/json.hpp>

#include "common/Expected.h"
#include "common/Vec3.h"

namespace osteon::formats {

// The parsed document, or "<file>: not valid JSON (byte N)", or "…: a number
// too large (…)" for one beyond a double (found by fuzzing: nlohmann::json
// throws out_of_range, not parse_error, for 1e999).
inline Expected<nlohmann::json> parseJson(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return badInput(file + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::out_of_range&) {
    return badInput(file + ": not valid JSON (a number too large for a double)");
  } catch (const nlohmann::json::exception& e) {
    return badInput(file + ": not valid JSON (" + e.what() + ")");
  }
}

// Runs `read`, a reader of a parsed document: a value of a type it did not check
// first (nlohmann-json throws type_error from value() and get()) is a bad file,
// not a crash (found by fuzz_markups_json: {"markups": [{"type": 5}]}).
template <class Read>
auto guardedRead(const std::string& file, Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    return badInput(file + ": a value of the wrong type (" + e.what() + ")");
  }
}

// A list of three finite numbers: "<where> is not a list of three numbers".
inline Expected<Vec3> readVec3(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3) return badInput(where + " is not a list of three numbers");
  Vec3 v{};
  for (size_t i = 0; i < 3; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>()))
      return badInput(where + " is not a list of three numbers");
    v[i] = value[i].get<double>();
  }
  return v;
}

// Three rows of three numbers forming a proper rotation (to 1e-6).
inline Expected<Mat3> readRotation(const nlohmann::json& rows, const std::string& where) {
  Mat3 m{};
  if (!rows.is_array() || rows.size() != 3) return badInput(where + ": rotation is not 3 rows of 3 numbers");
  for (size_t r = 0; r < 3; ++r) {
    auto row = readVec3(rows[r], where);
    if (!row) return badInput(where + ": rotation is not 3 rows of 3 numbers");
    m[r] = *row;
  }
  if (!isRotation(m)) return badInput(where + ": rotation is not a proper rotation matrix");
  return m;
}

}  // namespace osteon::formats
