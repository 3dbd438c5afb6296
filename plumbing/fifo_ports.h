#pragma once
// The ports a module reads and writes its channels through. A module declares InPort<T> and
// OutPort<T> members carrying the payload structs themselves; the top level binds them to
// BoundedFifo<T> channels, so no module names another module or its channels.
#include <systemc>

namespace scalempa {

template <class T>
class FifoReadIf : public virtual sc_core::sc_interface {
 public:
  virtual T read() = 0;
};

template <class T>
class FifoWriteIf : public virtual sc_core::sc_interface {
 public:
  virtual void write(const T& value) = 0;
  // A temporary or moved-from payload is moved into the channel instead of copied, so its
  // vectors travel without reallocating. A channel that cannot move falls back to the copy.
  virtual void write(T&& value) { write(static_cast<const T&>(value)); }
};

template <class T>
using InPort = sc_core::sc_port<FifoReadIf<T>>;
template <class T>
using OutPort = sc_core::sc_port<FifoWriteIf<T>>;

}  // namespace scalempa
