// What MesaValidator (mesa_check.h) and its child process say to each other over a stream
// socket, and the child's side: one request at a time per connection, answered in order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/target.h"
#include "validate/mesa_worker.h"

namespace sk::mesa_wire {

// Framing: u32 field count, then per field a u64 length and the bytes.
using Message = std::vector<std::string>;

void append_message(std::string* out, const Message& m);
// Takes one whole message off the front of *in; false (and *in unchanged) while it is
// incomplete.
bool take_message(std::string* in, Message* m);

// Request: target, then stage ("v"/"f") and text per stage. Response: status, note, renderer,
// failure, link log, then a compile log and a NIR count per stage.
Message encode_request(const Target& t, const std::vector<MesaStage>& stages);
Message encode_raw(const MesaRaw& r);
bool decode_raw(const Message& m, MesaRaw* r);

// The child: makes the contexts of `prepare`, then answers the requests of every connection
// (fds[0], the validator's own, then the channels of processes forked after it) until fds[0]
// reaches its end; a channel that ends is dropped. Never returns.
[[noreturn]] void child_main(const std::vector<int>& fds, bool count_nir, const std::vector<Target>& prepare);

}  // namespace sk::mesa_wire
