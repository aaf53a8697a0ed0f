// The robot file (docs/develop.md): a developed body with its palette and the genome that grew it.
// JSON, written atomically (io/atomic_file.h: temp file + fsync + rename). Layout, in this order:
//   {"format": "evovox-robot", "version": 1, "voxel_size": 0.01, "design_space": [11, 11, 11],
//    "voxel_count": N, "counts": {"<material name>": n, ...}, "body_hash": "<16 hex digits>",
//    "palette": [{"name", "rgba", "youngs_modulus", "density", "poisson_ratio", "cte",
//                 "mu_static", "mu_kinetic", "actuated", "amplitude", "period"}, ...],
//    "cells": [[x, y, z, material], ...],        sorted by x + X*y + X*Y*z
//    "genome": [numbers]}                          optional
// voxel_count, counts and body_hash are derived summaries: written for people and scripts,
// ignored on read (they are recomputed from the cells). "rgba" is optional on read.
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "develop/robot.h"

namespace evovox::io {

inline constexpr const char* kRobotFormat = "evovox-robot";
inline constexpr int kRobotVersion = 1;

// Keys in the order of the layout above.
nlohmann::ordered_json robot_to_json(const develop::Robot& robot);
// Validates everything; `source` names the file in error messages. Throws InputError.
develop::Robot robot_from_json(const nlohmann::json& j, const std::string& source);

// The file text: robot_to_json() with one palette entry or cell per line.
std::string robot_text(const develop::Robot& robot);
void write_robot(const develop::Robot& robot, const std::string& path);  // atomic
develop::Robot read_robot(const std::string& path);                      // throws InputError

}  // namespace evovox::io
