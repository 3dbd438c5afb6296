#pragma once
// The port timing every on-chip SRAM subsystem shares, as a TLM-2.0 target. A memory has one or
// more port groups (the Grid and the Linked Memory of a hash-grid memory are two), each with
// `ports` ports; a port starts one access per cycle and its data returns `latency` cycles later.
// Each group keeps a calendar of its issue slots (plumbing/slot_calendar.h): a request books the
// first free slot at or after the cycle it may issue, so requesters share a cycle's ports, an
// independent burst takes every free port of a cycle, and the idle cycles between a dependent
// chain's accesses stay open to whoever arrives. With `banks` > 1 an access that carries an
// address also needs its bank free in that cycle. Requests are served in the order they reach
// the memory (first come, first booked).
//
// A transaction carries either one run of accesses to one group (AccessExtension: dependent ones
// issue when the previous one's data is back, independent ones as ports allow) or a set of
// independent chains (plumbing/access_chains.h). Its delay comes back as the time the last data
// returns; the link waits for it (access) or only learns it (reserve), so a stage can overlap.
//
// A memory with a backing store (the `cache` and `backing` keys of its section): its contents
// live off chip and each port group's on-chip SRAM is a set-associative cache of them
// (models/memory/set_associative_cache.h: LRU, write-back, write-allocate). An access still
// books its port slot; a hit's data is back `latency` cycles later, a miss's once its line has
// come over the memory's one backing channel: issued after the tag check (`latency`), the line
// starts after the backing latency and takes ceil(line_bytes / bytes_per_cycle) cycles of the
// channel, which every miss and write-back of the memory shares (a calendar like the ports':
// a busy channel delays the next fill). A dirty victim's write-back follows its fill on the
// channel. Addresses: an access's word index (AccessExtension::words, else its bank `address`)
// x the port group's word bytes, after the groups before it. The critical path charges a miss's
// backing latency and line transfer to <memory>.backing, its wait for the channel to that
// entry's port wait.
//
// The memory subsystems of the paper (memories/) derive from it: each adds its sizes, its
// contents (backed by a models/ data structure) and its inventory. Contents are reached the way
// TLM's direct memory interface reaches data: functionally and without time, through the link's
// contents port; the time is paid by the link's access transactions.
#include <any>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <tlm_utils/multi_passthrough_target_socket.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "models/config/architecture_config.h"
#include "models/memory/set_associative_cache.h"
#include "plumbing/access_chains.h"
#include "plumbing/clock.h"
#include "plumbing/critical_path_book.h"
#include "plumbing/hardware_part.h"
#include "plumbing/port_history.h"
#include "plumbing/slot_calendar.h"

namespace scalempa {

struct AccessExtension : tlm::tlm_extension<AccessExtension> {
  int count = 1;
  bool dependent = false;
  int group = 0;  // the port group
  // The first access's word address, for conflicts between interleaved banks.
  std::int64_t address = SlotCalendar::kNoAddress;
  // If set, the transaction is these chains instead (count, dependent, group, address unused).
  const AccessChains* chains = nullptr;
  // For a memory with a cache: the word index of each access of a run (`count` of them), when
  // they are not `address` and the words after it. Unused by an on-chip memory.
  const std::vector<std::int64_t>* words = nullptr;
  // Set by the memory, for the critical path: when the last data would be back had no other
  // access contended for the ports (it is back at the returned delay), the port group of the
  // access that returned last, and the cycles its chain waited for its address to be known.
  std::int64_t uncontended_done = 0;
  int last_group = 0;
  int lead = 0;
  // Of uncontended_done, the cycles misses added (backing latency and line transfers); of the
  // delay, the cycles the last data waited for the backing channel. 0 without a cache.
  std::int64_t backing_cycles = 0;
  std::int64_t channel_wait = 0;

  tlm::tlm_extension_base* clone() const override { return new AccessExtension(*this); }
  void copy_from(const tlm::tlm_extension_base& other) override {
    *this = static_cast<const AccessExtension&>(other);
  }
};

// The functional side of a memory: a pointer to its models/ data structure, of the type the
// memory documents (std::any_cast checks it).
class MemoryContentsIf : public virtual sc_core::sc_interface {
 public:
  virtual std::any contents() = 0;
};

class PortedMemory : public sc_core::sc_module, public HardwarePart, public MemoryContentsIf {
 public:
  // Any number of initiators.
  tlm_utils::multi_passthrough_target_socket<PortedMemory, 32, tlm::tlm_base_protocol_types, 0,
                                             sc_core::SC_ZERO_OR_MORE_BOUND>
      socket;

