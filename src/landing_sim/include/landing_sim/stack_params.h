// What the stack must know about a simulated world, derived from a parsed scenario: the
// parameters sitl.launch and playback.launch set from it (scenario_params prints them), so
// that any valid scenario runs unmodified and a broken one is refused by the one parser
// (parseScenario), naming its key.
#pragma once

#include <string>

#include "landing_sim/scenario.h"

namespace landing_sim {

// One parameter as YAML (flow style), for a launch file's <param type="yaml" command=...>:
//   anchors      uwb_localizer ~anchors: {A0: [x, y, z], ...} in scenario order
//   tag_family   tag_servo ~tag_family
//   tag_id       tag_servo ~tag_id (the main tag, at the pad centre)
//   tag_size     tag_servo ~tag_size (m, black-square edge)
//   pad_height   the pad uwb_localizer's ~static_height_prior: the pad top's z (m), where
//                the simulator puts the pad's UWB tag
//   seed, duration_s  the trial's seed and length (s), for scripts/eval
// board_file is not one of these (it writes a file): see boardYaml. Throws
// std::invalid_argument for any other key.
std::string stackParamYaml(const Scenario& scenario, const std::string& key);

// tag_servo's board: the scenario's (Scenario::board) in landing_geometry's one schema, with
// its pad_size, which pad_estimator needs to know where a rangefinder beam meets the pad.
std::string boardYaml(const Scenario& scenario);

// A short hex digest of `text` (64-bit FNV-1a): the name of a generated file that is the
// same for the same content.
std::string contentDigest(const std::string& text);

}  // namespace landing_sim
