#include "tools/replay_input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

#include "tools/yaml_param_value.h"

namespace uwb_localizer {

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) {
    while (!field.empty() && (field.back() == '\r' || field.back() == ' ')) field.pop_back();
    while (!field.empty() && field.front() == ' ') field.erase(field.begin());
    fields.push_back(field);
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool toNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end && *end == '\0';
}

// Reads a CSV whose header starts with `header` (its columns, in order); calls `row` with
// the fields of each data row. A row `row` refuses names its line.
bool readCsv(const std::string& path, const std::vector<std::string>& header,
             const std::function<bool(const std::vector<std::string>&, std::string*)>& row,
             std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::string line;
  if (!std::getline(in, line)) {
    *error = path + ": empty file";
    return false;
  }
  const std::vector<std::string> columns = splitCsv(line);
  if (columns.size() < header.size() ||
      !std::equal(header.begin(), header.end(), columns.begin())) {
    std::string expected;
    for (const auto& h : header) expected += (expected.empty() ? "" : ",") + h;
    *error = path + ": the header must start with " + expected + ", got '" + line + "'";
    return false;
  }
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    std::string problem;
    if (!row(splitCsv(line), &problem)) {
      *error = path + ":" + std::to_string(number) + ": " + problem;
      return false;
    }
  }
  return true;
}

}  // namespace

int parseArguments(int argc, char** argv, const char* tool, const char* usage,
                   const std::vector<std::string>& keys, const std::vector<std::string>& required,
                   std::map<std::string, std::string>* values) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage, stdout);
      return 0;
    }
    const bool known =
        arg.size() > 2 && std::find(keys.begin(), keys.end(), arg.substr(2)) != keys.end();
    if (!known || i + 1 >= argc) {
      std::fprintf(stderr, "%s: unexpected argument '%s'\n%s", tool, arg.c_str(), usage);
      return 2;
    }
    (*values)[arg.substr(2)] = argv[++i];
  }
  for (const auto& key : required) {
    if (!values->count(key)) {
      std::fprintf(stderr, "%s: --%s is required\n%s", tool, key.c_str(), usage);
      return 2;
    }
  }
  return -1;
}

bool loadToolParameters(const std::string& anchors_path, const std::string& params_path,
                        NodeParameters* parameters, std::string* error) {
  ParamValue root;
  root.type = ParamValue::Type::kMap;
  if (!params_path.empty()) {
    if (!loadYaml(params_path, &root, error)) return false;
    if (root.type != ParamValue::Type::kMap) {
      *error = params_path + ": must be a map of parameters";
      return false;
    }
  }
  ParamValue anchors;
  if (!loadYaml(anchors_path, &anchors, error)) return false;
  if (const ParamValue* inner = anchors.find("anchors")) {
    ParamValue map = *inner;  // a copy first: *inner lives inside `anchors`
    anchors = std::move(map);
  }
  root.map["anchors"] = anchors;
  const std::string problem = readNodeParameters(root, parameters);
  if (!problem.empty()) {
    *error = problem;
    return false;
  }
  return true;
}

bool readRangesCsv(const std::string& path, std::vector<RangeEpoch>* epochs, std::string* error) {
  epochs->clear();
  std::vector<std::pair<double, RawRange>> rows;
  const bool ok = readCsv(
      path, {"t", "anchor", "range"},
      [&rows](const std::vector<std::string>& f, std::string* problem) {
        double t = 0.0;
        RawRange r;
        if (f.size() < 3 || !toNumber(f[0], &t) || !std::isfinite(t)) {
          *problem = "expected t,anchor,range with a finite t";
          return false;
        }
        r.anchor_id = f[1];
        // A missing or unreadable range is kept as NaN: the pipeline drops it, and says so.
        if (!toNumber(f[2], &r.range)) r.range = std::nan("");
        if (f.size() > 3 && !f[3].empty() && !toNumber(f[3], &r.range_std)) r.range_std = -1.0;
        rows.emplace_back(t, r);
        return true;
      },
      error);
  if (!ok) return false;
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, r] : rows) {
    if (epochs->empty() || epochs->back().t != t) epochs->push_back(RangeEpoch{t, {}});
    epochs->back().ranges.push_back(r);
  }
  return true;
}

namespace {

// The rows of a CSV of time-stamped points (`parse` reads one row), sorted by t (stable).
bool readTimedCsv(
    const std::string& path, const std::vector<std::string>& header,
    const std::function<bool(const std::vector<std::string>&, TimedPoint*, std::string*)>& parse,
    std::vector<TimedPoint>* points, std::string* error) {
  points->clear();
  const bool ok = readCsv(
      path, header,
      [&](const std::vector<std::string>& f, std::string* problem) {
        TimedPoint p;
        if (!parse(f, &p, problem)) return false;
        points->push_back(p);
        return true;
      },
      error);
  std::stable_sort(points->begin(), points->end(),
                   [](const TimedPoint& a, const TimedPoint& b) { return a.t < b.t; });
  return ok;
}

}  // namespace

bool readHeightsCsv(const std::string& path, std::vector<TimedPoint>* heights, std::string* error) {
  return readTimedCsv(
      path, {"t", "z", "std"},
      [](const std::vector<std::string>& f, TimedPoint* p, std::string* problem) {
        if (f.size() < 3 || !toNumber(f[0], &p->t) || !toNumber(f[1], &p->z) ||
            !toNumber(f[2], &p->std) || !std::isfinite(p->t) || !std::isfinite(p->z) ||
            !(p->std > 0.0)) {
          *problem = "expected t,z,std with finite t and z and std > 0";
          return false;
        }
        return true;
      },
      heights, error);
}

bool readTruthCsv(const std::string& path, std::vector<TimedPoint>* truth, std::string* error) {
  return readTimedCsv(
      path, {"t", "x", "y", "z"},
      [](const std::vector<std::string>& f, TimedPoint* p, std::string* problem) {
        if (f.size() < 4 || !toNumber(f[0], &p->t) || !toNumber(f[1], &p->position.x()) ||
            !toNumber(f[2], &p->position.y()) || !toNumber(f[3], &p->position.z()) ||
            !std::isfinite(p->t) || !p->position.allFinite()) {
          *problem = "expected t,x,y,z, all finite";
          return false;
        }
        return true;
      },
      truth, error);
}

void replay(const std::vector<RangeEpoch>& epochs, const std::vector<TimedPoint>& heights,
            FixPipeline* pipeline,
            const std::function<void(const RangeEpoch&, const EpochResult&)>& on_epoch) {
  size_t next_height = 0;
  for (const auto& epoch : epochs) {
    for (; next_height < heights.size() && heights[next_height].t <= epoch.t; ++next_height) {
      const TimedPoint& h = heights[next_height];
      pipeline->setHeight(h.t, HeightMeasurement{h.z, h.std});
    }
    on_epoch(epoch, pipeline->process(epoch.t, epoch.ranges));
  }
}

}  // namespace uwb_localizer
