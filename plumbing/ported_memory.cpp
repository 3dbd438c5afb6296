#include "plumbing/ported_memory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "models/util/input_error.h"
#include "models/util/integer_math.h"

namespace scalempa {

PortedMemory::PortedMemory(sc_core::sc_module_name name, const MemoryPortsConfig& config,
                           const Clock& clock, std::vector<std::string> groups)
    : sc_core::sc_module(name), socket("socket"), config_(config), clock_(clock) {
  for (auto& b : groups) {
    groups_.push_back({std::move(b), 0, 0, 0});
    calendars_.emplace_back(config.ports, interleave_ways());
    // Each snapshot of the activity has the same banks, before the first access too.
    if (config.cached()) cache_stats_.push_back({groups_.back().name});
  }
  socket.register_b_transport(this, &PortedMemory::b_transport);
}

std::vector<TunableResource> PortedMemory::tunables() const {
  std::string name = basename();
  const std::string suffix = "_memory";
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    name.resize(name.size() - suffix.size());
  const std::string section = "memories." + name;
  // Latency is no throughput: doubling it costs time whether or not the memory binds.
  std::vector<TunableResource> out = {
      {section + ".ports", {basename()}, ""},
      {section + ".latency",
       {},
       "timing, not hardware (the same macros; more latency buys no throughput)"},
      {section + ".banks", {basename()}, ""}};
  if (cached()) {
    // More cache costs its SRAM; the backing channel is off this chip (its bytes cost energy,
    // its width no area here).
    out.push_back({section + ".cache.kb", {basename()}, ""});
    out.push_back({section + ".backing.bytes_per_cycle",
                   {basename()},
                   "off chip: the channel's width costs no area on this chip (its bytes cost "
                   "offchip_byte energy)"});
    out.push_back({section + ".backing.latency", {}, "timing, off chip"});
  }
  return out;
}

ModuleDesign PortedMemory::ported(ModuleDesign m, const std::string& section) const {
  for (SramBank& b : m.banks) {
    b.ports = ports();
    b.interleave_ways = interleave_ways();
    b.ports_key = section + ".ports";
  }
  if (!cached()) return m;
  // The groups' words, in order, in the backing store; each group's bank becomes its cache.
  word_bytes_.assign(groups_.size(), 0);
  group_base_.assign(groups_.size(), 0);
  std::vector<std::int64_t> group_bytes(groups_.size(), 0);
  for (const SramBank& b : m.banks) {
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      if (b.bank != groups_[g].name) continue;
      word_bytes_[g] = ceil_div(b.word_bits, 8);
      group_bytes[g] = b.words * word_bytes_[g];
    }
  }
  std::int64_t total = 0;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (word_bytes_[g] == 0)
      throw std::logic_error(std::string(basename()) + ": no bank for port group " +
                             groups_[g].name);
    group_base_[g] = total;
    total += group_bytes[g];
  }
  const MemoryCacheConfig& c = config_.cache;
  const std::int64_t bytes = static_cast<std::int64_t>(c.kb) * 1024;
  const std::int64_t lines = bytes / c.line_bytes;
  const std::int64_t sets = lines / c.ways;
  const auto bits_of = [](std::int64_t n) {
    int b = 0;
    while ((std::int64_t{1} << b) < n) ++b;
    return b;
  };
  // Tag: the address bits above the line offset and the set index; valid, dirty and the LRU
  // order. A word of at least 32 bits and at least 32 words: the table's smallest macro.
  const int tag_bits = std::max(
      1, bits_of(std::max<std::int64_t>(total, 2)) - bits_of(c.line_bytes) - bits_of(sets));
  const int tag_word = std::max(32, tag_bits + 2 + bits_of(c.ways));
  std::vector<SramBank> banks;
  for (SramBank b : m.banks) {
    const bool group_bank = std::any_of(groups_.begin(), groups_.end(),
                                        [&](const BankStats& g) { return g.name == b.bank; });
    if (!group_bank) {
      banks.push_back(b);
      continue;
    }
    b.words = ceil_div(bytes * 8, b.word_bits);
    b.key = section + ".cache.kb";
    SramBank tags = b;
    tags.bank = tag_bank(b.bank);
    tags.words = std::max<std::int64_t>(32, lines);
    tags.word_bits = tag_word;
    banks.push_back(b);
    banks.push_back(tags);
  }
  m.banks = std::move(banks);
  m.note += m.note.empty() ? "" : "; ";
  m.note += "contents off chip behind a " + std::to_string(c.kb) + " KB " + std::to_string(c.ways) +
            "-way cache per port group";
  return m;
}

