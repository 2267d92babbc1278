#include "config/ParameterRegistry.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/Text.h"
#include "common/TextFile.h"

namespace osteon::config {
namespace {

bool parseInteger(const std::string& text, long long& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(t.c_str(), &end, 10);
  return errno == 0 && end == t.c_str() + t.size();
}

bool parseUnsigned(const std::string& text, unsigned long long& out) {
  const std::string t = trim(text);
  if (t.empty() || t[0] == '-') return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoull(t.c_str(), &end, 10);
  return errno == 0 && end == t.c_str() + t.size();
}

bool parseDouble(const std::string& text, double& out) {
  auto values = parseNumbers(text, ',');
  if (!values || values->size() != 1) return false;
  out = values->front();
  return true;
}

template <class T>
Status outOfRange(const std::string& where, const std::string& text, T min, T max) {
  std::ostringstream s;
  s << where << " = " << trim(text) << " is out of range [" << min << ", " << max << "]";
  return badInput(s.str());
}

// Flattens a YAML map into (dotted key, value text) pairs; sequences of scalars
// become comma-separated text.
Status flatten(const YAML::Node& node, const std::string& prefix, const std::string& source,
               std::vector<std::pair<std::string, std::string>>& out) {
  if (node.IsMap()) {
    for (const auto& item : node) {
      const std::string key =
          prefix.empty() ? item.first.as<std::string>() : prefix + "." + item.first.as<std::string>();
      if (Status s = flatten(item.second, key, source, out); !s) return s;
    }
    return {};
  }
  const std::string where = source + ":" + std::to_string(node.Mark().line + 1) + ": " + prefix;
  if (node.IsScalar()) {
    out.emplace_back(prefix, node.as<std::string>());
    return {};
  }
  if (node.IsSequence()) {
    std::string joined;
    for (const auto& element : node) {
      if (!element.IsScalar()) return badInput(where + ": a list may only hold plain values");
      joined += (joined.empty() ? "" : ",") + element.as<std::string>();
    }
    out.emplace_back(prefix, joined);
    return {};
  }
  return badInput(where + " has no value");
}

}  // namespace

void ParameterRegistry::add(const std::string& key, int64_t* target, int64_t min, int64_t max,
                            const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        long long v = 0;
                        if (!parseInteger(text, v))
                          return badInput(where + " = " + trim(text) + " is not a whole number");
                        if (v < min || v > max) return outOfRange(where, text, min, max);
                        *target = v;
                        return {};
                      },
                      [=] { return std::to_string(*target); }});
}

void ParameterRegistry::add(const std::string& key, int* target, int min, int max, const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        long long v = 0;
                        if (!parseInteger(text, v))
                          return badInput(where + " = " + trim(text) + " is not a whole number");
                        if (v < min || v > max) return outOfRange(where, text, min, max);
                        *target = static_cast<int>(v);
                        return {};
                      },
                      [=] { return std::to_string(*target); }});
}

void ParameterRegistry::add(const std::string& key, uint64_t* target, uint64_t min, uint64_t max,
                            const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        unsigned long long v = 0;
                        if (!parseUnsigned(text, v))
                          return badInput(where + " = " + trim(text) + " is not a non-negative whole number");
                        if (v < min || v > max) return outOfRange(where, text, min, max);
                        *target = v;
                        return {};
                      },
                      [=] { return std::to_string(*target); }});
}

void ParameterRegistry::add(const std::string& key, double* target, double min, double max, const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        double v = 0;
                        if (!parseDouble(text, v)) return badInput(where + " = " + trim(text) + " is not a number");
                        if (!(v >= min && v <= max)) return outOfRange(where, text, min, max);
                        *target = v;
                        return {};
                      },
                      [=] { return formatNumber(*target); }});
}

void ParameterRegistry::add(const std::string& key, Index3* target, int64_t min, int64_t max, const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        const std::vector<std::string> parts = split(text, ',');
                        Index3 v{};
                        long long x = 0;
                        if (parts.size() != 3)
                          return badInput(where + " = " + trim(text) + " is not three whole numbers");
                        for (int a = 0; a < 3; ++a) {
                          if (!parseInteger(parts[a], x))
                            return badInput(where + " = " + trim(text) + " is not three whole numbers");
                          if (x < min || x > max) return outOfRange(where, text, min, max);
                          v[a] = x;
                        }
                        *target = v;
                        return {};
                      },
                      [=] {
                        return std::to_string((*target)[0]) + "," + std::to_string((*target)[1]) + "," +
                               std::to_string((*target)[2]);
                      }});
}

void ParameterRegistry::add(const std::string& key, Vec3* target, double min, double max, const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        auto values = parseNumbers(text, ',');
                        if (!values || values->size() != 3)
                          return badInput(where + " = " + trim(text) + " is not three numbers");
                        for (double v : *values)
                          if (!(v >= min && v <= max)) return outOfRange(where, text, min, max);
                        *target = {(*values)[0], (*values)[1], (*values)[2]};
                        return {};
                      },
                      [=] {
                        return formatNumber((*target)[0]) + "," + formatNumber((*target)[1]) + "," +
                               formatNumber((*target)[2]);
                      }});
}

