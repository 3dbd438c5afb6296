#pragma once
// The folder a sweep writes, and what each file in it means:
//   DIR/sweep.json                 the expanded points in order: index, key, axis values, command
//   DIR/points/KEY/point.json      a point: its axis values and the child's arguments
//   DIR/points/KEY/report.json     the child's report (written atomically by the child itself):
//                                  the point is complete iff this file exists
//   DIR/points/KEY/error.txt       the child's one-line error, when the point failed
//   DIR/results.csv, results.md    one row per point (sweep_results.h)
// Every file is written atomically, so a sweep killed at any moment leaves a folder a resume
// can continue from.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "top/sweep/sweep_points.h"
#include "top/sweep/sweep_spec.h"

namespace scalempa {

std::string point_dir(const std::string& dir, const std::string& key);
std::string point_report(const std::string& point_dir);
std::string point_error(const std::string& point_dir);
bool point_complete(const std::string& point_dir);

// Writes sweep.json and every point.json under `dir` (made absolute), creating it. An existing
// sweep folder holding a different sweep.json is an error unless `resume` (a point whose key is
// unchanged keeps its result, whatever else changed); one holding the same sweep.json is taken
// up where it was left (the same as --resume). A folder that exists and holds something else is
// an error. Returns the absolute folder.
std::string lay_out_sweep(const std::string& dir, const SweepSpec& spec,
                          const std::vector<SweepPoint>& points, bool resume);

// The points that still have to run: one per key (points sharing a key run once), in sweep
// order, skipping complete ones.
std::vector<SweepPoint> incomplete_points(const std::string& dir,
                                          const std::vector<SweepPoint>& points);

// DIR/sweep.json, read back (for collect). Throws InputError naming the file if it is not one.
nlohmann::ordered_json read_sweep_json(const std::string& dir);

}  // namespace scalempa