void PortedMemory::build_caches() {
  if (word_bytes_.empty()) (void)inventory();  // finds the groups' layout
  const MemoryCacheConfig& c = config_.cache;
  caches_.clear();
  for (std::size_t g = 0; g < groups_.size(); ++g)
    caches_.emplace_back(static_cast<std::int64_t>(c.kb) * 1024, c.ways, c.line_bytes);
  channel_ = std::make_unique<SlotCalendar>(1, 1);
  transfer_cycles_ = static_cast<std::int64_t>(
      std::ceil(static_cast<double>(c.line_bytes) / config_.backing.bytes_per_cycle - 1e-9));
  transfer_cycles_ = std::max<std::int64_t>(1, transfer_cycles_);
}

void PortedMemory::start_task(TaskContext& task) {
  HardwarePart::start_task(task);
  for (SetAssociativeCache& c : caches_) c.clear();
}

void PortedMemory::add_activity(const std::string& memory, const std::vector<BankStats>& groups,
                                const std::vector<CacheStats>& caches,
                                std::vector<BankActivity>& out) {
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const BankStats& b = groups[g];
    if (g >= caches.size()) {
      out.push_back({memory, b.name, b.reads, b.writes});
      continue;
    }
    const CacheStats& c = caches[g];
    out.push_back({memory, b.name, b.reads, b.writes + c.fill_words, c.backing_bytes});
    out.push_back({memory, tag_bank(b.name), c.hits + c.misses + c.unaddressed, c.misses});
  }
}

std::int64_t PortedMemory::transfer_line(std::int64_t from) {
  std::int64_t beat = from - 1;
  for (std::int64_t i = 0; i < transfer_cycles_; ++i) beat = channel_->book(beat + 1);
  return beat + 1;
}

std::int64_t PortedMemory::cached_access(int group, std::int64_t start, std::int64_t word,
                                         bool write) {
  const auto g = static_cast<std::size_t>(group);
  const std::int64_t data = start + config_.latency;
  CacheStats& k = cache_stats_[g];
  if (word < 0) {
    ++k.unaddressed;
    return data;
  }
  const SetAssociativeCache::Outcome o =
      caches_[g].access(group_base_[g] + word * word_bytes_[g], write);
  if (o.hit) {
    ++k.hits;
    return data;
  }
  ++k.misses;
  const MemoryBackingConfig& b = config_.backing;
  const int line = config_.cache.line_bytes;
  // The tag check finds the miss; the request goes off chip; the line comes over the channel.
  const std::int64_t first = data + b.latency;
  const std::int64_t back = transfer_line(first);
  k.backing_bytes += line;
  k.fill_words += ceil_div(line, word_bytes_[g]);
  if (o.writeback) {
    // The dirty victim goes out after the fill; the access does not wait for it.
    ++k.writebacks;
    k.backing_bytes += line;
    transfer_line(back);
  }
  miss_cycles_ = b.latency + transfer_cycles_;
  channel_wait_ = back - (first + transfer_cycles_);
  return back;
}

void PortedMemory::check_id_width(std::int64_t count, int bits, const std::string& key,
                                  const std::string& what) {
  const std::int64_t most = std::int64_t{1} << bits;
  if (count > most) {
    throw KeyError(key, std::to_string(count) + " exceeds the " + std::to_string(most) + " " +
                            what + " that " + std::to_string(bits) + "-bit IDs can name");
  }
}