  PortedMemory(sc_core::sc_module_name name, const MemoryPortsConfig& config, const Clock& clock,
               std::vector<std::string> groups);

  int ports() const { return config_.ports; }  // per port group
  int latency() const { return config_.latency; }
  // The banks a port group's words are interleaved over (the `banks` key; 1: not interleaved,
  // which its 0 means too).
  int interleave_ways() const { return config_.banks > 1 ? config_.banks : 1; }
  // Reads, writes and queue cycles per port group, in the order the memory named its groups.
  const std::vector<BankStats>& port_groups() const { return groups_; }
  std::int64_t accesses() const;
  // Cycles accesses waited beyond their earliest possible issue: an independent burst's k-th
  // access (and a chain set's k-th chain) could issue k / ports cycles after arrival, a chain's
  // next access when the previous one's data is back; anything later is contention.
  std::int64_t queue_cycles() const;
  std::int64_t queue_cycles(int group) const {
    return groups_[static_cast<std::size_t>(group)].queue_cycles;
  }
  std::int64_t busy_port_cycles() const { return accesses(); }  // one issue cycle per access
  // With a backing store: each port group's cache statistics (empty for an on-chip memory).
  bool cached() const { return config_.cached(); }
  std::vector<CacheStats> cache_stats() const { return cache_stats_; }
  // The energy model's activity of its banks: a port group's data array (and, cached, the fills
  // it takes, its tag array's lookups and updates, the bytes moved off chip).
  static void add_activity(const std::string& memory, const std::vector<BankStats>& groups,
                           const std::vector<CacheStats>& caches, std::vector<BankActivity>& out);
  // A cache's tag array bank: its name (for the energy model) and its word (tag, valid, dirty
  // and LRU bits).
  static std::string tag_bank(const std::string& group) { return group + "_tags"; }
  // Invalidates the caches: a task's contents are new.
  void start_task(TaskContext& task) override;
  // Declares each port group's busy signal, <memory>.<group>.busy (the ports issuing in a
  // cycle), in a VCD, and keeps the history that port_changes() gives after the run. Only for a
  // run that writes a VCD; SystemC's tracer sees a constant 0, the changes are written after.
  void trace_ports(sc_core::sc_trace_file* file);
  struct PortSignal {
    std::string name;
    int width;
    std::vector<std::pair<std::int64_t, int>> changes;  // (cycle, ports issuing)
  };
  std::vector<PortSignal> port_changes() const;
  // Its ports, latency and word banks (architecture.memories.NAME, NAME its name without
  // "_memory"); the latency is timing, no hardware.
  std::vector<TunableResource> tunables() const override;

 protected:
  // `m` with every SRAM bank built at this memory's ports and word banks, whose keys are under
  // the config `section` (architecture.memories.NAME), so that ports and banks cost area. With a
  // backing store each port group's bank (named as the group, in the groups' order) becomes its
  // cache's data array, of the same word, plus its tag array: the contents are off chip.
  ModuleDesign ported(ModuleDesign m, const std::string& section) const;
  // Throws the config's one-line error (KeyError on `key`) if `count` entries need IDs wider
  // than `bits`: a memory is not built with more entries than its IDs can name.
  static void check_id_width(std::int64_t count, int bits, const std::string& key,
                             const std::string& what);

