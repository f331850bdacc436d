#include "uwb_localizer/node_parameters.h"

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace uwb_localizer {

const ParamValue* ParamValue::find(const std::string& key) const {
  if (type != Type::kMap) return nullptr;
  const auto it = map.find(key);
  return it == map.end() ? nullptr : &it->second;
}

namespace {

const char* typeName(const ParamValue& v) {
  switch (v.type) {
    case ParamValue::Type::kBool:
      return "a bool";
    case ParamValue::Type::kInt:
      return "an int";
    case ParamValue::Type::kDouble:
      return "a double";
    case ParamValue::Type::kString:
      return "a string";
    case ParamValue::Type::kList:
      return "a list";
    case ParamValue::Type::kMap:
      return "a map";
    case ParamValue::Type::kNone:
      break;
  }
  return "another type";
}

// A value of the type of T, strictly: an int for an int (1.5 is not rounded to 2), an int
// or a double for a double, a bool for a bool, a string for a string.
bool convert(const ParamValue& v, int* out) {
  if (v.type != ParamValue::Type::kInt) return false;
  *out = static_cast<int>(v.integer);
  return true;
}
bool convert(const ParamValue& v, double* out) {
  if (v.type == ParamValue::Type::kInt) {
    *out = static_cast<double>(v.integer);
  } else if (v.type == ParamValue::Type::kDouble) {
    *out = v.real;
  } else {
    return false;
  }
  return true;
}
bool convert(const ParamValue& v, bool* out) {
  if (v.type != ParamValue::Type::kBool) return false;
  *out = v.boolean;
  return true;
}
bool convert(const ParamValue& v, std::string* out) {
  if (v.type != ParamValue::Type::kString) return false;
  *out = v.text;
  return true;
}

// Reads ~name (keeping the default when unset) and checks it; false with `error` naming the
// key when the value is of the wrong type or fails `valid`.
template <typename T>
bool read(const ParamValue& root, const std::string& name, T* value,
          const std::function<bool(const T&)>& valid, const char* requirement, std::string* error) {
  const ParamValue* raw = root.find(name);
  if (raw && !convert(*raw, value)) {
    *error = "parameter ~" + name + " has the wrong type (" + requirement + ")";
    return false;
  }
  if (!valid(*value)) {
    std::ostringstream s;
    s << "parameter ~" << name << " = " << *value << " is invalid: " << requirement;
    *error = s.str();
    return false;
  }
  return true;
}

const std::function<bool(const double&)> kPositive = [](const double& v) {
  return std::isfinite(v) && v > 0.0;
};
const std::function<bool(const double&)> kNonNegative = [](const double& v) {
  return std::isfinite(v) && v >= 0.0;
};
const std::function<bool(const double&)> kFinite = [](const double& v) { return std::isfinite(v); };
const std::function<bool(const bool&)> kAnyBool = [](const bool&) { return true; };

bool readVector(const ParamValue& v, Eigen::Vector3d* out) {
  if (v.type != ParamValue::Type::kList || v.list.size() != 3) return false;
  for (int k = 0; k < 3; ++k) {
    if (!convert(v.list[k], &(*out)[k]) || !std::isfinite((*out)[k])) return false;
  }
  return true;
}

}  // namespace

std::string readAnchors(const ParamValue& map, std::vector<Anchor>* anchors) {
  anchors->clear();
  if (map.type != ParamValue::Type::kMap) {
    return std::string("must be a map {ID: [x, y, z], ...}, got ") + typeName(map);
  }
  for (const auto& [id, entry] : map.map) {
    Anchor anchor;
    anchor.id = id;
    const ParamValue* position = &entry;
    if (entry.type == ParamValue::Type::kMap) {
      position = entry.find("position");
      const ParamValue* bias = entry.find("bias");
      if (bias && (!convert(*bias, &anchor.bias) || !std::isfinite(anchor.bias))) {
        return "entry '" + id + "' has a bias that is not a finite number (m)";
      }
      for (const auto& [key, unused] : entry.map) {
        if (key != "position" && key != "bias") {
          return "entry '" + id + "' has an unknown key '" + key + "' (position, bias)";
        }
      }
      if (!position) return "entry '" + id + "' has no position [x, y, z]";
    }
    if (!readVector(*position, &anchor.position)) {
      std::ostringstream s;
      s << "entry '" << id << "' must be a list of 3 finite numbers [x, y, z] (m) or "
        << "{position: [x, y, z], bias: b}, got " << typeName(*position);
      if (position->type == ParamValue::Type::kList) s << " of " << position->list.size();
      return s.str();
    }
    anchors->push_back(anchor);
  }
  if (anchors->empty()) return "is an empty map";
  return "";
}

std::string readNodeParameters(const ParamValue& root, NodeParameters* p) {
  const ParamValue* anchors = root.find("anchors");
  if (!anchors) {
    return "required parameter ~anchors (map {ID: [x, y, z]}) is not set";
  }
  std::string error = readAnchors(*anchors, &p->anchors);
  if (!error.empty()) return "parameter ~anchors " + error;

  PipelineOptions& o = p->pipeline;
  LocalizerOptions& l = o.localizer;
  std::string method = toString(l.method);
  std::string plane_side = toString(l.plane_side);
  int max_outliers = l.max_outliers;
  double static_height = std::numeric_limits<double>::quiet_NaN();
  double static_height_std = 0.05;
  const bool ok =
      read<std::string>(
          root, "method", &method,
          [&l](const std::string& m) { return parseSolverMethod(m, &l.method); },
          "'ml' or 'paper_wls'", &error) &&
      read(root, "default_range_std", &o.default_range_std, kPositive, "> 0 m", &error) &&
      read<std::string>(
          root, "frame_id", &p->frame_id, [](const std::string& f) { return !f.empty(); },
          "non-empty frame name", &error) &&
      read(root, "max_range", &o.max_range, kPositive, "> 0 m", &error) &&
      read(root, "max_stamp_age", &p->max_stamp_age, kNonNegative, ">= 0 s, 0 = off", &error) &&
      read(root, "max_future_stamp", &p->max_future_stamp, kPositive, "> 0 s", &error) &&
      read(root, "reject_outliers", &l.reject_outliers, kAnyBool, "bool", &error) &&
      read(root, "outlier_threshold_sigma", &l.outlier_threshold_sigma, kPositive, "> 0 sigma",
           &error) &&
      read<int>(
          root, "max_outliers", &max_outliers, [](const int& n) { return n >= 0; }, ">= 0",
          &error) &&
      read(root, "planarity_tolerance", &l.planarity_tolerance, kNonNegative, ">= 0 m", &error) &&
      read<std::string>(
          root, "plane_side", &plane_side,
          [&l](const std::string& s) { return parsePlaneSide(s, &l.plane_side); },
          "'above', 'below' or 'either'", &error) &&
      read(root, "mirror_ambiguity_chi2", &l.mirror_ambiguity_chi2, kNonNegative, ">= 0", &error) &&
      read(root, "last_fix_timeout", &o.last_fix_timeout, kNonNegative, ">= 0 s", &error) &&
      read(root, "height_prior_timeout", &o.height_timeout, kNonNegative, ">= 0 s", &error) &&
      read(root, "height_prior_offset", &p->height_prior_offset, kFinite, "finite m", &error) &&
      read(root, "height_prior_std", &p->height_prior_std, kPositive, "> 0 m", &error) &&
      read<double>(
          root, "static_height_prior", &static_height,
          [](const double& v) { return !std::isinf(v); }, "finite m, or NaN/unset for none",
          &error) &&
      read(root, "static_height_prior_std", &static_height_std, kPositive, "> 0 m", &error) &&
      read(root, "estimate_range_bias", &o.estimate_range_bias, kAnyBool, "bool", &error) &&
      read(root, "range_bias_prior_std", &o.bias.prior_std, kPositive, "> 0 m", &error) &&
      read(root, "range_bias_random_walk", &o.bias.random_walk, kNonNegative, ">= 0 m/sqrt(s)",
           &error) &&
      read(root, "adapt_range_noise", &o.adapt_range_noise, kAnyBool, "bool", &error) &&
      read(root, "noise_time_constant", &o.noise_time_constant, kPositive, "> 0 s", &error) &&
      read(root, "smoothing", &o.smoothing, kAnyBool, "bool", &error) &&
      read(root, "smoothing_acceleration_std", &o.smoother.acceleration_std, kPositive, "> 0 m/s^2",
           &error) &&
      read(root, "smoothing_reset_timeout", &o.smoother.reset_timeout, kPositive, "> 0 s", &error);
  if (!ok) return error;
  // The former boolean form of plane_side: true = above, false = either.
  if (const ParamValue* above = root.find("assume_above_plane")) {
    if (root.find("plane_side")) {
      return "parameters ~assume_above_plane and ~plane_side are both set: keep plane_side "
             "(assume_above_plane is its former form)";
    }
    bool value = true;
    if (!convert(*above, &value)) {
      return "parameter ~assume_above_plane has the wrong type (bool; prefer ~plane_side)";
    }
    l.plane_side = value ? PlaneSide::kAbove : PlaneSide::kEither;
  }
  l.max_outliers = max_outliers;
  if (std::isfinite(static_height)) {
    o.static_height = HeightMeasurement{static_height, static_height_std};
  } else {
    o.static_height.reset();
  }
  error = validateAnchors(p->anchors, l.planarity_tolerance, "~anchors");
  return error;
}

}  // namespace uwb_localizer