std::int64_t PortedMemory::accesses() const {
  std::int64_t n = 0;
  for (const auto& b : groups_) n += b.reads + b.writes;
  return n;
}

std::int64_t PortedMemory::queue_cycles() const {
  std::int64_t n = 0;
  for (const auto& b : groups_) n += b.queue_cycles;
  return n;
}

std::string PortedMemory::port_signal(std::size_t group) const {
  return std::string(basename()) + "." + groups_[group].name + ".busy";
}

void PortedMemory::trace_ports(sc_core::sc_trace_file* file) {
  history_ = std::make_unique<PortHistory>(groups_.size());
  traced_zero_.assign(groups_.size(), 0);
  for (std::size_t g = 0; g < groups_.size(); ++g)
    sc_core::sc_trace(file, traced_zero_[g], port_signal(g), vcd_bits(config_.ports));
}

std::vector<PortedMemory::PortSignal> PortedMemory::port_changes() const {
  std::vector<PortSignal> out;
  if (!history_) return out;
  auto changes = history_->changes();
  for (std::size_t g = 0; g < groups_.size(); ++g)
    out.push_back({port_signal(g), vcd_bits(config_.ports), std::move(changes[g])});
  return out;
}

std::int64_t PortedMemory::book(int group, std::int64_t from, std::int64_t earliest,
                                std::int64_t address, bool write, std::int64_t word) {
  miss_cycles_ = 0;
  channel_wait_ = 0;
  const auto g = static_cast<std::size_t>(group);
  const std::int64_t start = calendars_[g].book(from, address);
  if (history_) history_->booked(g, start, clock_.now());
  groups_[g].queue_cycles += std::max<std::int64_t>(0, start - earliest);
  if (write) {
    ++groups_[g].writes;
  } else {
    ++groups_[g].reads;
  }
  if (!caches_.empty()) return cached_access(group, start, word, write);
  return start + config_.latency;
}

std::int64_t PortedMemory::book_run(AccessExtension& ext, bool write, std::int64_t arrival) {
  std::int64_t done = arrival;
  std::int64_t ready = arrival;  // a dependent access's earliest issue: the previous data back
  std::int64_t ideal = arrival;  // the same with every port free
  ext.uncontended_done = arrival;
  ext.backing_cycles = 0;
  ext.channel_wait = 0;
  std::int64_t backing = 0, waited = 0;  // a dependent run's, so far
  for (int i = 0; i < ext.count; ++i) {
    const std::int64_t address = ext.address >= 0 ? ext.address + i : SlotCalendar::kNoAddress;
    std::int64_t word = address;
    if (ext.words)
      word = static_cast<std::size_t>(i) < ext.words->size() ? (*ext.words)[i]
                                                             : SlotCalendar::kNoAddress;
    // An independent burst's i-th access could at best issue i / ports cycles after arrival
    // (every port free): waiting longer than that is contention, which book() counts. It is
    // booked from arrival, so it still takes any earlier slot a bank conflict left open.
    if (ext.dependent) {
      ready = book(ext.group, ready, ready, address, write, word);
      ideal += config_.latency + miss_cycles_;
      backing += miss_cycles_;
      waited += channel_wait_;
    } else {
      ready = book(ext.group, arrival, arrival + i / config_.ports, address, write, word);
      ideal = arrival + i / config_.ports + config_.latency + miss_cycles_;
      backing = miss_cycles_;
      waited = channel_wait_;
    }
    if (ready >= done) ext.channel_wait = waited;
    done = std::max(done, ready);
    if (ideal >= ext.uncontended_done) ext.backing_cycles = backing;
    ext.uncontended_done = std::max(ext.uncontended_done, ideal);
  }
  ext.last_group = ext.group;
  ext.lead = 0;
  return done;
}