void ParameterRegistry::add(const std::string& key, bool* target, const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        const std::string t = toLower(trim(text));
                        if (t == "true" || t == "yes" || t == "on" || t == "1")
                          *target = true;
                        else if (t == "false" || t == "no" || t == "off" || t == "0")
                          *target = false;
                        else
                          return badInput(where + " = " + trim(text) + " is not true or false");
                        return {};
                      },
                      [=] { return std::string(*target ? "true" : "false"); }});
}

void ParameterRegistry::add(const std::string& key, std::string* target, std::vector<std::string> choices,
                            const std::string& help) {
  entries_.push_back({key, help,
                      [=](const std::string& text, const std::string& where) -> Status {
                        const std::string t = trim(text);
                        if (!choices.empty()) {
                          bool known = false;
                          std::string list;
                          for (const std::string& c : choices) {
                            known = known || c == t;
                            list += (list.empty() ? "" : ", ") + c;
                          }
                          if (!known) return badInput(where + " = " + t + " is not one of: " + list);
                        }
                        *target = t;
                        return {};
                      },
                      [=] { return *target; }});
}

const ParameterRegistry::Entry* ParameterRegistry::find(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

bool ParameterRegistry::has(const std::string& key) const { return find(key) != nullptr; }

std::vector<std::string> ParameterRegistry::keys() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.key);
  return out;
}

std::string ParameterRegistry::valueText(const std::string& key) const {
  const Entry* e = find(key);
  return e ? e->format() : std::string();
}

Status ParameterRegistry::set(const std::string& key, const std::string& text, const std::string& source) {
  const Entry* e = find(key);
  if (!e) {
    // Name the keys of the same section, so a typo is easy to see.
    const std::string section = key.substr(0, key.find('.'));
    std::string known;
    for (const Entry& other : entries_)
      if (other.key.compare(0, section.size() + 1, section + ".") == 0)
        known += (known.empty() ? "" : ", ") + other.key;
    return badInput(source + ": unknown key '" + key + "'" +
                    (known.empty() ? "" : " (known in " + section + ": " + known + ")"));
  }
  return e->parse(text, source + ": " + key);
}

Status ParameterRegistry::setAssignment(const std::string& assignment, const std::string& source) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) return badInput(source + ": expected key=value, got '" + assignment + "'");
  return set(trim(assignment.substr(0, eq)), assignment.substr(eq + 1), source);
}

Status ParameterRegistry::loadYamlText(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return badInput(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) return {};
  if (!root.IsMap()) return badInput(source + ": expected a map of sections at the top level");
  std::vector<std::pair<std::string, std::string>> values;
  try {
    if (Status s = flatten(root, "", source, values); !s) return s;
  } catch (const YAML::Exception& e) {
    return badInput(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  for (const auto& [key, value] : values)
    if (Status s = set(key, value, source); !s) return s;
  return {};
}

Status ParameterRegistry::loadYamlFile(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return loadYamlText(*text, path.string());
}

std::string ParameterRegistry::describe() const {
  std::string out;
  for (const Entry& e : entries_) out += e.key + " = " + e.format() + "    # " + e.help + "\n";
  return out;
}

namespace {

std::vector<std::string> dottedParts(const std::string& key) {
  std::vector<std::string> parts;
  for (size_t from = 0;;) {
    const size_t dot = key.find('.', from);
    parts.push_back(key.substr(from, dot - from));
    if (dot == std::string::npos) return parts;
    from = dot + 1;
  }
}

// `text` as comment lines of at most `width` columns, indented.
std::string commentLines(const std::string& text, const std::string& indent, size_t width) {
  std::string out, line;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!line.empty() && indent.size() + 2 + line.size() + 1 + word.size() > width) {
      out += indent + "# " + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + "# " + line + "\n";
  return out;
}

}  // namespace

std::string ParameterRegistry::yamlText(const std::string& header) const {
  constexpr size_t kWidth = 100;
  std::string out = header;
  std::vector<std::string> open;  // the maps the last key was in
  for (const Entry& e : entries_) {
    std::vector<std::string> parts = dottedParts(e.key);
    const std::string name = parts.back();
    parts.pop_back();
    size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
    if (common == 0 && !parts.empty() && (open.empty() || open[0] != parts[0])) out += "\n";
    for (size_t level = common; level < parts.size(); ++level)
      out += std::string(2 * level, ' ') + parts[level] + ":\n";
    open = parts;
    const std::string indent(2 * parts.size(), ' ');
    std::string value = e.format();
    if (value.find(',') != std::string::npos) {  // a vector: a YAML list
      std::string list = "[";
      for (char c : value) list += c == ',' ? std::string(", ") : std::string(1, c);
      value = list + "]";
    }
    out += commentLines(e.help, indent, kWidth) + indent + name + ": " + value + "\n";
  }
  return out;
}

}  // namespace osteon::config
