#include "plumbing/ported_memory.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace scalempa {

PortedMemory::PortedMemory(sc_core::sc_module_name name, const MemoryPortsConfig& config,
                           const Clock& clock, std::vector<std::string> banks)
    : sc_core::sc_module(name),
      socket("socket"),
      config_(config),
      clock_(clock),
      port_free_(static_cast<std::size_t>(config.ports), 0) {
  for (auto& b : banks) banks_.push_back({std::move(b), 0, 0});
  socket.register_b_transport(this, &PortedMemory::b_transport);
}

std::int64_t PortedMemory::accesses() const {
  std::int64_t n = 0;
  for (const auto& b : banks_) n += b.reads + b.writes;
  return n;
}

void PortedMemory::b_transport(int, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  AccessExtension* ext = nullptr;
  trans.get_extension(ext);
  const int count = ext ? ext->count : 1;
  const bool dependent = ext ? ext->dependent : false;
  const int bank = ext ? ext->bank : 0;
  if (bank < 0 || bank >= static_cast<int>(banks_.size()) || count < 0) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const std::int64_t arrival = clock_.to_cycles(sc_core::sc_time_stamp() + delay);
  std::int64_t t = arrival;
  std::int64_t done = arrival;
  for (int i = 0; i < count; ++i) {
    auto port = std::min_element(port_free_.begin(), port_free_.end());
    const std::int64_t start = std::max(t, *port);
    queue_cycles_ += start - t;
    *port = start + 1;
    done = start + config_.latency;
    t = dependent ? done : start + 1;
  }
  if (trans.is_write()) {
    banks_[static_cast<std::size_t>(bank)].writes += count;
  } else {
    banks_[static_cast<std::size_t>(bank)].reads += count;
  }
  delay = clock_.cycles(done) - sc_core::sc_time_stamp();
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

std::int64_t MemoryLink::access(const Clock& clock, int bank, int count, bool dependent,
                                bool write) {
  if (count <= 0) return 0;
  tlm::tlm_generic_payload trans;
  AccessExtension ext;
  ext.count = count;
  ext.dependent = dependent;
  ext.bank = bank;
  trans.set_extension(&ext);
  trans.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  trans.set_address(0);
  trans.set_data_ptr(nullptr);
  trans.set_data_length(0);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  const std::int64_t t0 = clock.now();
  socket->b_transport(trans, delay);
  trans.clear_extension(&ext);
  // A refused access is a wiring error of the design (a bank the memory does not have), not
  // something to simulate past.
  if (!trans.is_response_ok()) {
    throw std::logic_error(std::string(socket.name()) + ": access to bank " +
                           std::to_string(bank) + " refused: " + trans.get_response_string());
  }
  sc_core::wait(delay);
  return clock.now() - t0;
}

}  // namespace scalempa
