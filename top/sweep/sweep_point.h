#pragma once
// One point of a sweep, the one command both the local driver and the emitted Slurm and GNU
// parallel scripts run: `scalempa sweep point DIR/points/KEY`. It reads point.json, runs the
// child (`scalempa run|plan ... --report DIR/points/KEY/report.json`) and, if the child fails,
// writes its one-line error to error.txt. A complete point (report.json exists) is not run
// again. Interrupted (SIGINT, SIGTERM, SIGHUP), it passes the signal on to the child, writes no
// error (the point is simply incomplete) and returns 128 + the signal.
#include <string>

namespace scalempa {

// Returns 0 if the point is complete, 1 if it failed (error.txt written), 128 + a signal if it
// was interrupted. Throws InputError if point.json is missing or malformed.
int run_point(const std::string& point_dir);

// The line of a failed scalempa's stderr that says why ("scalempa: error: ..."), else its last
// line, else "".
std::string error_line(const std::string& stderr_text);

}  // namespace scalempa