 private:
  void b_transport(int id, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  // Books one access of `group` in the first free slot from cycle `from`, counting the cycles
  // it issues after `earliest` as queueing; returns the cycle its data is back.
  std::int64_t book(int group, std::int64_t from, std::int64_t earliest, std::int64_t address,
                    bool write, std::int64_t word = SlotCalendar::kNoAddress);
  // A cached access issued at `start`: hit or miss, its line over the backing channel; returns
  // the cycle its data is back and sets miss_cycles_ and channel_wait_.
  std::int64_t cached_access(int group, std::int64_t start, std::int64_t word, bool write);
  // Books a line's beats on the backing channel, each in its first free cycle from `from`;
  // returns the cycle after the last.
  std::int64_t transfer_line(std::int64_t from);
  void build_caches();  // from the layout ported() found, on the first access
  std::string port_signal(std::size_t group) const;  // its VCD name
  std::int64_t book_run(AccessExtension& ext, bool write, std::int64_t arrival);
  std::int64_t book_chains(AccessExtension& ext, std::int64_t arrival);

  MemoryPortsConfig config_;
  const Clock& clock_;
  std::vector<BankStats> groups_;        // with each group's queue cycles
  std::vector<SlotCalendar> calendars_;  // per port group
  std::vector<int> started_;  // book_chains' chains begun per group, kept to avoid reallocating
  std::unique_ptr<PortHistory> history_;  // with a VCD only
  std::vector<unsigned> traced_zero_;     // what SystemC's tracer sees of each group
  // With a backing store: per port group its cache and its statistics, and the layout of the
  // groups' words in the backing store (word bytes and first byte, found by ported(): mutable,
  // as inventory() is const).
  std::vector<SetAssociativeCache> caches_;
  std::vector<CacheStats> cache_stats_;
  mutable std::vector<std::int64_t> word_bytes_, group_base_;
  std::unique_ptr<SlotCalendar> channel_;
  std::int64_t transfer_cycles_ = 0;
  std::int64_t miss_cycles_ = 0, channel_wait_ = 0;  // of the last book()
};

// The port groups of the hash-grid memories: the Grid Memory and the Linked Memory.
enum HashPortGroup { kGridGroup = 0, kLinkedGroup = 1 };

// An initiator's handle on a memory subsystem: runs of accesses, waited for in the calling
// thread, and the memory's contents. It names the memory it must be bound to; the top level
// builds the memories that some part's links name, and only those.
class MemoryLink {
 public:
  // One transaction's timing: issued at `arrival`, last data back at `done`, and what the
  // critical path needs to split that time (AccessExtension's results).
  struct Booking {
    std::int64_t arrival = 0, done = 0, uncontended_done = 0;
    int group = 0, lead = 0;
    std::int64_t backing_cycles = 0, channel_wait = 0;
  };

  MemoryLink(const char* name, std::string memory)
      : socket(name),
        contents_port((std::string(name) + "_contents").c_str()),
        memory_(std::move(memory)) {}
  tlm_utils::simple_initiator_socket<MemoryLink> socket;
  sc_core::sc_port<MemoryContentsIf> contents_port;

  const std::string& memory() const { return memory_; }
  // Binds both sides to `target`.
  void bind(PortedMemory& target) {
    socket.bind(target.socket);
    contents_port.bind(target);
    target_ = &target;
  }
  // Charges the job in hand (CriticalPathBook::current) for the accesses it waits for.
  void attach(CriticalPathBook& book) { book_ = &book; }
  // Issues `count` accesses to port group `group` (dependent: each after the previous one's data
  // is back; independent: as the group's ports allow) and waits until the last one's data is
  // back. Returns the cycles it took.
  std::int64_t access(const Clock& clock, int group, int count, bool dependent, bool write);
  // The same, each access at its word (`words`: one per access), which a cached memory needs
  // to know what hits; an on-chip memory times it as access().
  std::int64_t access_words(const Clock& clock, int group, const std::vector<std::int64_t>& words,
                            bool dependent, bool write);
  // Issues every chain at once and waits until the last data is back. Returns the cycles taken.
  std::int64_t access_chains(const Clock& clock, const AccessChains& chains);
  // The same without waiting: books the accesses from now and returns the cycle the last data
  // is back, so the caller can do other work meanwhile (and wait for it when it needs the data).
  std::int64_t reserve(const Clock& clock, int group, int count, bool dependent, bool write,
                       const std::vector<std::int64_t>* words = nullptr);
  std::int64_t reserve_chains(const Clock& clock, const AccessChains& chains);
  // The timing of the last transaction (read it before anything else can use the link).
  const Booking& last_booking() const { return last_; }
  // After waiting for `b`: charges the job in hand up to now. The time before the accesses
  // issue goes to `lead_entry` (the stage's own entry if negative), their own cycles to this
  // memory's port group, contention to its port wait, and any wait beyond `b.done` (the caller
  // waited for something slower) to `lead_entry` as well.
  void charge(const Clock& clock, const Booking& b, int lead_entry = -1);
  // The memory's data structure, as the memory's header documents it (C: a models/ type).
  template <class C>
  C& contents() {
    return *std::any_cast<C*>(contents_port->contents());
  }

 private:
  std::int64_t transport(const Clock& clock, AccessExtension& ext, bool write);
  struct GroupEntries {
    int memory, port_wait;
    std::string where;
    int backing = -1, backing_wait = -1;  // <memory>.backing, made on a miss's first charge
    std::string backing_where;
  };
  GroupEntries& entries(int group);

  std::string memory_;
  // One payload, reused: constructing one allocates its extension array. The memory's
  // b_transport never waits, so no two transactions of this link are in flight at once.
  tlm::tlm_generic_payload trans_;
  PortedMemory* target_ = nullptr;
  CriticalPathBook* book_ = nullptr;
  Booking last_;
  std::vector<GroupEntries> entries_;  // per port group, made on first use
};

}  // namespace scalempa
