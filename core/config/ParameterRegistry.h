#pragma once
// Named, typed, range-checked parameters bound to the fields of params structs.
// Values come from a YAML config file (nested maps flatten to dotted keys:
// `phantom: {seed: 3}` is phantom.seed) and from command-line overrides; an
// unknown key or a value out of range is an error that names the key.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Vec3.h"

namespace osteon::config {

class ParameterRegistry {
 public:
  // Each add() binds `key` to *target, which must outlive the registry. Ranges are
  // inclusive. `help` is one sentence with the unit.
  void add(const std::string& key, int* target, int min, int max, const std::string& help);
  void add(const std::string& key, int64_t* target, int64_t min, int64_t max, const std::string& help);
  void add(const std::string& key, uint64_t* target, uint64_t min, uint64_t max, const std::string& help);
  void add(const std::string& key, double* target, double min, double max, const std::string& help);
  void add(const std::string& key, Index3* target, int64_t min, int64_t max, const std::string& help);
  void add(const std::string& key, Vec3* target, double min, double max, const std::string& help);
  void add(const std::string& key, bool* target, const std::string& help);
  void add(const std::string& key, std::string* target, std::vector<std::string> choices, const std::string& help);

  // Parses `text` for `key`; `source` (a file name or an option) prefixes errors.
  Status set(const std::string& key, const std::string& text, const std::string& source);
  // "key=value", as given to --set.
  Status setAssignment(const std::string& assignment, const std::string& source);
  Status loadYamlFile(const std::filesystem::path& path);
  Status loadYamlText(const std::string& text, const std::string& source);

  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;
  std::string valueText(const std::string& key) const;
  // Every key with its current value and help, one per line.
  std::string describe() const;
  // Every key with its current value as a YAML config file (dotted keys nested,
  // in the order they were added), each under its help as a comment; `header`
  // (comment lines) first. loadYamlText() of it gives the same values.
  std::string yamlText(const std::string& header) const;

 private:
  struct Entry {
    std::string key, help;
    std::function<Status(const std::string& text, const std::string& where)> parse;
    std::function<std::string()> format;
  };
  const Entry* find(const std::string& key) const;
  std::vector<Entry> entries_;
};

}  // namespace osteon::config
