// scalempa compare A.json B.json [--json FILE]
//
// Two `plan` or `run` reports of the same tasks, paired task by task (top/report/report_compare):
// each one's success with its 95% Wilson interval, the tasks both solved, and the geometric mean
// of the per-task ratio B/A of every measure both have, over the tasks both solved, with its
// seeded 95% bootstrap interval (reruns print identical numbers).
#include <iostream>

#include <nlohmann/json.hpp>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "models/util/json_text.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/commands.h"
#include "top/report/report_compare.h"

namespace scalempa {
namespace {

nlohmann::ordered_json read_report(const std::string& path) {
  const std::string text = read_json_file(path);
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON (" + std::string(e.what()) + ")");
  }
}

}  // namespace

int cmd_compare(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("compare"));
  if (args.positional().size() != 2) throw InputError("compare: expects two report files, A and B");
  const std::string a_name = args.positional()[0], b_name = args.positional()[1];
  OutputFiles outputs;
  outputs.input("A", a_name);
  outputs.input("B", b_name);
  if (args.has("--json")) outputs.reserve("--json", args.get("--json"));
  const ReportComparison c =
      compare_reports(read_report(a_name), read_report(b_name), a_name, b_name);
  if (args.has("--json")) {
    outputs.write(args.get("--json"), json_text(comparison_json(c), 1));
    outputs.commit();
  }
  std::cout << comparison_text(c, a_name, b_name);
  return 0;
}

}  // namespace scalempa
