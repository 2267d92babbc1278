#pragma once
// Reading a YAML map into typed targets with errors that say where: "file:line:
// path.key: problem". For the io module's YAML formats (display configs).

#include <cmath>
#include <optional>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "common/Expected.h"
#include "common/Text.h"
#include "common/Vec3.h"

namespace osteon::formats {

// Reads one YAML map into targets. Absent keys leave their target as it is; the
// first problem is kept and later reads do nothing; finish() also refuses keys
// nobody read (typos).
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string file, std::string path)
      : node_(node), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) fail(locate(node_) + (path_.empty() ? "the file" : path_) + ": must be a map of keys");
  }

  bool has(const std::string& key) const { return ok() && node_[key]; }
  // "file:line: path.key"
  std::string where(const std::string& key) const {
    // A node that is not a map has no keys (yaml-cpp throws on a scalar's operator[]).
    const YAML::Node n = node_.IsMap() ? node_[key] : YAML::Node();
    return locate(n ? n : node_) + (path_.empty() ? key : path_ + "." + key);
  }
  YAML::Node take(const std::string& key) {
    taken_.insert(key);
    const YAML::Node& node = node_;  // the const operator[] never adds the key
    return ok() ? node[key] : YAML::Node();
  }
  const std::string& file() const { return file_; }
  MapReader child(const std::string& key) {
    return MapReader(take(key), file_, path_.empty() ? key : path_ + "." + key);
  }
  MapReader element(const YAML::Node& list, const std::string& key, size_t i) const {
    return MapReader(list[i], file_, (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(i) + "]");
  }

  void number(const std::string& key, double& target) {
    const YAML::Node n = take(key);
    if (n) asNumber(n, where(key), target);
  }
  void range(const std::string& key, double& target, double low, double high) {
    number(key, target);
    if (ok() && has(key) && (target < low || target > high))
      fail(where(key) + ": must be within " + formatNumber(low) + " … " + formatNumber(high));
  }
  void range(const std::string& key, std::optional<double>& target, double low, double high) {
    if (!has(key)) return;
    double value = 0;
    range(key, value, low, high);
    if (ok()) target = value;
  }
  void integer(const std::string& key, int& target, int low, int high) {
    double value = target;
    number(key, value);
    if (ok() && has(key) && (value != std::floor(value) || value < low || value > high))
      fail(where(key) + ": must be a whole number from " + std::to_string(low) + " to " + std::to_string(high));
    if (ok()) target = static_cast<int>(value);
  }
  void flag(const std::string& key, bool& target) {
    const YAML::Node n = take(key);
    if (!n) return;
    try {
      target = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(where(key) + ": must be true or false");
    }
  }
  void text(const std::string& key, std::string& target) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsScalar())
      fail(where(key) + ": must be a plain value");
    else
      target = n.as<std::string>();
  }
  void numbers(const std::string& key, double* target, size_t count, bool required) {
    const YAML::Node n = take(key);
    if (!ok() || (!n && !required)) return;
    if (!n || !n.IsSequence() || n.size() != count)
      return fail(where(key) + ": must be a list of " + std::to_string(count) + " numbers");
    for (size_t i = 0; i < count; ++i) asNumber(n[i], where(key), target[i]);
  }
  void vec3(const std::string& key, Vec3& target, bool required) { numbers(key, target.data(), 3, required); }
  void rotation(const std::string& key, Mat3& target) {
    const YAML::Node rows = take(key);
    if (!rows) return;
    Mat3 m{};
    const bool shaped = rows.IsSequence() && rows.size() == 3;
    for (size_t r = 0; shaped && r < 3; ++r) {
      if (!rows[r].IsSequence() || rows[r].size() != 3) return fail(where(key) + ": must be 3 rows of 3 numbers");
      for (size_t c = 0; c < 3; ++c) asNumber(rows[r][c], where(key), m[r][c]);
    }
    if (!shaped) return fail(where(key) + ": must be 3 rows of 3 numbers");
    if (ok() && !isRotation(m)) return fail(where(key) + ": not a proper rotation matrix");
    if (ok()) target = m;
  }
  void fail(const std::string& message) {
    if (ok()) error_ = badInput(message);
  }
  bool ok() const { return static_cast<bool>(error_); }
  Status finish() {
    if (!ok()) return error_;
    for (const auto& item : node_) {
      const std::string key = item.first.as<std::string>();
      if (!taken_.count(key)) fail(where(key) + ": unknown key");
    }
    return error_;
  }

 private:
  std::string locate(const YAML::Node& n) const {
    const int line = n.Mark().line;
    return file_ + (line >= 0 ? ":" + std::to_string(line + 1) : "") + ": ";
  }
  void asNumber(const YAML::Node& n, const std::string& where, double& target) {
    if (!ok()) return;
    try {
      const double value = n.as<double>();
      if (std::isfinite(value)) {
        target = value;
        return;
      }
    } catch (const YAML::Exception&) {
    }
    fail(where + ": must be a number");
  }

  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> taken_;
  Status error_;
};

}  // namespace osteon::formats
