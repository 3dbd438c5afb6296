#include "plumbing/critical_path_book.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

#include <systemc>

namespace scalempa {
namespace {

// Commits further back than this are no batch's origin (speculation_depth is far smaller).
constexpr std::int64_t kRecentCommits = 256;
// Batch records kept at most (a trace without a window would keep one per batch of the run).
constexpr std::size_t kMaxRecords = 1 << 14;

const void* current_process() {
  return sc_core::sc_get_current_process_b();
}

// `size` is a power of two; processes are heap objects, so their low bits carry little.
std::size_t slot_of(const void* key, std::size_t size) {
  const auto k = reinterpret_cast<std::uintptr_t>(key);
  return static_cast<std::size_t>((k >> 4) ^ (k >> 12)) & (size - 1);
}

// `a` less `b`, entry by entry (b is a prefix of a's history, so nothing goes negative).
std::vector<std::pair<int, std::int64_t>> minus(const CriticalPath& a, const CriticalPath* b) {
  std::vector<std::pair<int, std::int64_t>> out;
  for (std::size_t e = 0; e < a.cycles().size(); ++e) {
    std::int64_t n = a.cycles()[e];
    if (b && e < b->cycles().size()) n -= b->cycles()[e];
    if (n != 0) out.emplace_back(static_cast<int>(e), n);
  }
  return out;
}

}  // namespace

int CriticalPathBook::entry(const std::string& resource, PathKind kind, const std::string& part) {
  const auto key = std::make_pair(resource, static_cast<int>(kind));
  const auto it = index_.find(key);
  if (it != index_.end()) return it->second;
  const int id = static_cast<int>(entries_.size());
  entries_.push_back({resource, kind, part.empty() ? resource : part});
  index_.emplace(key, id);
  return id;
}

std::string CriticalPathBook::fifo_key(const std::string& fifo_name) {
  // PREFIX_<lane or unit><digits>_STAGE -> PREFIX_STAGE
  const auto first = fifo_name.find('_');
  if (first == std::string::npos) return fifo_name;
  const auto second = fifo_name.find('_', first + 1);
  if (second == std::string::npos) return fifo_name;
  const std::string middle = fifo_name.substr(first + 1, second - first - 1);
  if (middle.empty() || !std::isdigit(static_cast<unsigned char>(middle.back()))) return fifo_name;
  return fifo_name.substr(0, first) + fifo_name.substr(second);
}

CriticalPathBook::Thread& CriticalPathBook::thread() const {
  const void* key = current_process();
  if (key == last_key_ && last_thread_) return *last_thread_;
  if (2 * (thread_count_ + 1) > threads_.size()) {
    std::vector<std::pair<const void*, std::unique_ptr<Thread>>> old = std::move(threads_);
    threads_.clear();
    threads_.resize(std::max<std::size_t>(64, 2 * old.size()));
    for (auto& [k, t] : old) {
      if (!k) continue;
      std::size_t i = slot_of(k, threads_.size());
      while (threads_[i].first) i = (i + 1) & (threads_.size() - 1);
      threads_[i] = {k, std::move(t)};
    }
  }
  std::size_t i = slot_of(key, threads_.size());
  while (threads_[i].first && threads_[i].first != key) i = (i + 1) & (threads_.size() - 1);
  if (!threads_[i].first) {
    threads_[i] = {key, std::make_unique<Thread>()};
    ++thread_count_;
  }
  last_key_ = key;
  last_thread_ = threads_[i].second.get();
  return *last_thread_;
}

CriticalPath* CriticalPathBook::current() const {
  return thread().current;
}

CriticalPath* CriticalPathBook::exchange_current(CriticalPath* path) {
  Thread& t = thread();
  CriticalPath* previous = t.current;
  t.current = path;
  return previous;
}

void CriticalPathBook::released(const CriticalPath& path) {
  Thread& t = thread();
  t.released = path;
  t.has_released = true;
}

const CriticalPath* CriticalPathBook::last_released() const {
  const Thread& t = thread();
  return t.has_released ? &t.released : nullptr;
}

void CriticalPathBook::committed(int task, std::int64_t batch, CriticalPath& path, bool keep) {
  if (origins_.size() <= static_cast<std::size_t>(batch))
    origins_.resize(static_cast<std::size_t>(batch) + 1, -1);
  origins_[static_cast<std::size_t>(batch)] = path.origin();
  if (keep && records_.size() < kMaxRecords) {
    const auto o = recent_.find(path.origin());
    const CriticalPath* from = o == recent_.end() ? nullptr : &o->second;
    BatchPathRecord r;
    r.task = task;
    r.batch = batch;
    r.after = path.origin();
    r.start = from ? from->at() : path.begin();
    r.end = path.at();
    r.cycles = minus(path, from);
    r.hops = path.hops();
    records_.push_back(std::move(r));
  }
  path.set_origin(batch);
  recent_[batch] = path;
  while (!recent_.empty() && recent_.begin()->first < batch - kRecentCommits)
    recent_.erase(recent_.begin());
}

void CriticalPathBook::task_done(const CriticalPath& path) {
  path.add_to(run_);
  if (run_.size() < entries_.size()) run_.resize(entries_.size(), 0);
  // Walk the commits back from the last one.
  std::vector<bool> on_chain(origins_.size(), false);
  for (std::int64_t b = path.origin(); b >= 0; b = origins_[static_cast<std::size_t>(b)]) {
    on_chain[static_cast<std::size_t>(b)] = true;
    ++chain_.batches;
    const std::int64_t o = origins_[static_cast<std::size_t>(b)];
    if (o < 0) continue;
    if (o == b - 1) {
      ++chain_.after_previous;
    } else {
      ++chain_.after_dependence;
    }
  }
  for (std::size_t i = task_records_; i < records_.size(); ++i) {
    const auto b = static_cast<std::size_t>(records_[i].batch);
    records_[i].on_chain = b < on_chain.size() && on_chain[b];
  }
  task_records_ = records_.size();
  origins_.clear();
  recent_.clear();
}

CriticalPathResult CriticalPathBook::result() const {
  CriticalPathResult r{entries_, run_, chain_, records_};
  r.stack.resize(entries_.size(), 0);
  return r;
}

}  // namespace scalempa
