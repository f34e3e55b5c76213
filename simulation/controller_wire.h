#pragma once
/// The messages between a run and its controller host process (automode-controller-host), over one
/// AF_UNIX stream socket. Both ends are built from this tree on the same machine, so values travel
/// in native layout. Every message is a header {code, payload bytes} and its payload.
#include <sys/socket.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace automode::wire {

inline constexpr uint32_t kMagic = 0x414d4348;  // "AMCH"
inline constexpr uint32_t kProtocol = 1;
/// the file descriptor on which the host finds its socket
inline constexpr int kHostFd = 3;
/// The largest reply the host sends: a step's two speeds for each robot, a name, an error message.
inline constexpr uint32_t kMaxReplyBytes = 1u << 20;

enum class Op : uint32_t {
  Load = 1,   ///< magic, protocol, robot count, control step, max speed, library path → name
  Reset = 2,  ///< per robot the 4 words of its CONTROL stream → nothing
  Step = 3,   ///< tick, per robot its RM1 inputs → per robot two wheel speeds
};

enum class Reply : uint32_t { Ok = 0, Failed = 1 };

struct Header {
  uint32_t code = 0;
  uint32_t size = 0;
};

/// Writes every byte to the socket; false once the peer is gone (MSG_NOSIGNAL: no SIGPIPE).
inline bool send_all(int fd, const void* data, size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

/// Reads exactly `size` bytes, blocking; false at end of file or on an error.
inline bool recv_all(int fd, void* data, size_t size) {
  auto* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::recv(fd, p, size, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

/// Appends raw values to a payload.
class Writer {
 public:
  template <class T>
  void put(const T& v) {
    // resize + memcpy: g++ 12 reports a false -Wstringop-overflow for vector::insert here
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof v);
    std::memcpy(bytes_.data() + at, &v, sizeof v);
  }
  void put_string(const std::string& s) {
    put(static_cast<uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  std::vector<unsigned char>& bytes() { return bytes_; }
  void clear() { bytes_.clear(); }

 private:
  std::vector<unsigned char> bytes_;
};

/// Reads raw values from a payload; `ok()` turns false on a short payload instead of overrunning.
class Reader {
 public:
  Reader(const unsigned char* data, size_t size) : p_(data), end_(data + size) {}
  template <class T>
  T get() {
    T v{};
    if (static_cast<size_t>(end_ - p_) < sizeof v) {
      ok_ = false;
      return v;
    }
    std::memcpy(&v, p_, sizeof v);
    p_ += sizeof v;
    return v;
  }
  std::string get_string() {
    const uint32_t n = get<uint32_t>();
    if (!ok_ || static_cast<size_t>(end_ - p_) < n) {
      ok_ = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(p_), n);
    p_ += n;
    return s;
  }
  bool ok() const { return ok_; }

 private:
  const unsigned char* p_;
  const unsigned char* end_;
  bool ok_ = true;
};

}  // namespace automode::wire
