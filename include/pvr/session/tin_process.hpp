#pragma once
// One TIN request of a session, run in a child process (session/tin_request):
// its frames come back over a socket pair for the session to relay; a child
// that dies (a signal, the memory limit) is noticed and described.
#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <string>

#include "pvr/net/socket.hpp"
#include "pvr/session/tin_request.hpp"

namespace pvr {

class TinProcess {
 public:
  TinProcess(const TinJob& request, std::uint32_t request_id, std::uint64_t payload_limit);
  ~TinProcess();  // kills a child still running
  TinProcess(const TinProcess&) = delete;
  TinProcess& operator=(const TinProcess&) = delete;

  std::uint32_t request_id() const { return request_id_; }
  Connection& frames() { return *frames_; }
  bool exited();                         // reaps the child without waiting
  std::string exit_description() const;  // "killed by signal ...", "exit status N"
  void wait_exit();                      // after its last frame

 private:
  std::uint32_t request_id_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool exited_ = false;
  std::unique_ptr<Connection> frames_;
};

}  // namespace pvr
