#include "BoneOptions.h"

#include <sstream>

#include "common/Text.h"

namespace osteon::bonesplugin {
namespace {

Expected<mesh::SmoothingMethod> smoothingMethod(const std::string& name) {
  if (name == "taubin") return mesh::SmoothingMethod::Taubin;
  if (name == "laplacian") return mesh::SmoothingMethod::Laplacian;
  if (name == "none") return mesh::SmoothingMethod::None;
  return badInput("option smooth: unknown method '" + name + "' (taubin, laplacian or none)");
}

Expected<double> number(const std::string& key, const std::string& text) {
  const auto v = parseNumbers(text, ',');
  if (!v || v->size() != 1) return badInput("option " + key + ": '" + text + "' is not a number");
  return v->front();
}

}  // namespace

Expected<mesh::BoneMeshParams> parseBoneOptions(const std::string& options) {
  mesh::BoneMeshParams p;
  std::istringstream words(options);
  for (std::string word; words >> word;) {
    const size_t eq = word.find('=');
    if (eq == std::string::npos) return badInput("option '" + word + "': expected KEY=VALUE");
    const std::string key = word.substr(0, eq), value = word.substr(eq + 1);
    if (key == "smooth") {
      const size_t colon = value.find(':');
      auto method = smoothingMethod(value.substr(0, colon));
      if (!method) return method.error();
      p.smoothing.method = *method;
      if (colon != std::string::npos) {
        auto n = number(key, value.substr(colon + 1));
        if (!n) return n.error();
        p.smoothing.iterations = static_cast<int>(*n);
      }
    } else if (key == "simplify") {
      auto r = number(key, value);
      if (!r) return r.error();
      p.simplification.target_ratio = *r;
    } else if (key == "simplify_error") {
      auto e = number(key, value);
      if (!e) return e.error();
      p.simplification.max_error_mm = *e;
    } else if (key == "labels") {
      std::istringstream names(value);
      for (std::string name; std::getline(names, name, ',');)
        if (!name.empty()) p.labels.push_back(name);
    } else {
      return badInput("unknown option '" + key + "' (smooth, simplify, simplify_error, labels)");
    }
  }
  if (Status s = mesh::validate(p); !s) return s.error();
  return p;
}

std::string formatBoneOptions(const mesh::BoneMeshParams& params) {
  std::string options = "smooth=" + std::string(mesh::toString(params.smoothing.method)) + ":" +
                        std::to_string(params.smoothing.iterations) +
                        " simplify=" + formatNumber(params.simplification.target_ratio);
  if (params.simplification.max_error_mm > 0)
    options += " simplify_error=" + formatNumber(params.simplification.max_error_mm);
  if (!params.labels.empty()) {
    options += " labels=";
    for (size_t n = 0; n < params.labels.size(); ++n) options += (n ? "," : "") + params.labels[n];
  }
  return options;
}

std::vector<std::pair<std::string, std::string>> boneOptionHelp() {
  return {{"smooth=<taubin|laplacian|none>[:N]", "mesh smoothing and its iterations (default taubin:20)"},
          {"simplify=<ratio>", "keep this fraction of the triangles, (0, 1] (default 0.2)"},
          {"simplify_error=<mm>", "largest deviation simplification may cause (default: no limit)"},
          {"labels=<name,name,...>", "only these bones (default: all)"}};
}

}  // namespace osteon::bonesplugin