std::int64_t PortedMemory::book_chains(AccessExtension& ext, std::int64_t arrival) {
  std::int64_t done = arrival;
  std::int64_t ready = arrival;
  std::int64_t ideal = arrival;  // the chain's data back had every port been free
  int lead = 0;
  ext.uncontended_done = arrival;
  ext.last_group = 0;
  ext.lead = 0;
  ext.backing_cycles = 0;
  ext.channel_wait = 0;
  std::int64_t backing = 0, waited = 0;  // the chain's, so far
  started_.assign(groups_.size(), 0);    // chains begun per group, for their earliest issue
  for (const AccessChains::Step& s : ext.chains->steps()) {
    const auto g = static_cast<std::size_t>(s.group);
    for (int i = 0; i < s.count; ++i) {
      const std::int64_t address = s.address >= 0 ? s.address + i : SlotCalendar::kNoAddress;
      if (s.starts_chain && i == 0) {
        // Chains are independent: each may issue once its address is known; the k-th chain of
        // a group could at best issue k / ports cycles after that.
        const std::int64_t from = arrival + s.not_before;
        const std::int64_t earliest = from + started_[g]++ / config_.ports;
        ready = book(s.group, from, earliest, address, s.write, address);
        ideal = earliest + config_.latency + miss_cycles_;
        lead = s.not_before;
        backing = miss_cycles_;
        waited = channel_wait_;
      } else {
        ready = book(s.group, ready, ready, address, s.write, address);
        ideal += config_.latency + miss_cycles_;
        backing += miss_cycles_;
        waited += channel_wait_;
      }
      if (ready >= done) {
        done = ready;
        ext.last_group = s.group;
        ext.lead = lead;
        ext.channel_wait = waited;
      }
      if (ideal >= ext.uncontended_done) ext.backing_cycles = backing;
      ext.uncontended_done = std::max(ext.uncontended_done, ideal);
    }
  }
  return done;
}

