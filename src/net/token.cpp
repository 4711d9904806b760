#include "pvr/net/token.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "pvr/core/error.hpp"
#include "pvr/core/strings.hpp"

namespace pvr {

std::string default_token_path() {
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.pvr/token";
}

std::string random_hex(std::size_t bytes) {
  std::ifstream in("/dev/urandom", std::ios::binary);
  std::string raw(bytes, '\0');
  if (!in.read(raw.data(), std::streamsize(bytes))) throw Error("/dev/urandom: cannot read random bytes");
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : raw) {
    out.push_back(digits[c >> 4]);
    out.push_back(digits[c & 15]);
  }
  return out;
}

namespace {

void create_token_file(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec) throw InputError(path + ": cannot create the directory: " + ec.message());
    ::chmod(p.parent_path().c_str(), 0700);
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return;  // another process made it first: read theirs
    throw InputError(path + ": cannot create the token file: " + std::strerror(errno));
  }
  const std::string token = random_hex(32) + "\n";
  const bool ok = ::write(fd, token.data(), token.size()) == ssize_t(token.size());
  ::close(fd);
  if (!ok) throw InputError(path + ": cannot write the token file");
}

}  // namespace

std::string read_token_file(const std::string& path, bool create) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT || !create) {
      throw InputError(path + ": cannot read the token file: " + std::strerror(errno) +
                       (errno == ENOENT ? " (start pvrd once to create it, or give --token-file)" : ""));
    }
    create_token_file(path);
    if (::stat(path.c_str(), &st) != 0)
      throw InputError(path + ": cannot read the token file: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": the token file is not a regular file");
  if (st.st_mode & 077) {
    throw InputError(path + ": the token file may be read or written by others (mode " +
                     std::to_string((st.st_mode >> 6) & 7) + std::to_string((st.st_mode >> 3) & 7) +
                     std::to_string(st.st_mode & 7) + "); run chmod 600 on it");
  }
  std::ifstream in(path);
  std::string token;
  if (!in || !std::getline(in, token)) throw InputError(path + ": cannot read the token file");
  token = trim(token);
  if (token.empty()) throw InputError(path + ": the token file is empty");
  return token;
}

bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= x ^ y;
  }
  return diff == 0;
}

}  // namespace pvr
