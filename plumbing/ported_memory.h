#pragma once
// The port timing every on-chip SRAM subsystem shares, as a TLM-2.0 target: `ports` accesses can
// start per cycle, each returns its data `latency` cycles later. Requests that find every port
// taken wait for one, so contention between modules shows up as time. A transaction may carry a
// run of accesses (AccessExtension): dependent ones (a probe sequence, a pointer chase) issue one
// after the other's data returns; independent ones (a burst of node reads) issue back to back.
//
// The memory subsystems of the paper (memories/) derive from it: each adds its banks, its sizes,
// its contents (backed by a models/ data structure) and its inventory. Contents are reached the
// way TLM's direct memory interface reaches data: functionally and without time, through the
// link's contents port; the time is paid by the link's access transactions.
#include <any>
#include <cstdint>
#include <string>
#include <vector>

#include <tlm_utils/multi_passthrough_target_socket.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "models/config/architecture_config.h"
#include "plumbing/clock.h"
#include "plumbing/hardware_part.h"

namespace scalempa {

struct AccessExtension : tlm::tlm_extension<AccessExtension> {
  int count = 1;
  bool dependent = false;
  int bank = 0;

  tlm::tlm_extension_base* clone() const override { return new AccessExtension(*this); }
  void copy_from(const tlm::tlm_extension_base& other) override {
    *this = static_cast<const AccessExtension&>(other);
  }
};

struct BankStats {
  std::string name;
  std::int64_t reads = 0;
  std::int64_t writes = 0;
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
               std::vector<std::string> banks);

  int ports() const { return static_cast<int>(port_free_.size()); }
  int latency() const { return config_.latency; }
  const std::vector<BankStats>& banks() const { return banks_; }
  std::int64_t accesses() const;
  std::int64_t queue_cycles() const { return queue_cycles_; }   // cycles requests waited for a port
  std::int64_t busy_port_cycles() const { return accesses(); }  // one issue cycle per access

 private:
  void b_transport(int id, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);

  MemoryPortsConfig config_;
  const Clock& clock_;
  std::vector<BankStats> banks_;
  std::vector<std::int64_t> port_free_;  // first cycle each port can issue again
  std::int64_t queue_cycles_ = 0;
};

// Bank numbers of the hash-grid memories.
enum HashBank { kGridBank = 0, kLinkedBank = 1 };

// An initiator's handle on a memory subsystem: runs of accesses, waited for in the calling
// thread, and the memory's contents. It names the memory it must be bound to; the top level
// builds the memories that some part's links name, and only those.
class MemoryLink {
 public:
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
  }
  // Issues `count` accesses to `bank` and waits until the last one's data is back. Returns the
  // cycles it took.
  std::int64_t access(const Clock& clock, int bank, int count, bool dependent, bool write);
  // The memory's data structure, as the memory's header documents it (C: a models/ type).
  template <class C>
  C& contents() {
    return *std::any_cast<C*>(contents_port->contents());
  }

 private:
  std::string memory_;
};

}  // namespace scalempa