void PortedMemory::b_transport(int, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  AccessExtension* ext = nullptr;
  trans.get_extension(ext);
  AccessExtension plain;  // a transaction without the extension: one access to group 0
  AccessExtension& e = ext ? *ext : plain;
  const int groups = static_cast<int>(groups_.size());
  bool ok = true;
  if (e.chains) {
    for (const AccessChains::Step& s : e.chains->steps())
      ok = ok && s.group >= 0 && s.group < groups && s.count >= 0 && s.not_before >= 0;
  } else {
    ok = e.group >= 0 && e.group < groups && e.count >= 0;
  }
  if (!ok) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  // Nothing can be booked before the present any more: the calendars forget the past.
  const std::int64_t now = clock_.now();
  for (SlotCalendar& c : calendars_) c.advance(now);
  if (cached() && caches_.empty()) build_caches();
  if (channel_) channel_->advance(now);
  const std::int64_t arrival = clock_.to_cycles(sc_core::sc_time_stamp() + delay);
  const std::int64_t done =
      e.chains ? book_chains(e, arrival) : book_run(e, trans.is_write(), arrival);
  delay = clock_.cycles(done) - sc_core::sc_time_stamp();
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

std::int64_t MemoryLink::transport(const Clock& clock, AccessExtension& ext, bool write) {
  tlm::tlm_generic_payload& trans = trans_;
  trans.set_extension(&ext);
  trans.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  trans.set_address(0);
  trans.set_data_ptr(nullptr);
  trans.set_data_length(0);
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  socket->b_transport(trans, delay);
  trans.clear_extension(&ext);
  // A refused access is a wiring error of the design (a group the memory does not have), not
  // something to simulate past.
  if (!trans.is_response_ok()) {
    throw std::logic_error(std::string(socket.name()) + ": access to group " +
                           std::to_string(ext.group) + " refused: " + trans.get_response_string());
  }
  const std::int64_t done = clock.to_cycles(sc_core::sc_time_stamp() + delay);
  last_ = {clock.now(),     done,     ext.uncontended_done,
           ext.last_group,  ext.lead, ext.backing_cycles,
           ext.channel_wait};
  return done;
}

MemoryLink::GroupEntries& MemoryLink::entries(int group) {
  if (entries_.empty()) {
    const std::string memory = target_ ? target_->basename() : memory_;
    const std::vector<BankStats>* groups = target_ ? &target_->port_groups() : nullptr;
    const std::size_t n = groups ? groups->size() : 1;
    for (std::size_t g = 0; g < n; ++g) {
      const std::string resource = memory + "." + (groups ? (*groups)[g].name : "port");
      entries_.push_back({book_->entry(resource, PathKind::kMemory, memory),
                          book_->entry(resource, PathKind::kPortWait, memory), resource});
    }
  }
  return entries_[static_cast<std::size_t>(group) < entries_.size() ? group : 0];
}

void MemoryLink::charge(const Clock& clock, const Booking& b, int lead_entry) {
  CriticalPath* path = book_ ? book_->current() : nullptr;
  if (!path) return;
  const std::int64_t now = clock.now();
  GroupEntries& e = entries(b.group);
  if ((b.backing_cycles > 0 || b.channel_wait > 0) && e.backing < 0) {
    // Made on a miss's first charge, so an on-chip memory's stack has no backing rows.
    const std::string memory = target_ ? target_->basename() : memory_;
    e.backing_where = memory + ".backing";
    e.backing = book_->entry(e.backing_where, PathKind::kMemory, memory);
    e.backing_wait = book_->entry(e.backing_where, PathKind::kPortWait, memory);
  }
  path->charge_stage(b.arrival);
  if (lead_entry < 0) {
    path->charge_stage(b.arrival + b.lead);
  } else {
    path->charge(lead_entry, b.arrival + b.lead, &e.where);
  }
  path->charge(e.memory, std::min(now, b.uncontended_done - b.backing_cycles), &e.where);
  if (b.backing_cycles > 0)
    path->charge(e.backing, std::min(now, b.uncontended_done), &e.backing_where);
  path->charge(e.port_wait, std::min(now, b.done - b.channel_wait), &e.where);
  if (b.channel_wait > 0) path->charge(e.backing_wait, std::min(now, b.done), &e.backing_where);
  if (lead_entry < 0) {
    path->charge_stage(now);
  } else {
    path->charge(lead_entry, now, &e.where);
  }
}

std::int64_t MemoryLink::reserve(const Clock& clock, int group, int count, bool dependent,
                                 bool write, const std::vector<std::int64_t>* words) {
  if (count <= 0) {
    last_ = {clock.now(), clock.now(), clock.now(), group, 0};
    return clock.now();
  }
  AccessExtension ext;
  ext.count = count;
  ext.dependent = dependent;
  ext.group = group;
  ext.words = words;
  return transport(clock, ext, write);
}

std::int64_t MemoryLink::access_words(const Clock& clock, int group,
                                      const std::vector<std::int64_t>& words, bool dependent,
                                      bool write) {
  const std::int64_t t0 = clock.now();
  reserve(clock, group, static_cast<int>(words.size()), dependent, write, &words);
  const Booking b = last_;
  clock.wait(b.done - t0);
  charge(clock, b);
  return clock.now() - t0;
}

std::int64_t MemoryLink::reserve_chains(const Clock& clock, const AccessChains& chains) {
  if (chains.empty()) {
    last_ = {clock.now(), clock.now(), clock.now(), 0, 0};
    return clock.now();
  }
  AccessExtension ext;
  ext.chains = &chains;
  bool write = false;
  for (const AccessChains::Step& s : chains.steps()) write = write || s.write;
  return transport(clock, ext, write);
}

std::int64_t MemoryLink::access(const Clock& clock, int group, int count, bool dependent,
                                bool write) {
  const std::int64_t t0 = clock.now();
  reserve(clock, group, count, dependent, write);
  const Booking b = last_;  // another thread may use the link while this one waits
  clock.wait(b.done - t0);
  charge(clock, b);
  return clock.now() - t0;
}

std::int64_t MemoryLink::access_chains(const Clock& clock, const AccessChains& chains) {
  const std::int64_t t0 = clock.now();
  reserve_chains(clock, chains);
  const Booking b = last_;
  clock.wait(b.done - t0);
  charge(clock, b);
  return clock.now() - t0;
}

}  // namespace scalempa
