#include "models/config/yaml_bounds.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "models/util/input_error.h"
#include "models/util/utf8.h"

namespace scalempa {
namespace {

// Why a document was refused, and where.
struct Refusal {
  YAML::Mark mark;
  std::string what;
};

// Counts, per open list or map, the nodes below it; an anchor's total is what each of its
// aliases adds. Throws Refusal at the first limit passed, so a laughs file stops early.
class BoundsCheck : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, 1); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor, 1);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    for (const Open& o : open_) {
      if (o.anchor == anchor) {
        throw Refusal{mark, "the alias *" + name(anchor) +
                                " is inside its own anchor (a document that contains itself)"};
      }
    }
    const auto it = sizes_.find(anchor);
    add(mark, it == sizes_.end() ? 1 : it->second);
  }
  void OnAnchor(const YAML::Mark&, const std::string& anchor_name) override {
    pending_name_ = anchor_name;
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    start(mark, anchor);
  }
  void OnSequenceEnd() override { end(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    start(mark, anchor);
  }
  void OnMapEnd() override { end(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t size;  // this node and every node below it so far, aliases expanded
    YAML::Mark mark;
  };

  std::string name(YAML::anchor_t anchor) const {
    const auto it = names_.find(anchor);
    return it == names_.end() ? "?" : cut_value(it->second);
  }
  void named(YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) names_[anchor] = pending_name_;
    pending_name_.clear();
  }
  void add(const YAML::Mark& mark, std::size_t n) {
    total_ += n;
    if (total_ > kMaxYamlNodes) {
      throw Refusal{mark, "more than " + std::to_string(kMaxYamlNodes) +
                              " nodes once aliases are expanded (a limit against alias bombs)"};
    }
    if (!open_.empty()) open_.back().size += n;
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, std::size_t n) {
    named(anchor);
    add(mark, n);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = n;
  }
  void start(const YAML::Mark& mark, YAML::anchor_t anchor) {
    named(anchor);
    if (static_cast<int>(open_.size()) >= kMaxYamlDepth) {
      throw Refusal{mark, "lists and maps nested more than " + std::to_string(kMaxYamlDepth) +
                              " levels deep"};
    }
    add(mark, 1);
    open_.push_back({anchor, 1, mark});
  }
  void end() {
    const Open done = open_.back();
    open_.pop_back();
    if (!open_.empty()) open_.back().size += done.size - 1;  // the 1 was added at start
    if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = done.size;
  }

  std::vector<Open> open_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
  std::map<YAML::anchor_t, std::string> names_;
  std::string pending_name_;
  std::size_t total_ = 0;
};

}  // namespace

YAML::Node load_yaml_bounded(const std::string& text, const std::string& source, bool with_lines) {
  const auto at = [&](const YAML::Mark& mark) {
    return with_lines && !mark.is_null() ? source + ":" + std::to_string(mark.line + 1) : source;
  };
  const std::size_t bad = invalid_utf8_at(text);
  if (bad != std::string::npos) {
    YAML::Mark mark;
    mark.line = static_cast<int>(std::count(text.begin(), text.begin() + bad, '\n'));
    throw InputError(at(mark) + ": not UTF-8 text (byte " + one_line(text.substr(bad, 1)) +
                     " at offset " + std::to_string(bad) + ")");
  }
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    BoundsCheck check;
    parser.HandleNextDocument(check);
  } catch (const Refusal& r) {
    throw InputError(at(r.mark) + ": YAML refused: " + r.what);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(at(e.mark) + ": YAML refused: nested too deep for the parser");
  } catch (const YAML::ParserException& e) {
    throw InputError(at(e.mark) + ": malformed YAML: " + e.msg);
  }
  // Within bounds: now build the nodes (a second, cheap parse of a small text).
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(at(e.mark) + ": malformed YAML: " + e.msg);
  }
}

}  // namespace scalempa
